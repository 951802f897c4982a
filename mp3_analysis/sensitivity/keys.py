# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""From the model's parameter vector p to the vehicle's ranged keys: dp / d(key).

A ranged key (``Vehicle.parameter_ranges()``: ``rider.mass``, ``main_body.com.x``,
``rear_suspension.spring.force.rate_scale``, ``front_wheel.tyre.lateral.pKy1``...) reaches p
through the vehicle file's data map: one entry of p itself, or a few (a point component, a
spring table's forces and PCHIP slopes, which the rate scale moves linearly). Each column of
dp/d(key) is the exact slope of that map, taken as a central difference of the map (not of
any eigenvalue): the map is affine in every key the files range, so the difference is exact to
rounding, and :func:`data_jacobian` checks the affinity (the two half-differences agree) and
refuses a key whose map is not. A key that changes the model's structure (a new tyre kind, a
body appearing) has no derivative and is refused too.
"""

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from mp3_sim.errors import InputError
from mp3_sim.model import Model
from mp3_sim.parameter_ranges import ParameterRange
from mp3_sim.tyre_adapter import load_vehicle_tyres
from mp3_sim.vehicle_model import structure_key
from mp3_sim.vehicle_params.vehicle import Vehicle

#: Step of the data-map difference, as a share of the key's range.
STEP = 1e-3
#: Largest disagreement of the two half-differences (relative): the map must be affine.
AFFINE_TOL = 1e-7


class RangedKey(NamedTuple):
    """A ranged key of the vehicle, with the column of p it moves."""

    key: str
    nominal: float
    low: float
    high: float
    unit: str
    dp: NDArray[np.float64]        #: (np,) d p / d key


def select_ranges(vehicle: Vehicle, names: Sequence[str] | None = None
                  ) -> list[ParameterRange]:
    """Return the vehicle's parameter ranges, all or the ``names`` given (InputError if unknown).

    A range with low == high (a published value without spread) is skipped when all are asked
    for and refused when named (an empty range scales nothing).

    Examples
    --------
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> [(r.key, r.low, r.high, r.unit) for r in select_ranges(load_vehicle('mp3'),
    ...                                                         ['steering.trail'])]
    [('steering.trail', 0.065, 0.105, 'm')]
    """
    ranges = list(vehicle.parameter_ranges())
    if not names:
        return [r for r in ranges if r.low < r.high]
    by_key = {r.key: r for r in ranges}
    out = []
    for name in names:
        r = by_key.get(name)
        if r is None:
            shown = ', '.join(list(by_key)[:10])
            raise InputError(f"--parameters: unknown parameter '{name}' for vehicle "
                             f"'{vehicle.name}' (ranged: {shown}, ...; see mp3-stability "
                             'params)')
        if not r.low < r.high:
            raise InputError(f'--parameters: parameter {name}: empty range [{r.low:g}, '
                             f'{r.high:g}] (need low < high)')
        out.append(r)
    return out


def _p_of(model: Model, vehicle: Vehicle, key: str, value: float, where: str
          ) -> NDArray[np.float64]:
    moved = vehicle.with_overrides({key: float(value)})
    tyres = load_vehicle_tyres(moved)
    if structure_key(moved, model.variant, tyres) != where:
        raise InputError(f'parameter {key} changes the structure of the model (not only its '
                         'numbers): no derivative')
    return model.definition.param.values(moved, tyres)


def data_jacobian(model: Model, ranges: Sequence[ParameterRange]) -> list[RangedKey]:
    """Return a :class:`RangedKey` per range: the slope dp/d(key) of the data map at nominal.

    Raises InputError for a key that changes the structure or whose map is not affine.
    """
    vehicle = model.vehicle
    where = structure_key(vehicle, model.variant, model.tyres)
    out = []
    for r in ranges:
        h = STEP * (r.high - r.low)
        up, down = (_p_of(model, vehicle, r.key, r.nominal + s * h, where) for s in (1, -1))
        slope = (up - down) / (2 * h)
        bend = np.abs(up - 2 * model.p + down).max() / max(h * np.abs(slope).max(), 1e-300)
        if bend > AFFINE_TOL:
            raise InputError(f'parameter {r.key}: the model numbers are not affine in it '
                             f'(relative bend {bend:.2g}); no exact derivative')
        out.append(RangedKey(r.key, float(r.nominal), float(r.low), float(r.high),
                             str(r.unit or ''), slope))
    return out
