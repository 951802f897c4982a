# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The :class:`Vehicle`: a validated parameter set, its dotted-key access and overrides."""

import copy
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from mp3_sim.dotted import MISSING, assign, contains, leaf_keys, lookup
from mp3_sim.errors import InputError
from mp3_sim.parameter_ranges import ParameterRange
from mp3_sim.vehicle_params.collapse import broadcast, number
from mp3_sim.vehicle_params.ranges import (TYRE_OVERRIDES, apply_override, override_current,
                                           vehicle_parameter_ranges)
from mp3_sim.vehicle_params.schema import inertia_matrix, validate, wheel_inertia, wheel_radius
from mp3_sim.vehicle_params.tyres import WheelTyre, resolve_tyres

#: Override aliases (``--set steering_damping=2x``) -> dotted keys of the schema.
ALIASES = {
    'steering_damping': 'steering.damping',
    'caster': 'steering.caster',
    'trail': 'steering.trail',
    'wheelbase': 'wheelbase',
    'track': 'track',
    'gravity': 'gravity',
    'g': 'gravity',
    'rider_mass': 'rider.mass',
    'aero_cda': 'aero.cd_area',
    'air_density': 'aero.rho',
    'tube_offset': 'four_link.tube_offset',
    'front_damping': 'front_suspension.damping',
    'rear_damping': 'rear_suspension.damping',
    'front_tyre': 'front_wheel.tyre',
    'rear_tyre': 'rear_wheel.tyre',
}


class Vehicle:
    """A validated vehicle parameter set (SI units, ISO 8855 axes; see ``SCHEMA.md``).

    Attributes: ``name``, ``architecture`` (``three_wheeler`` | ``two_wheeler`` |
    ``whipple``), ``path`` (the file), ``data`` (nested dict of floats / lists / strings),
    ``sources`` (same shape, the source strings; ``None`` for plain-string entries).

    Examples
    --------
    The benchmark bicycle of Meijaard et al. (2007): wheel radii 0.3 m and 0.35 m, masses
    2 + 85 + 4 + 3 kg:

    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> bike = load_vehicle('benchmark_bicycle')
    >>> bike
    Vehicle('benchmark_bicycle', 'whipple', '.../config/vehicles/benchmark_bicycle.yaml')
    >>> bike.wheel_radius('rear'), bike.wheel_radius('front'), bike.total_mass()
    (0.3, 0.35, 94.0)
    >>> bike.get('wheelbase')
    1.02

    Overrides give a new, re-validated vehicle (``2x`` scales the file value):

    >>> mp3 = load_vehicle('mp3')
    >>> mp3.get('steering.damping'), mp3.with_overrides(['steering_damping=2x']).get(
    ...     'steering.damping')
    (1.0, 2.0)
    >>> mp3.with_overrides({'steering.stiffness': 3.0})
    Traceback (most recent call last):
    ...
    mp3_sim.errors.InputError: unknown override key 'steering.stiffness' for vehicle 'mp3' ...
    """

    def __init__(self, name: str, architecture: str, path: str, data: dict[str, Any],
                 sources: dict[str, Any]) -> None:
        """Wrap already collapsed trees; use :func:`load_vehicle` to build one from a file."""
        self.name = name
        self.architecture = architecture
        self.path = path
        self.data = data
        self.sources = sources
        self._tyres: dict[str, WheelTyre] | None = None

    @property
    def tyres(self) -> dict[str, WheelTyre]:
        """Each wheel's tyre resolved once (:class:`~mp3_sim.vehicle_params.tyres.WheelTyre`).

        ``{'rear': ..., 'front': ...}``: file, kind, overrides and the loaded tyre model, the
        value the models use; empty for the Whipple bicycle's non-slipping wheels.
        :func:`load_vehicle` and :meth:`with_overrides` resolve them (a bad tyre or override
        fails there).
        """
        if self._tyres is None:
            self._tyres = resolve_tyres(self.data, self.path)
        return self._tyres

    def __repr__(self) -> str:
        """Show name, architecture and file."""
        return f'Vehicle({self.name!r}, {self.architecture!r}, {self.path!r})'

    # --- access ------------------------------------------------------------------------------
    def get(self, key: str, default: object = MISSING) -> Any:
        """Return the value at a dotted key (``'steering.damping'``) or an alias of one.

        A missing key returns ``default`` when given, else raises ``KeyError(key)``.
        """
        try:
            return lookup(self.data, ALIASES.get(key, key), default)
        except KeyError:
            raise KeyError(key) from None

    def source(self, key: str) -> Any:
        """Return the source string of a dotted key (or alias)."""
        return lookup(self.sources, ALIASES.get(key, key))

    def has(self, key: str) -> bool:
        """Tell whether a dotted key (or alias) exists in this vehicle."""
        return contains(self.data, ALIASES.get(key, key))

    def leaf_keys(self) -> list[str]:
        """Return every dotted leaf key of ``data`` (e.g. ``rider.inertia.ixx``)."""
        return list(leaf_keys(self.data))

    def parameter_ranges(self) -> list[ParameterRange]:
        """Return the plausible range of every ranged scalar (``SCHEMA.md``, "Ranges").

        Returns
        -------
        list of mp3_sim.parameter_ranges.ParameterRange
            ``(key, nominal, low, high, unit, source)`` per ranged scalar of the vehicle file
            (``main_body.com.x``, ``main_body.inertia.ixx``,
            ``rear_suspension.spring.force.rate_scale``) and of its tyre files
            (``front_wheel.tyre.lateral.pKy1``); ``nominal`` is the current value. Every key
            is accepted by :meth:`with_overrides`.
        """
        return vehicle_parameter_ranges(self)

    # --- overrides ---------------------------------------------------------------------------
    def with_overrides(self, overrides: Mapping[str, object] | list[str] | tuple[str, ...] | None
                       ) -> 'Vehicle':
        """Return a new, re-validated Vehicle with some values replaced or scaled.

        ``overrides`` maps a dotted key or an alias (:data:`ALIASES`) to a number, a list, a
        string (for string entries such as tyre names), or a scale ``'2x'`` (multiply the
        current value, element-wise for lists). ``'key=value'`` strings (as given on the
        command line) are accepted in a list too. An unknown key is an :class:`InputError`.
        """
        if not overrides:
            return self
        pairs: list[tuple[str, Any]]
        if isinstance(overrides, (list, tuple)):
            pairs = []
            for item in overrides:
                if '=' not in str(item):
                    raise InputError(f"override '{item}' must be key=value or key=<factor>x")
                k, v = str(item).split('=', 1)
                pairs.append((k.strip(), v.strip()))
        else:
            pairs = list(dict(overrides).items())
        data = copy.deepcopy(self.data)
        sources = copy.deepcopy(self.sources)
        for key, raw in pairs:
            dotted = ALIASES.get(key, key)
            old = lookup(data, dotted, None)
            if old is None and _range_key_override(data, sources, dotted, key, raw):
                continue
            if old is None:
                raise InputError(
                    f"unknown override key '{key}' for vehicle '{self.name}' (use a dotted key "
                    f"of the file, e.g. steering.damping, a key of `mp3-stability params`, or "
                    f"an alias: {', '.join(sorted(ALIASES))})")
            if isinstance(old, dict):
                raise InputError(f"override key '{key}' names a group, not a value; "
                                 f"use one of its keys, e.g. {dotted}.{next(iter(old))}")
            new = _override_value(key, old, raw)
            if dotted.endswith('_wheel.tyre') and TYRE_OVERRIDES in data[dotted[:-5]]:
                raise InputError(f"override '{key}' after coefficients of the old tyre: give "
                                 'the tyre first, then its <wheel>.tyre.<file key> keys')
            assign(data, dotted, new)
            assign(sources, dotted, None if isinstance(new, str) and isinstance(old, str)
                 else broadcast(new, f'override: {key}={raw} (file value {old})'))
        where = f'{self.path} (with overrides)'
        validate(data, self.architecture, where)
        vehicle = Vehicle(self.name, self.architecture, self.path, data, sources)
        vehicle.tyres    # resolved here: a bad tyre or coefficient fails at the override
        return vehicle

    # --- derived quantities ------------------------------------------------------------------
    def wheel_radius(self, which: str) -> float:
        """Return the unloaded radius (m) of ``'front'`` or ``'rear'`` wheel (see SCHEMA.md)."""
        wheel = self.data[f'{which}_wheel']
        return wheel_radius(wheel, f'{which}_wheel', self.path)

    def bodies(self) -> list[dict[str, Any]]:
        """Return every rigid body as dicts ``{name, mass, com: [x, y, z], inertia: 3x3}``.

        Three-wheeler front parts are listed twice (``..._left``, ``..._right``; the right one
        mirrored y -> -y). Wheel inertias are ``ixx = izz`` (diametral) and ``iyy`` (spin).
        For the left assembly, the wheel, lever and steered parts lie in the wheel mid-plane
        y = +track/2 and the outer tube on its axis y = +(track/2 - tube_offset) (SCHEMA.md).
        """
        d = self.data
        out = []

        def body(name: str, b: Mapping[str, Any], y: float = 0.0,
                 com: Sequence[float] | None = None) -> None:
            x, z = com if com is not None else b['com']
            out.append({'name': name, 'mass': b['mass'], 'com': [x, y, z],
                        'inertia': inertia_matrix(b['inertia'])})

        def wheel(name: str, w: Mapping[str, Any], x: float, y: float) -> None:
            r = wheel_radius(w, name, self.path)
            m, ixx, iyy = wheel_inertia(w)
            out.append({'name': name, 'mass': m, 'com': [x, y, r],
                        'inertia': np.diag([ixx, iyy, ixx])})

        wb = d['wheelbase']
        wheel('rear_wheel', d['rear_wheel'], 0.0, 0.0)
        body('main_body', d['main_body'])
        body('handlebar', d['steering']['handlebar'])
        if self.architecture == 'whipple':
            wheel('front_wheel', d['front_wheel'], wb, 0.0)
            return out
        body('rider', d['rider'])
        if d.get('frame') == 'rigid':
            wheel('front_wheel', d['front_wheel'], wb, 0.0)
            return out
        body('rear_unit', d['rear_unit'])
        fs = d['front_suspension']
        if self.architecture == 'two_wheeler':
            wheel('front_wheel', d['front_wheel'], wb, 0.0)
            body('front_lever', fs['lever'])
            body('front_steered', fs['steered'])
            return out
        half = 0.5 * d['track']
        fl = d['four_link']
        for side, s in (('left', 1.0), ('right', -1.0)):
            wheel(f'front_wheel_{side}', d['front_wheel'], wb, s * half)
            body(f'front_lever_{side}', fs['lever'], s * half)
            body(f'front_steered_{side}', fs['steered'], s * half)
            body(f'tube_{side}', fl['tube'], s * (half - fl['tube_offset']))
        body('upper_arm', fl['upper_arm'], com=fl['upper_arm']['pivot'])
        body('lower_arm', fl['lower_arm'], com=fl['lower_arm']['pivot'])
        return out

    def total_mass(self) -> float:
        """Return the total mass (kg), rider included."""
        return float(sum(b['mass'] for b in self.bodies()))

    def mass_centre(self) -> list[float]:
        """Return the total mass centre ``[x, y, z]`` (m) in the reference configuration."""
        bs = self.bodies()
        m = sum(b['mass'] for b in bs)
        return [float(sum(b['mass'] * b['com'][k] for b in bs) / m) for k in range(3)]

    def static_front_share(self) -> float:
        """Return the static front load share (front vertical load / weight), rigid vehicle.

        With the contacts at x = 0 and x = wheelbase in the reference configuration this is
        x_G / wheelbase (moment balance about the rear contact).
        """
        return self.mass_centre()[0] / self.data['wheelbase']

    def total_inertia(self) -> NDArray[np.float64]:
        """Return the 3x3 inertia tensor (kg m^2) of the whole vehicle about its mass centre."""
        bs = self.bodies()
        g = np.array(self.mass_centre())
        total = np.zeros((3, 3))
        for b in bs:
            r = np.array(b['com']) - g
            total += b['inertia'] + b['mass'] * (r @ r * np.eye(3) - np.outer(r, r))
        return total

    def summary(self) -> str:
        """Return a short multi-line text: masses, mass centre, load split, geometry."""
        d = self.data
        st = d['steering']
        x, _y, z = self.mass_centre()
        lines = [f'{self.name} ({self.architecture}) from {self.path}',
                 f'  total mass {self.total_mass():.2f} kg, mass centre x {x:.3f} m, '
                 f'z {z:.3f} m, static front share {self.static_front_share():.3f}',
                 f"  wheelbase {d['wheelbase']:.3f} m, caster {math.degrees(st['caster']):.2f}"
                 f" deg, trail {st['trail']:.4f} m, steering damping {st['damping']:.3g} N m s"
                 '/rad']
        if self.architecture == 'three_wheeler':
            lines.append(f"  track {d['track']:.3f} m, tube offset "
                         f"{d['four_link']['tube_offset']:.3f} m")
        if 'rider' in d:
            lines.append(f"  rider {d['rider']['mass']:.1f} kg")
        lines.append('  wheel radii: rear %.4f m, front %.4f m'
                     % (self.wheel_radius('rear'), self.wheel_radius('front')))
        return '\n'.join(lines)


def _range_key_override(data: dict[str, Any], sources: dict[str, Any], dotted: str, key: str,
                        raw: Any) -> bool:
    """Apply an override by a range key that is not a plain leaf; False if it is none.

    Such keys are a point component, a table's rate scale or a tyre coefficient (SCHEMA.md).
    """
    try:
        kind, old = override_current(data, dotted)
    except (KeyError, IndexError, TypeError):
        return False
    new = _override_value(key, old, raw)
    apply_override(data, sources, dotted, kind, new, f'override: {key}={raw} (file value {old})')
    return True


def _override_value(key: str, old: Any, raw: Any) -> Any:
    if isinstance(old, str):
        if not isinstance(raw, str) or not raw:
            raise InputError(f"override '{key}' needs a name, got {raw!r}")
        return raw
    scale = None
    if isinstance(raw, str):
        text = raw.strip()
        if text.lower().endswith('x'):
            try:
                scale = float(text[:-1])
            except ValueError:
                raise InputError(f"override '{key}={raw}': bad scale factor") from None
        else:
            try:
                raw = yaml.safe_load(text)
            except yaml.YAMLError:
                raise InputError(f"override '{key}={raw}' is not a number or a list") from None
    if scale is not None:
        if not math.isfinite(scale):
            raise InputError(f"override '{key}={raw}': scale must be finite")
        return [scale * v for v in old] if isinstance(old, list) else scale * old
    if isinstance(old, list):
        if not isinstance(raw, (list, tuple)) or len(raw) != len(old):
            raise InputError(f"override '{key}' needs a list of {len(old)} numbers, "
                             f'got {raw!r}')
        return [number(v, 'override', f'{key}[{i}]') for i, v in enumerate(raw)]
    return number(raw, 'override', key)
