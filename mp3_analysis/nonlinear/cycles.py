# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Limit-cycle branches of a vehicle mode, continued in speed from its Hopf point.

The vehicle DAE (:mod:`.vehicle`: speed held, drive force algebraic; or :mod:`.throttle`:
drive force constant, the continuation parameter, speed free) is discretized by collocation
(:mod:`.collocation`) and continued by pseudo-arclength (:mod:`.continuation`) from the cycle
that the l1 law predicts just beside the Hopf point. The branch stops at the end of the speed
range (the cycles' held or mean speed), at ``max_steer`` of steer amplitude (beyond the tyre
and contact models' range, as the simulator's own limit), or after ``n_points`` cycles.
"""

import math
from typing import Any, NamedTuple

import numpy as np

from mp3_analysis.nonlinear.collocation import Collocation
from mp3_analysis.nonlinear.continuation import (
    Continuation,
    Fold,
    HopfStart,
    OrbitPoint,
    branch_from_hopf,
    folds,
)
from mp3_analysis.nonlinear.vehicle import HopfPoint
from mp3_sim.model import Model

#: Steer amplitude (rad) of the first cycle beside the Hopf point: small, for the l1 law.
FIRST_STEER = math.radians(0.2)
#: Largest steer amplitude (rad) followed: about the simulator's max_steer / 2.
MAX_STEER = 0.6


class CycleBranch(NamedTuple):
    """A branch of cycles with the problem it was solved on."""

    hopf: HopfPoint         #: where it starts (speed held, or at a throttle)
    col: Collocation
    cont: Continuation
    points: list[OrbitPoint]
    folds: list[Fold]

    def speed(self, point: OrbitPoint) -> float:
        """Forward speed (m/s) of a cycle: the held speed, or the mean speed (throttle)."""
        return self.hopf.dae.speed(self.col, point.v)

    def fold_speed(self, fold: Fold) -> float:
        """Forward speed (m/s) at a fold (:class:`.continuation.Fold`)."""
        return self.hopf.dae.speed(self.col, fold.v)

    def fold_force(self, fold: Fold) -> float:
        """Mean drive force (N) at a fold."""
        return self.hopf.dae.drive_force(self.col, fold.v)

    def amplitude(self, point: OrbitPoint, name: str) -> float:
        """Half peak-to-peak of model state ``name`` on the cycle (its unit, rad for angles)."""
        return self.col.amplitude(point.v, self.hopf.dae.index(name))

    def rows(self) -> list[dict[str, Any]]:
        """One dict per cycle: speed, period, steer and roll amplitude, Floquet, stability."""
        fold_at = {f.nearest for f in self.folds}
        out = []
        dae = self.hopf.dae
        for k, p in enumerate(self.points):
            lead = p.multipliers[:4]
            out.append({
                'drive': dae.kind, 'speed_mps': self.speed(p), 'period_s': p.period,
                'freq_hz': 1.0 / p.period,
                'steer_amp_deg': math.degrees(self.amplitude(p, 'delta')),
                'roll_amp_deg': math.degrees(self.amplitude(p, 'phi')),
                'floquet_max_abs': float(np.abs(p.multipliers).max()),
                'floquet_leading': ';'.join(f'{z.real:.6g}{z.imag:+.6g}j' for z in lead),
                'stable': bool(p.stable), 'fold': k in fold_at,
                'drive_force_mean_n': dae.drive_force(self.col, p.v),
                'newton_iterations': p.iterations, 'residual': p.residual})
        return out


def cycle_branch(hp: HopfPoint, speed_range: tuple[float, float], n_points: int = 30,
                 n_elements: int = 40, degree: int = 4, fast_model: Model | None = None,
                 max_steer: float = MAX_STEER, ds_max: float = 0.5) -> CycleBranch:
    """Continue the cycles born at the Hopf point ``hp`` within ``speed_range`` (m/s).

    ``fast_model``: a (compiled) Model of the same vehicle whose functions evaluate the
    collocation points (the numbers are the same; see :meth:`.vehicle.VehicleDAE.pointwise`).
    ``ds_max``: the largest arclength step, in the metric's units (about m/s of speed).
    ``speed_range`` bounds the cycles' speed (held, or mean under a constant drive force).
    """
    dae, h = hp.dae, hp.hopf
    col = Collocation(dae.phi, n_elements, degree, consts=dae.consts,
                      pointwise=dae.pointwise(n_elements * degree, fast_model))
    coeff = h.amplitude_coefficients()
    steer = dae.index('delta')
    # metric: a state counts 1 when its amplitude changes by what 1 m/s beyond the Hopf
    # point gives (the l1 law), or its steady value by what 1 m/s of speed changes; per is
    # the parameter's change that moves the steady state's speed by 1 m/s (1 when held)
    per = 1.0 / dae.speed_per_parameter(hp)
    shift = np.abs(np.linalg.solve(hp.at.A, hp.at.F_a)) * per
    law = coeff * math.sqrt(per)
    scales = np.maximum(np.maximum(law, shift), 1e-3 * law.max())
    cont = Continuation(col, scales, a_scale=per, T_scale=2 * math.pi / h.omega, tol=1e-7,
                        res_tol=1e-8)
    da = h.cycle_side() * (FIRST_STEER / coeff[steer]) ** 2
    lo, hi = speed_range

    def keep_going(p: OrbitPoint) -> bool:
        return lo <= dae.speed(col, p.v) <= hi and col.amplitude(p.v, steer) < max_steer
    start = HopfStart(hp.y0, hp.w0, hp.a0, hp.at, h)
    points = branch_from_hopf(cont, start, da, n_points, ds_max=ds_max, keep_going=keep_going)
    return CycleBranch(hp, col, cont, points, folds(points, cont.metric, cont))
