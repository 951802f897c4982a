# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sensitivities over a sweep: every named mode at every speed, and every critical speed.

Rows (docs/contracts.md, `mp3-stability sensitivity`): per speed, mode and ranged key the
eigenvalue, d lambda / d key (raw, per unit of the key) and range-scaled (times high - low),
and the eigenvalue's separation from its nearest neighbour; per critical speed of a named
branch (:meth:`EigenSweep.crossings`) and key, dv*/d key = -(d Re lambda/d key)/(d Re lambda/dV)
raw and range-scaled.
"""

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.sensitivity.exact import (Eigenpair, TrimDerivatives, eigenpair,
                                            eigenvalue_derivatives, trim_derivatives)
from mp3_analysis.sensitivity.keys import RangedKey, data_jacobian, select_ranges
from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.trim import TrimResult, newton

MODES = ('capsize', 'weave', 'wobble')
MODE_FIELDS = ['vehicle', 'model', 'radius_m', 'speed_mps', 'mode', 're', 'im', 'separation',
               'parameter', 'unit', 'low', 'high', 'dre_dp', 'dim_dp', 'dre_scaled',
               'dim_scaled']
CRITICAL_FIELDS = ['vehicle', 'model', 'radius_m', 'mode', 'direction', 'speed_mps',
                   'dre_dv', 'parameter', 'unit', 'low', 'high', 'dv_dp', 'dv_scaled']

#: One output row: field name -> value (the fields of :data:`MODE_FIELDS` or
#: :data:`CRITICAL_FIELDS`).
Row = dict[str, Any]


def _key_derivatives(d_p: NDArray[np.complex128], keys: Sequence[RangedKey]
                     ) -> NDArray[np.complex128]:
    """Return d lambda / d key (complex, one per key) from d lambda / dp and the data map."""
    return np.array([d_p @ k.dp for k in keys])


def mode_rows(sweep: EigenSweep, keys: Sequence[RangedKey], *,
              modes: Sequence[str] = MODES) -> list[Row]:
    """One row per speed, named mode and key (fields :data:`MODE_FIELDS`).

    A mode that no root is at a speed (:meth:`EigenSweep.mode_series` is nan there) has no
    rows at that speed.
    """
    out: list[Row] = []
    for k, trim in enumerate(sweep.trims):
        if not trim.converged:
            continue
        a, _b = trim.linearize()
        moves: TrimDerivatives | None = None
        for mode in modes:
            target = sweep.mode_series(mode)[k]
            if not np.isfinite(target):     # no root is this mode at this speed: no row
                continue
            pair = eigenpair(a, target)
            moves = moves or trim_derivatives(trim)
            d_key = _key_derivatives(eigenvalue_derivatives(trim, pair, moves)[0], keys)
            head = _head(sweep) | {'speed_mps': float(trim.speed), 'mode': mode,
                                   're': pair.value.real, 'im': abs(pair.value.imag),
                                   'separation': pair.separation}
            sign = -1.0 if pair.value.imag < 0 else 1.0     # rows use the im >= 0 member
            for key, d in zip(keys, d_key):
                width = key.high - key.low
                out.append(head | _key_fields(key) | {
                    'dre_dp': d.real, 'dim_dp': sign * d.imag, 'dre_scaled': d.real * width,
                    'dim_scaled': sign * d.imag * width})
    return out


def _head(sweep: EigenSweep) -> Row:
    model = sweep.model
    return {'vehicle': model.vehicle.name, 'model': model.variant,
            'radius_m': float(sweep.radius)}


def _key_fields(key: RangedKey) -> Row:
    return {'parameter': key.key, 'unit': key.unit, 'low': key.low, 'high': key.high}


def critical_point(sweep: EigenSweep, crossing: Mapping[str, Any]
                   ) -> tuple[TrimResult, Eigenpair]:
    """Steady state and eigenpair at a crossing of :meth:`EigenSweep.crossings`."""
    v = crossing['speed_mps']
    near = min(sweep.trims, key=lambda t: abs(t.speed - v))
    trim = newton(sweep.model, v, sweep.radius, near.x, near.z, near.u)
    a, _b = trim.linearize()
    target = complex(0.0, 2 * math.pi * crossing['freq_hz'])
    return trim, eigenpair(a, target)


def critical_rows(sweep: EigenSweep, keys: Sequence[RangedKey], *,
                  modes: Sequence[str] = MODES) -> list[Row]:
    """One row per critical speed of a named branch and key (fields :data:`CRITICAL_FIELDS`)."""
    out: list[Row] = []
    for crossing in sweep.crossings(modes):
        trim, pair = critical_point(sweep, crossing)
        if not trim.converged:
            continue
        d_p, d_v = eigenvalue_derivatives(trim, pair)
        d_key = _key_derivatives(d_p, keys)
        head = _head(sweep) | {'mode': crossing['mode'], 'direction': crossing['direction'],
                               'speed_mps': float(crossing['speed_mps']), 'dre_dv': d_v.real}
        for key, d in zip(keys, d_key):
            dv = -d.real / d_v.real
            out.append(head | _key_fields(key) | {'dv_dp': dv,
                                                  'dv_scaled': dv * (key.high - key.low)})
    return out


def sensitivities(model: Model, speeds: Sequence[float], radius: float = math.inf, *,
                  names: Sequence[str] | None = None
                  ) -> tuple[EigenSweep, list[Row], list[Row]]:
    """Run the sweep and both row sets: (sweep, mode rows, critical rows).

    ``names``: the ranged keys to differentiate by (default every ranged key of the vehicle).
    """
    keys = data_jacobian(model, select_ranges(model.vehicle, names))
    sweep = EigenSweep(model, speeds, radius)
    return sweep, mode_rows(sweep, keys), critical_rows(sweep, keys)
