# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Ranged parameters: the plausible interval of every estimate (issue 13; no ROS imports).

A number in a vehicle file (``config/vehicles/SCHEMA.md``, "Ranges") or an MF-MC tyre file
(``config/tyres/README.md``, "Ranges") may carry ``range`` next to ``value``::

    trail:   {value: 0.085, range: [0.065, 0.105], source: "estimate: ..."}
    com:     {value: [0.74, 0.50], range: [[0.68, 0.44], [0.80, 0.56]], source: "..."}
    inertia: {value: {ixx: 8.5, ...}, range: {ixx: [6.0, 12.0], ...}, source: "..."}
    force:   {value: [...], range: {rate_scale: [0.7, 1.4]}, source: "..."}

Each ranged scalar gets a key that is also an override key (:meth:`Vehicle.with_overrides`,
``--set``): the dotted key (``steering.trail``), a point component (``main_body.com.x``,
``.z``), an inertia component (``main_body.inertia.ixx``), a table's rate scale
(``rear_suspension.spring.force.rate_scale``, nominal 1) or a tyre coefficient through its
wheel (``front_wheel.tyre.lateral.pKy1``). A range is a closed interval ``low <= value <=
high``; a malformed, inverted or violated range is an :class:`InputError` of one line naming
the file and the key.
"""

import math
from collections.abc import Callable, Iterator, Mapping
from typing import Any, NamedTuple

from mp3_sim.errors import InputError


class ParameterRange(NamedTuple):
    """One ranged scalar: dotted key, nominal value, plausible interval, SI unit, source text."""

    key: str
    nominal: float
    low: float
    high: float
    unit: str
    source: str


class Parameter(NamedTuple):
    """One listed parameter (ranged or not); ``low``/``high`` are None when it has no range.

    ``value`` is a float, or a list of floats for a table column.
    """

    key: str
    value: float | list[float]
    unit: str
    low: float | None
    high: float | None
    source: str

#: Names of the components of a point ``[x, z]``.
POINT_AXES = ('x', 'z')
#: The scalar that ranges a spring table (see SCHEMA.md).
RATE_SCALE = 'rate_scale'
#: The wheels whose tyre coefficients are addressed as ``<wheel>.tyre.<section>.<coef>``.
WHEELS = ('front_wheel', 'rear_wheel')

_REL_TOL = 1e-12

# Unit by the last part of a vehicle key (first match in order), then by its group.
_VEHICLE_UNITS = (
    (('mass',), 'kg'), (('ixx', 'iyy', 'izz', 'ixz'), 'kg m^2'), (('caster',), 'rad'),
    (('gravity',), 'm/s^2'), (('rho',), 'kg/m^3'), (('cd_area',), 'm^2'),
    (('stroke',), 'm'), (('force',), 'N'), (('gear_ratio', RATE_SCALE), '-'),
)
_DAMPING_UNITS = {'steering': 'N m s/rad', 'frame_twist': 'N m s/rad',
                  'rear_twist': 'N m s/rad', 'rider_lean': 'N m s/rad'}
_TYRE_UNITS = {
    'unloaded_radius': 'm', 'crown_radius': 'm', 'width': 'm', 'fz0': 'N',
    'radial_stiffness': 'N/m', 'radial_damping': 'N s/m', 'c1': 'm/N', 'c2': 's/N',
    'c3': 's^2/(N m)', 'longitudinal_carcass_stiffness': 'N/m', 'damping': 'N s/m',
    'v_low': 'm/s',
}


def vehicle_unit(key: str) -> str:
    """Return the SI unit of a vehicle key (``main_body.com.x`` -> ``m``)."""
    parts = key.split('.')
    last = parts[-1]
    if last in ('mass_share', 'inertia_share') or 'com_offset' in parts:
        return '-'      # shares of the rider; the offset in the rider's radii of gyration
    if parts[-2:-1] == ['engine_spin'] and last == 'inertia':
        return 'kg m^2'
    if last == 'stiffness' and parts[0] in ('frame_twist', 'rear_twist', 'rider_lean'):
        return 'N m/rad'
    for names, unit in _VEHICLE_UNITS:
        if last in names:
            return unit
    if last == 'damping':
        return _DAMPING_UNITS.get(parts[0], 'N s/m')
    return 'm'     # lengths: points, radii, wheelbase, track, trail, tube_offset


def tyre_unit(section: str, coefficient: str) -> str:
    """Return the SI unit of a tyre coefficient (``-`` for the Magic Formula's shape factors)."""
    return _TYRE_UNITS.get(coefficient, '-')


def _pair(rng: object, key: str, path: str) -> tuple[float, float]:
    ok = (isinstance(rng, (list, tuple)) and len(rng) == 2
          and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                  and math.isfinite(x) for x in rng))
    if not ok or not isinstance(rng, (list, tuple)):
        raise InputError(f'{key}: range must be [low, high] (two finite numbers), got {rng!r}',
                         where=path)
    lo, hi = float(rng[0]), float(rng[1])
    if lo > hi:
        raise InputError(f'{key}: range [{lo:g}, {hi:g}] is inverted (low > high)', where=path)
    return lo, hi


def check_range(key: str, nominal: float, rng: object, path: str) -> tuple[float, float]:
    """Return ``(low, high)`` of a scalar's range; InputError if malformed or violated."""
    lo, hi = _pair(rng, key, path)
    tol = _REL_TOL * max(1.0, abs(lo), abs(hi))
    if not lo - tol <= nominal <= hi + tol:
        raise InputError(f'{key} = {nominal:g} outside its range [{lo:g}, {hi:g}]', where=path)
    return lo, hi


def _split_range(key: str, value: Any, rng: Any, path: str) -> Iterator[tuple[str, Any, Any]]:
    """Yield ``(scalar key, nominal, range pair)`` for a value of any shape and its range."""
    if isinstance(value, dict):
        if not isinstance(rng, dict) or set(rng) != set(value):
            raise InputError(f'{key}: range must give [low, high] for each of '
                             f'{", ".join(value)}', where=path)
        for comp, v in value.items():
            yield f'{key}.{comp}', v, rng[comp]
    elif isinstance(value, list):
        if isinstance(rng, dict):
            if set(rng) != {RATE_SCALE}:
                raise InputError(f'{key}: a table is ranged by {{{RATE_SCALE}: [low, high]}}',
                                 where=path)
            yield f'{key}.{RATE_SCALE}', 1.0, rng[RATE_SCALE]
            return
        point = len(value) == len(POINT_AXES)
        if not (point and isinstance(rng, list) and len(rng) == 2
                and all(isinstance(r, list) and len(r) == len(value) for r in rng)):
            raise InputError(f'{key}: range of a point must be [[low_x, low_z], '
                             f'[high_x, high_z]], got {rng!r}', where=path)
        for i, axis in enumerate(POINT_AXES):
            yield f'{key}.{axis}', value[i], [rng[0][i], rng[1][i]]
    else:
        yield key, value, rng


def _walk(node: object, key: str) -> Iterator[tuple[str, dict[str, Any]]]:
    """Yield ``(dotted key, {value, range?, source?} node)`` for every leaf of a raw tree."""
    if isinstance(node, dict):
        if 'value' in node:
            yield key, node
            return
        for k, v in node.items():
            yield from _walk(v, f'{key}.{k}' if key else str(k))


def file_ranges(raw: Mapping[str, Any], path: str, *,
                unit_of: Callable[[str], str] = vehicle_unit, prefix: str = '',
                default_source: Callable[[str], object] | None = None) -> list[ParameterRange]:
    """Return the :class:`ParameterRange` list of a raw (uncollapsed) YAML tree.

    ``raw``: the parsed file; ``path``: for messages; ``unit_of(key)`` gives the unit;
    ``prefix`` is put before every key (``front_wheel.tyre.``); ``default_source(key)`` gives
    the source of a node without one. Raises InputError on a bad range (see module docstring).
    """
    out = []
    for key, node in _walk(raw, ''):
        if 'range' not in node:
            continue
        value = node['value']
        src = node.get('source', node.get('estimate'))
        if src is None and default_source is not None:
            src = default_source(key)
        for sub, nominal, rng in _split_range(prefix + key, value, node['range'], path):
            if isinstance(nominal, bool) or not isinstance(nominal, (int, float)):
                raise InputError(f'{sub} must be a number to carry a range', where=path)
            lo, hi = check_range(sub, float(nominal), rng, path)
            out.append(ParameterRange(sub, float(nominal), lo, hi,
                                      unit_of(sub[len(prefix):]), '' if src is None else
                                      str(src)))
    return out


def section_file_ranges(raw: Mapping[str, Any], path: str,
                        prefix: str = '') -> list[ParameterRange]:
    """Return the :class:`ParameterRange` list of a sectioned tyre file (MF-MC YAML).

    Keys are ``prefix + '<section>.<coefficient>'``; a coefficient without its own source
    takes its section's ``source``. Raises InputError (file and key) on a bad range.
    """
    sections = {k: v for k, v in raw.items() if isinstance(v, dict)}

    def section_source(key: str) -> object:
        return sections[key.split('.')[0]].get('source')

    return file_ranges(sections, path, unit_of=lambda k: tyre_unit(*k.split('.', 1)),
                       prefix=prefix, default_source=section_source)
