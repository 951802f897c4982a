# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Every parameter of a vehicle, its range, and overrides by range key (no ROS imports).

The keys (``config/vehicles/SCHEMA.md``, "Ranges"): dotted vehicle keys, point components
(``main_body.com.x``), inertia components (``main_body.inertia.ixx``), a spring table's rate
scale (``rear_suspension.spring.force.rate_scale``) and tyre coefficients through the wheel
(``front_wheel.tyre.lateral.pKy1``, ``<wheel>.tyre.<file key>``, see
:mod:`mp3_sim.tyre.overrides`). :func:`vehicle_parameter_ranges` and
:func:`vehicle_parameters` list them; :func:`override_current` and :func:`apply_override`
let :meth:`mp3_sim.vehicle_params.Vehicle.with_overrides` accept every one of them, and
:func:`check_file_ranges` is the loader's check of a file's ranges (and its tyres').
Tyre overrides are kept in the vehicle data as ``data[<wheel>]['tyre_overrides'][<file key>]``
and applied when the model loads the tyre (:func:`mp3_sim.tyre.overrides.load_tyre_with`).
"""

from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from mp3_sim.dotted import assign, lookup
from mp3_sim.errors import InputError
from mp3_sim.parameter_ranges import (POINT_AXES, RATE_SCALE, WHEELS, Parameter,
                                      ParameterRange, file_ranges, vehicle_unit)
from mp3_sim.tyre import resolve_tyre_path
from mp3_sim.tyre.overrides import (check_tyre_override, raw_yaml, tyre_coefficients,
                                    tyre_ranges, tyre_sources, tyre_unit)

if TYPE_CHECKING:
    from mp3_sim.vehicle_params.vehicle import Vehicle

#: Key under a wheel holding its tyre-coefficient overrides ``{file key: value}``.
TYRE_OVERRIDES = 'tyre_overrides'
#: Wheels without a tyre file.
NO_TYRE = ('noslip',)
#: Key next to a spring table holding the rate scale applied to its file forces.
RATE_STORE = 'force_rate_scale'


def split_tyre_key(dotted: str) -> tuple[str, str] | None:
    """Return ``(wheel, file key)`` of a ``<wheel>.tyre.<file key>`` key, else None."""
    wheel, _, rest = dotted.partition('.tyre.')
    if wheel in WHEELS and rest:
        return wheel, rest
    return None


def tyre_name(data: Mapping[str, Any], wheel: str) -> str | None:
    """Return the tyre file name of ``wheel`` (None if it has no tyre file)."""
    name = data.get(wheel, {}).get('tyre') if isinstance(data.get(wheel), dict) else None
    return None if name is None or name in NO_TYRE else name


def override_current(data: dict[str, Any], dotted: str) -> tuple[str, Any]:
    """Return ``(kind, current value)`` of a range key that is not a plain leaf of ``data``.

    ``kind`` is ``'tyre'``, ``'rate'`` (a table's rate scale, current value 1) or ``'point'``.
    Raises KeyError if ``dotted`` is none of them.
    """
    tyre_key = split_tyre_key(dotted)
    if tyre_key is not None:
        wheel, key = tyre_key
        name = tyre_name(data, wheel)
        if name is None:
            raise KeyError(dotted)
        done = data[wheel].get(TYRE_OVERRIDES, {})
        if key in done:
            return 'tyre', done[key]
        check_tyre_override(name, key, tyre_coefficients(name).get(key, 0.0))  # names a bad key
        return 'tyre', tyre_coefficients(name)[key]
    if '.' not in dotted:
        raise KeyError(dotted)
    parent, last = dotted.rsplit('.', 1)
    node = lookup(data, parent)
    if last == RATE_SCALE and parent.endswith('.force') and isinstance(node, list):
        return 'rate', lookup(data, parent.rsplit('.', 1)[0]).get(RATE_STORE, 1.0)
    if last in POINT_AXES and isinstance(node, list) and len(node) == len(POINT_AXES):
        return 'point', node[POINT_AXES.index(last)]
    raise KeyError(dotted)


def apply_override(data: dict[str, Any], sources: dict[str, Any], dotted: str, kind: str,
                   new: Any, note: object) -> None:
    """Write ``new`` (a float) for a key of :func:`override_current`'s ``kind`` into the trees."""
    if kind == 'tyre':
        tyre_key, name = split_tyre_key(dotted), None
        if tyre_key is not None:
            name = tyre_name(data, tyre_key[0])
        if tyre_key is None or name is None:   # override_current gave 'tyre': cannot happen
            raise KeyError(dotted)
        wheel, key = tyre_key
        new = check_tyre_override(name, key, new)
        for tree, value in ((data, new), (sources, note)):
            tree[wheel].setdefault(TYRE_OVERRIDES, {})[key] = value
        return
    parent, last = dotted.rsplit('.', 1)
    node = lookup(data, parent)
    if kind == 'point':
        node[POINT_AXES.index(last)] = float(new)
        return
    table = lookup(data, parent.rsplit('.', 1)[0])
    now = table.get(RATE_STORE, 1.0)
    if now == 0.0:
        raise InputError(f'{dotted}: a table scaled to a rate of 0 cannot be rescaled')
    force = np.asarray(node, dtype=float)
    f0 = float(np.interp(0.0, table['stroke'], force))
    # scales compose about the same stroke-0 force: the file table times the new scale
    node[:] = [float(f) for f in f0 + float(new) / now * (force - f0)]
    table[RATE_STORE] = float(new)
    assign(sources, parent, note)
    lookup(sources, parent.rsplit('.', 1)[0])[RATE_STORE] = note


def _raw_file(vehicle: 'Vehicle') -> dict[str, Any]:
    return raw_yaml(vehicle.path)


def check_file_ranges(raw: Mapping[str, Any], data: Mapping[str, Any], path: str) -> None:
    """Refuse a bad range in a vehicle file or in the tyre files it names (InputError).

    ``raw`` is the parsed file, ``data`` its collapsed tree. A nominal outside its range, an
    inverted or malformed range gives one line naming the file (vehicle or tyre) and the key.
    """
    file_ranges(raw, path)
    for wheel in WHEELS:
        name = tyre_name(data, wheel)
        if name is not None:
            tyre_ranges(name)


def vehicle_parameter_ranges(vehicle: 'Vehicle') -> list[ParameterRange]:
    """Return one :class:`ParameterRange` per ranged scalar of the vehicle and its tyres.

    ``nominal`` is the vehicle's current value (the file's, unless overridden); ``low`` and
    ``high`` are the files' ranges. Tyre keys are ``<wheel>.tyre.<section>.<coefficient>``.
    """
    out = []
    for r in file_ranges(_raw_file(vehicle), vehicle.path):
        out.append(r._replace(nominal=current_value(vehicle, r.key)))
    for wheel in WHEELS:
        name = tyre_name(vehicle.data, wheel)
        if name is None:
            continue
        for r in tyre_ranges(name, prefix=f'{wheel}.tyre.'):
            out.append(r._replace(nominal=current_value(vehicle, r.key)))
    return out


def current_value(vehicle: 'Vehicle', key: str) -> float:
    """Return the current value of any range key of ``vehicle`` (float)."""
    try:
        return float(lookup(vehicle.data, key))
    except KeyError:
        return float(override_current(vehicle.data, key)[1])


def vehicle_parameters(vehicle: 'Vehicle') -> list[Parameter]:
    """Return a :class:`Parameter` for every numeric parameter of the vehicle and its tyres.

    Scalars and inertia components one row each, points one row per component, spring-table
    columns one row holding the list (plus the ranged ``rate_scale`` row), tyre coefficients
    as ``<wheel>.tyre.<section>.<coefficient>``. Ranged rows carry ``low``/``high``.
    """
    ranges = {r.key: r for r in vehicle_parameter_ranges(vehicle)}
    rows = []
    for key, value in _numeric_leaves(vehicle.data):
        src = _source(vehicle.sources, key)
        if isinstance(value, list) and _is_point(key, value):
            for axis, v in zip(POINT_AXES, value):
                rows.append(_row(f'{key}.{axis}', v, vehicle_unit(key), src, ranges))
            continue
        rows.append(_row(key, value, vehicle_unit(key), src, ranges))
        if f'{key}.{RATE_SCALE}' in ranges:
            rows.append(_row(f'{key}.{RATE_SCALE}', current_value(vehicle, f'{key}.{RATE_SCALE}'),
                             '-', src, ranges))
    for wheel in WHEELS:
        name = tyre_name(vehicle.data, wheel)
        if name is not None:
            rows += _tyre_rows(vehicle.data[wheel], wheel, name, ranges)
    return rows


def _tyre_rows(wheel_data: Mapping[str, Any], wheel: str, name: str,
               ranges: Mapping[str, ParameterRange]) -> list[Parameter]:
    done = wheel_data.get(TYRE_OVERRIDES, {})
    srcs = tyre_sources(name)
    path = resolve_tyre_path(name)
    fallback = (f'tyre {name}: a fit without ranges (config/tyres/README.md)' if not srcs
                else f"tyre {name}: not in the file, the reader's default")
    return [_row(f'{wheel}.tyre.{key}', done.get(key, value), tyre_unit(path, key),
                 srcs.get(key, fallback), ranges)
            for key, value in tyre_coefficients(name).items()]


def _row(key: str, value: float | list[float], unit: str, source: str,
         ranges: Mapping[str, ParameterRange]) -> Parameter:
    r = ranges.get(key)
    if r is not None:
        return Parameter(key, value, r.unit, r.low, r.high, r.source)
    return Parameter(key, value, unit, None, None, source or '')


def _is_point(key: str, value: list[float]) -> bool:
    return len(value) == len(POINT_AXES) and not key.rsplit('.', 1)[0].endswith('spring')


def _numeric_leaves(tree: Mapping[str, Any],
                    prefix: str = '') -> Iterator[tuple[str, float | list[float]]]:
    for k, v in tree.items():
        key = f'{prefix}.{k}' if prefix else str(k)
        if k in (TYRE_OVERRIDES, RATE_STORE):
            continue
        if isinstance(v, dict):
            yield from _numeric_leaves(v, key)
        elif isinstance(v, (float, int)) and not isinstance(v, bool):
            yield key, float(v)
        elif isinstance(v, list):
            yield key, [float(x) for x in v]


def _source(sources: Mapping[str, Any], key: str) -> str:
    try:
        s = lookup(sources, key)
    except KeyError:
        return ''
    return s if isinstance(s, str) else ''


__all__ = ['ParameterRange', 'Parameter', 'TYRE_OVERRIDES', 'vehicle_parameter_ranges',
           'vehicle_parameters', 'override_current', 'apply_override', 'split_tyre_key',
           'current_value', 'tyre_name', 'check_file_ranges']
