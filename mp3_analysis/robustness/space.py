# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The uncertain parameters of a robustness study and their ranges (no Dask).

Ranges come from the vehicle files through ``Vehicle.parameter_ranges()`` (one
``ParameterRange(key, nominal, low, high, unit, source)`` per ranged scalar). A key that every
vehicle of the study has with the same nominal value and range (the rider, the rear unit, which
the two-wheeler shares with the three-wheeler) is one *shared* parameter: one sample column,
applied to every vehicle, so the comparison stays paired. Any other ranged key is a parameter
of its own vehicle, named ``<vehicle>:<key>`` (just ``<key>`` in a one-vehicle study).

The components of one inertia tensor (``<body>.inertia.ixx`` ... or a wheel's ``ixx``,
``iyy``) are not independent: drawn one by one they break the triangle inequality of the
principal moments in most samples (a thin wheel sits on it, iyy = ixx + izz). Each tensor is
therefore one column, ``<body>.inertia_scale``: a factor on the whole nominal tensor (which
keeps it physical), its range the largest one that keeps every component in its own range.
"""

import math
import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any, Union

from mp3_sim.errors import InputError
from mp3_sim.parameter_ranges import ParameterRange
from mp3_sim.vehicle_params import Vehicle

#: Sampling methods (:mod:`sampling`).
METHODS = ('sobol', 'lhs', 'random')


@dataclass(frozen=True)
class Parameter:
    """One sampled column: name, bounds and nominal (SI units), and where it applies.

    ``targets`` is a tuple of (vehicle name, override key) pairs, or of (vehicle name,
    override key, base value) triples for a scale column: the key then gets base x value.
    """

    name: str
    low: float
    high: float
    nominal: float
    unit: str
    source: str
    targets: tuple[tuple[Any, ...], ...]

    @property
    def shared(self) -> bool:
        """True when the column applies to more than one vehicle."""
        return len(self.targets) > 1


def vehicle_ranges(vehicle: Vehicle) -> list[ParameterRange]:
    """Return the vehicle's parameter ranges (``Vehicle.parameter_ranges()``)."""
    provider = getattr(vehicle, 'parameter_ranges', None)
    if provider is None:
        raise InputError(f"vehicle '{vehicle.name}' gives no parameter ranges "
                         '(Vehicle.parameter_ranges, the params ranges of its file)')
    return list(provider())


def build_space(vehicles: Sequence[Vehicle], subset: Sequence[str] | None = None,
                ranges: Callable[[Vehicle], Sequence[ParameterRange]] = vehicle_ranges,
                ) -> list[Parameter]:
    """Collect the study's parameters.

    Parameters
    ----------
    vehicles : list of Vehicle
        the loaded vehicles, in the order of ``--vehicles``.
    subset : list of str or None
        ``--parameters``: column names (``rider.mass``, ``mp3:steering.damping``) or bare keys
        (every column with that key); None for all.
    ranges : callable
        vehicle -> list of ParameterRange.

    Returns
    -------
    list of Parameter
        in a stable order: shared ones first, then per vehicle, each in file order.

    Raises
    ------
    InputError
        an unknown parameter name, an empty or non-finite range, or no parameter at all.
    """
    per_vehicle = {v.name: {r.key: r for r in tensor_scales(ranges(v))} for v in vehicles}
    names = [v.name for v in vehicles]
    first = per_vehicle[names[0]] if names else {}
    params = []
    for key, r in first.items():
        if len(names) > 1 and all(_same(r, per_vehicle[n].get(key)) for n in names[1:]):
            params.append(_parameter(key, r, tuple((n, key) for n in names)))
    shared = {p.name for p in params}
    for n in names:
        for key, r in per_vehicle[n].items():
            if key not in shared:
                name = f'{n}:{key}' if len(names) > 1 else key
                params.append(_parameter(name, r, ((n, key),)))
    if subset:
        params = _select(params, subset)
    if not params:
        raise InputError('no ranged parameter to sample (the vehicle files give no ranges)')
    return params


#: An inertia-tensor component key: (body prefix, component).
TENSOR_COMPONENT = re.compile(r'^(?P<body>.+?)\.(?:inertia\.)?(?P<part>ixx|iyy|izz|ixz)$')


@dataclass(frozen=True)
class TensorScale:
    """A factor on a whole inertia tensor: ``components`` maps each key to its nominal."""

    key: str
    nominal: float
    low: float
    high: float
    unit: str
    source: str
    components: tuple[tuple[str, float], ...]


#: A range of the space: one scalar's, or a factor on a whole tensor.
Range = Union[ParameterRange, TensorScale]


def tensor_scales(ranges: Sequence[ParameterRange]) -> list[Range]:
    """Replace the ranged components of each inertia tensor by one :class:`TensorScale`.

    The scale range is the intersection of every component's range divided by its nominal
    (components with a zero nominal stay zero under any scale). Other ranges pass unchanged.
    """
    groups: dict[str, list[ParameterRange]] = {}
    out: list[ParameterRange | str] = []
    for r in ranges:
        match = TENSOR_COMPONENT.match(r.key)
        if match is None:
            out.append(r)
            continue
        if match['body'] not in groups:
            groups[match['body']] = []
            out.append(match['body'])            # the group's place in file order
        groups[match['body']].append(r)
    return [_scale(item, groups[item]) if isinstance(item, str) else item for item in out]


def _scale(body: str, components: Sequence[ParameterRange]) -> TensorScale:
    low, high = 0.0, math.inf
    for r in components:
        if r.nominal > 0:
            low, high = max(low, r.low / r.nominal), min(high, r.high / r.nominal)
        elif r.nominal < 0:
            low, high = max(low, r.high / r.nominal), min(high, r.low / r.nominal)
    source = 'factor on the nominal tensor; components: ' + '; '.join(
        f'{r.key.rsplit(".", 1)[1]} {r.low:g}..{r.high:g}' for r in components)
    return TensorScale(f'{body}.inertia_scale', 1.0, low, high, '-', source,
                       tuple((r.key, float(r.nominal)) for r in components))


def _same(a: Range, b: Range | None) -> bool:
    return b is not None and (a.nominal, a.low, a.high, getattr(a, 'components', None)) == (
        b.nominal, b.low, b.high, getattr(b, 'components', None))


def _parameter(name: str, r: Range, targets: tuple[tuple[Any, ...], ...]) -> Parameter:
    low, high = float(r.low), float(r.high)
    if not (math.isfinite(low) and math.isfinite(high)) or not low < high:
        raise InputError(f"parameter {name}: empty range [{r.low}, {r.high}] (need low < high)")
    if isinstance(r, TensorScale):
        targets = tuple((veh, key, base) for veh, _scale_key in targets
                        for key, base in r.components)
    return Parameter(name, low, high, float(r.nominal), str(r.unit or ''),
                     str(r.source or ''), targets)


def _select(params: Sequence[Parameter], subset: Sequence[str]) -> list[Parameter]:
    chosen: list[Parameter] = []
    for want in subset:
        hits = [p for p in params if p.name == want or (':' not in want and any(
            t[1] == want or p.name.split(':')[-1] == want for t in p.targets))]
        if not hits:
            known = ', '.join(p.name for p in params[:12]) + (', ...' if len(params) > 12
                                                             else '')
            raise InputError(f"--parameters: unknown parameter '{want}' (ranged: {known})")
        chosen.extend(p for p in hits if p not in chosen)
    return chosen


#: Single keys of the vehicle layout, one family together.
LAYOUT_KEYS = ('gravity', 'wheelbase', 'track')


def family(param: Parameter) -> str:
    """Return the family (Sobol group) of a parameter: its vehicle part, with its vehicle.

    ``rider.mass`` -> ``rider``; ``mp3:front_wheel.tyre.lateral.pKy1`` -> ``mp3:front_wheel.tyre``;
    ``scooter_2w:steering.trail`` -> ``scooter_2w:steering``; gravity, wheelbase, track ->
    ``layout``. A shared parameter's family has no vehicle prefix (it moves both vehicles).
    """
    vehicle, _, key = param.name.rpartition(':')
    if '.tyre.' in key:
        part = key.split('.tyre.', 1)[0] + '.tyre'
    elif key in LAYOUT_KEYS:
        part = 'layout'
    else:
        part = key.split('.', 1)[0]
    return f'{vehicle}:{part}' if vehicle else part


def salib_problem(params: Sequence[Parameter], groups: bool = False) -> dict[str, Any]:
    """Return the SALib problem dict (names and bounds; families as groups when asked)."""
    problem: dict[str, Any] = {'num_vars': len(params), 'names': [p.name for p in params],
               'bounds': [[p.low, p.high] for p in params]}
    if groups:
        problem['groups'] = [family(p) for p in params]
    return problem


def group_count(params: Sequence[Parameter], groups: bool) -> int:
    """Return the number of Sobol factors: families (grouped) or parameters."""
    return len({family(p) for p in params}) if groups else len(params)


def overrides(params: Sequence[Parameter], values: Iterable[float],
              vehicle_names: Sequence[str]) -> dict[str, dict[str, float]]:
    """Per-vehicle override mappings {key: value} of one sample row (values in column order)."""
    out: dict[str, dict[str, float]] = {n: {} for n in vehicle_names}
    for p, x in zip(params, values):
        for veh, key, *base in p.targets:
            out[veh][key] = float(x) * base[0] if base else float(x)
    return out


def to_json(params: Sequence[Parameter]) -> list[dict[str, Any]]:
    """Return the parameters as JSON-ready dicts (for the run manifest and the report)."""
    return [{'name': p.name, 'low': p.low, 'high': p.high, 'nominal': p.nominal,
             'unit': p.unit, 'source': p.source, 'targets': [list(t) for t in p.targets]}
            for p in params]
