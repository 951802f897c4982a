# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Tyre Property File (``.tir``) reader and writer (TNO / Adams "TeimOrbit" ASCII layout).

Layout (see ``docs/magic_formula.md`` §4)::

    [MDI_HEADER]
    FILE_TYPE = 'tir'
    $---------------------------------------------------------------units   <- '$' comment line
    [UNITS]
    LENGTH = 'meter'
    [VERTICAL]
    FNOMIN = 1100.0 $ nominal wheel load                                   <- value $ comment
    [SHAPE]
    {radial width}                                                         <- table rows, kept
     1.0  0.0

* ``$`` starts a comment (anywhere on a line, outside quotes); ``!`` lines are header comments.
* Values are numbers (``1.5``, ``-3.2e-2``, Fortran ``1.0D+03``) or quoted strings; a bare
  word (``FITTYP = PAC2002``) is read as a string.
* ``[UNITS]`` is applied on reading: every dimensional key (radii, loads, stiffnesses,
  speeds, pressures, angle ranges, masses and inertias, listed in ``DIMENSIONS``) is converted
  to SI. Magic Formula coefficients are dimensionless by construction (loads are normalised
  by FNOMIN, lengths by UNLOADED_RADIUS, slips are in radians inside the formulas), so they
  are left unchanged. After reading, the file object holds SI values and its ``[UNITS]``
  section says so; writing therefore produces an SI file, and reading that back gives exactly
  the same values (floats are written with ``repr``, which round-trips).

Keys belong to their section: standard files repeat names across sections (``[UNITS] MASS =
'kg'`` and ``[INERTIA] MASS = 9.3``). Lookups by key alone (:meth:`TirFile.get`) search the
data sections and never ``[UNITS]`` or ``[MDI_HEADER]``, which describe the file.

Errors (malformed line, bad number, a key repeated within one section) raise
:class:`mp3_sim.errors.InputError` naming ``file:line`` (and the section for a duplicate); a
missing key is reported by :meth:`TirFile.require` naming the key.
"""

import math
import re
from typing import Any

from mp3_sim.errors import InputError
from mp3_sim.symbolic import Value

__all__ = ['TirFile', 'read_tir', 'write_tir', 'DIMENSIONS', 'UNIT_FACTORS']

# Unit name -> factor to SI, per quantity of [UNITS] (Adams spellings and common short forms).
UNIT_FACTORS = {
    'LENGTH': {'meter': 1.0, 'metre': 1.0, 'm': 1.0, 'millimeter': 1e-3, 'millimetre': 1e-3,
               'mm': 1e-3, 'centimeter': 1e-2, 'centimetre': 1e-2, 'cm': 1e-2,
               'kilometer': 1e3, 'km': 1e3, 'inch': 0.0254, 'in': 0.0254, 'foot': 0.3048,
               'ft': 0.3048, 'mile': 1609.344},
    'FORCE': {'newton': 1.0, 'n': 1.0, 'kilonewton': 1e3, 'kn': 1e3,
              'pound_force': 4.4482216152605, 'lbf': 4.4482216152605,
              'kilogram_force': 9.80665, 'kgf': 9.80665, 'dyne': 1e-5,
              'ounce_force': 0.27801385095378, 'millinewton': 1e-3},
    'ANGLE': {'radians': 1.0, 'radian': 1.0, 'rad': 1.0, 'degrees': math.pi / 180,
              'degree': math.pi / 180, 'deg': math.pi / 180},
    'MASS': {'kg': 1.0, 'kilogram': 1.0, 'gram': 1e-3, 'g': 1e-3, 'megagram': 1e3,
             'tonne': 1e3, 'pound_mass': 0.45359237, 'lbm': 0.45359237,
             'kpound_mass': 453.59237, 'slug': 14.593902937, 'ounce_mass': 0.028349523125},
    'TIME': {'second': 1.0, 'seconds': 1.0, 'sec': 1.0, 's': 1.0, 'millisecond': 1e-3,
             'ms': 1e-3, 'minute': 60.0, 'min': 60.0, 'hour': 3600.0, 'h': 3600.0},
    'PRESSURE': {'pascal': 1.0, 'pa': 1.0, 'kpa': 1e3, 'kilopascal': 1e3, 'mpa': 1e6,
                 'bar': 1e5, 'mbar': 1e2, 'psi': 6894.757293168, 'atm': 101325.0,
                 'n/mm**2': 1e6, 'n/m**2': 1.0},
}
SI_UNITS = {'LENGTH': 'meter', 'FORCE': 'newton', 'ANGLE': 'radians', 'MASS': 'kg',
            'TIME': 'second', 'PRESSURE': 'pascal'}

# Dimensional keys: exponents of (LENGTH, FORCE, ANGLE, MASS, TIME, PRESSURE).
_L, _F, _A, _M, _T, _P = range(6)


def _dim(**e: Value) -> Any:
    v = [0] * 6
    for k, n in e.items():
        v['LFAMTP'.index(k)] = n
    return tuple(v)


_LEN, _FORCE, _ANG, _PRES = _dim(L=1), _dim(F=1), _dim(A=1), _dim(P=1)
_STIFF, _DAMP, _SPEED = _dim(F=1, L=-1), _dim(F=1, T=1, L=-1), _dim(L=1, T=-1)
DIMENSIONS = {
    # [MODEL]
    'LONGVL': _SPEED, 'VXLOW': _SPEED,
    # [DIMENSION]
    'UNLOADED_RADIUS': _LEN, 'WIDTH': _LEN, 'RIM_RADIUS': _LEN, 'RIM_WIDTH': _LEN,
    'CROWN_RADIUS': _LEN,  # mp3_stability extension, see magic_formula.py
    # [OPERATING_CONDITIONS], [INFLATION_PRESSURE_RANGE]
    'INFLPRES': _PRES, 'NOMPRES': _PRES, 'PRESMIN': _PRES, 'PRESMAX': _PRES,
    # [INERTIA]
    'MASS': _dim(M=1), 'IXX': _dim(M=1, L=2), 'IYY': _dim(M=1, L=2), 'BELT_MASS': _dim(M=1),
    'BELT_IXX': _dim(M=1, L=2), 'BELT_IYY': _dim(M=1, L=2), 'GRAVITY': _dim(L=1, T=-2),
    # [VERTICAL]
    'FNOMIN': _FORCE, 'VERTICAL_STIFFNESS': _STIFF, 'VERTICAL_DAMPING': _DAMP,
    'BOTTOM_OFFST': _LEN, 'BOTTOM_STIFF': _STIFF,
    # [STRUCTURAL]
    'LONGITUDINAL_STIFFNESS': _STIFF, 'LATERAL_STIFFNESS': _STIFF,
    'YAW_STIFFNESS': _dim(F=1, L=1, A=-1), 'FREQ_LONG': _dim(T=-1), 'FREQ_LAT': _dim(T=-1),
    'FREQ_YAW': _dim(T=-1), 'FREQ_WINDUP': _dim(T=-1), 'DAMP_VLOW': _dim(T=1),
    # ranges
    'FZMIN': _FORCE, 'FZMAX': _FORCE, 'ALPMIN': _ANG, 'ALPMAX': _ANG, 'CAMMIN': _ANG,
    'CAMMAX': _ANG,
}

_NUM = re.compile(r'^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?$')


def _split_comment(text: str) -> tuple[str, str | None]:
    """Split ``text`` at the first '$' outside quotes; return (body, comment or None)."""
    quote = None
    for i, ch in enumerate(text):
        if quote:
            if ch == quote:
                quote = None
        elif ch in '\'"':
            quote = ch
        elif ch == '$':
            return text[:i], text[i + 1:].strip()
    return text, None


def parse_value(raw: str, where: str) -> Any:
    """Parse one value token: float, quoted string, or bare word (as a string)."""
    raw = raw.strip()
    if not raw:
        raise InputError('missing value', where)
    if raw[0] in '\'"':
        if len(raw) < 2 or raw[-1] != raw[0]:
            raise InputError(f'unterminated string {raw!r}', where)
        return raw[1:-1]
    if _NUM.match(raw):
        return float(raw.replace('d', 'e').replace('D', 'e'))
    if re.match(r'^[A-Za-z_][A-Za-z0-9_]*$', raw):
        return raw
    raise InputError(f'bad number {raw!r}', where)


class TirFile:
    """The contents of a ``.tir`` file: ordered sections of ``KEY -> value`` (SI units).

    ``sections[name]`` maps keys to values (float or str); ``comments[(name, key)]`` keeps
    the ``$`` description of a key; ``tables[name]`` keeps table rows (``[SHAPE]``);
    ``lines[(name, key)]`` is the source line of each key (for error messages); ``header``
    keeps the ``!`` and leading ``$`` lines. Key lookup with :meth:`get` searches the data
    sections (all but ``META_SECTIONS``) in file order: Magic Formula keys are unique there.
    """

    #: Sections that describe the file rather than the tyre: never searched by key alone.
    META_SECTIONS = ('MDI_HEADER', 'UNITS')

    def __init__(self, path: str = '<tir>') -> None:
        self.path = path
        #: section -> {key: value} (float, or str where the file gives text)
        self.sections: dict[str, dict[str, Any]] = {}
        self.comments: dict[tuple[str, str], str] = {}
        self.tables: dict[str, list[Any]] = {}
        self.lines: dict[tuple[str | None, str], int] = {}
        self.header: list[str] = []

    # --- access --------------------------------------------------------------------------
    def _find(self, key: str) -> str | None:
        for name, sec in self.sections.items():
            if key in sec and name not in self.META_SECTIONS:
                return name
        return None

    def has(self, key: str) -> bool:
        """Return True if ``key`` is present in any section."""
        return self._find(key) is not None

    def get(self, key: str, default: Any = None, section: str | None = None) -> Any:
        """Return ``key`` from ``section`` (default: the first data section holding it)."""
        name = self._find(key) if section is None else section
        if name is None:
            return default
        return self.sections.get(name, {}).get(key, default)

    def where(self, key: str, section: str | None = None) -> str:
        """Return ``file:line`` of ``key`` (or the file name if the key was not read)."""
        line = self.lines.get((section or self._find(key), key))
        return f'{self.path}:{line}' if line else self.path

    def number(self, key: str, default: Any = None) -> float:
        """Return ``key`` as a float; InputError naming file:line if it is not a number."""
        value = self.get(key, default)
        if value is None:
            raise InputError(f'missing key {key}', self.path)
        if isinstance(value, str):
            try:
                return float(value)
            except ValueError:
                raise InputError(f'bad number {value!r} for {key}', self.where(key)) from None
        return float(value)

    def require(self, *keys: str) -> None:
        """Raise InputError naming the first missing key."""
        for key in keys:
            if not self.has(key):
                raise InputError(f'missing key {key}', self.path)

    def set(self, section: str, key: str, value: Any, comment: str | None = None) -> None:
        """Set ``key`` in ``section`` (created at the end if new)."""
        self.sections.setdefault(section, {})[key] = value
        if comment is not None:
            self.comments[(section, key)] = comment

    def values(self) -> dict[str, Any]:
        """Return a flat ``{key: value}`` dict of the data sections' keys (for the models)."""
        out: dict[str, Any] = {}
        for name, sec in self.sections.items():
            if name not in self.META_SECTIONS:
                for key, value in sec.items():
                    out.setdefault(key, value)
        return out


def read_tir(path: str, text: str | None = None) -> TirFile:
    """Read a ``.tir`` file into a :class:`TirFile`, converting ``[UNITS]`` to SI."""
    if text is None:
        try:
            with open(path, encoding='utf-8', errors='replace') as fh:
                text = fh.read()
        except OSError as exc:
            raise InputError(f'cannot read tyre file: {exc.strerror}', str(path)) from None
    tir = TirFile(str(path))
    section = None
    for n, line in enumerate(text.splitlines(), start=1):
        where = f'{path}:{n}'
        stripped = line.strip()
        if not stripped:
            continue
        if stripped.startswith('!') or stripped.startswith('$'):
            # Header comments are kept; '$----name' rulers are not (the writer draws its own).
            if section is None and not re.match(r'^\$-{3,}[\w\s]*$', stripped):
                tir.header.append(stripped)
            continue
        body, comment = _split_comment(stripped)
        body = body.strip()
        if not body:
            continue
        if body.startswith('['):
            m = re.match(r'^\[\s*([A-Za-z0-9_]+)\s*\]$', body)
            if not m:
                raise InputError(f'malformed section header {body!r}', where)
            section = m.group(1).upper()
            tir.sections.setdefault(section, {})
            continue
        if section is None:
            raise InputError(f'{body!r} before the first [SECTION]', where)
        if '=' not in body:
            if body.startswith('{') or _NUM.match(body.split()[0]):
                tir.tables.setdefault(section, []).append(body)
                continue
            raise InputError(f'expected KEY = value, got {body!r}', where)
        key, raw = body.split('=', 1)
        key = key.strip().upper()
        if not re.match(r'^[A-Z_][A-Z0-9_]*$', key):
            raise InputError(f'malformed key {key!r}', where)
        if key in tir.sections[section]:
            first = tir.lines[(section, key)]
            raise InputError(f'duplicate key {key} in section [{section}] (first on line '
                             f'{first})', where)
        tir.sections[section][key] = parse_value(raw, where)
        tir.lines[(section, key)] = n
        if comment:
            tir.comments[(section, key)] = comment
    if not tir.sections:
        raise InputError('no [SECTION] found: not a tyre property file', str(path))
    _to_si(tir)
    return tir


def _to_si(tir: TirFile) -> Any:
    units = tir.sections.get('UNITS', {})
    factors = []
    for q in ('LENGTH', 'FORCE', 'ANGLE', 'MASS', 'TIME', 'PRESSURE'):
        name = units.get(q, SI_UNITS[q])
        if not isinstance(name, str) or name.lower() not in UNIT_FACTORS[q]:
            raise InputError(f'unknown unit {name!r} for {q} (accepted: '
                             f'{", ".join(sorted(UNIT_FACTORS[q]))})', tir.where(q, 'UNITS'))
        factors.append(UNIT_FACTORS[q][name.lower()])
    if 'PRESSURE' not in units:
        # Adams files often omit PRESSURE; pressure is then force / length^2.
        factors[_P] = factors[_F] / factors[_L] ** 2
    if all(f == 1.0 for f in factors):
        tir.sections.setdefault('UNITS', {})
        for q, si in SI_UNITS.items():
            tir.sections['UNITS'][q] = si
        return
    for sec in tir.sections.values():
        for key, value in sec.items():
            dims = DIMENSIONS.get(key)
            if dims and isinstance(value, float):
                scale = 1.0
                for f, e in zip(factors, dims):
                    scale *= f ** e
                sec[key] = value * scale
    for q, si in SI_UNITS.items():
        tir.sections.setdefault('UNITS', {})[q] = si


def _fmt(value: Any) -> str:
    if isinstance(value, str):
        return f"'{value}'"
    v = float(value)
    if v == int(v) and abs(v) < 1e15:
        return repr(v)
    return repr(v)


def write_tir(tir: TirFile, path: str | None = None) -> str:
    """Write ``tir`` as ASCII ``.tir`` text (SI units); return the text, save if ``path``."""
    out = list(tir.header) if tir.header else ["$ written by mp3_stability (mp3_sim.tyre.tir)"]
    for name, sec in tir.sections.items():
        out.append(f'${"-" * 60}{name.lower()}')
        out.append(f'[{name}]')
        for key, value in sec.items():
            line = f'{key:<26}= {_fmt(value)}'
            comment = tir.comments.get((name, key))
            if comment:
                line = f'{line:<52} $ {comment}'
            out.append(line)
        out.extend(tir.tables.get(name, []))
    text = '\n'.join(out) + '\n'
    if path is not None:
        with open(path, 'w', encoding='utf-8') as fh:
            fh.write(text)
    return text
