# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The paper's virtual-driver method of finding steady states, and its check against trim.

A closed-loop simulation (:class:`mp3_driver.controller.VirtualDriver` on the model) first
reaches the circle (or the straight line) at ``v_start``, then raises the speed very slowly
(``acceleration``, m/s^2) along the same path, so that every instant is quasi-steady. Roll,
steer, steering torque, drive force, pitch and yaw rate are sampled against speed.

Stepping: :class:`mp3_sim.stepper.Stepper` (fixed-step RK4, loop in CasADi) in chunks of
``hold`` seconds with the driver's command held constant over each chunk (zero-order hold,
default 5 ms = 5 steps of 1 ms: the driver's loops are below 2 Hz, so the hold's 2.5 ms
mean delay costs nothing, and one CasADi call per chunk instead of per step).

What the samples are: the state at the instant the measured speed crosses a sample speed.
The ramp makes each sample lag the true steady state slightly (the loops track a moving
reference); the residual column reports ``max |f(x, z, u)|`` at the sample, which is at least
the ramp's own acceleration. The drive force is reported less ``m a`` (the ramp's inertia),
so it compares with a steady state's. The lag grows with ``acceleration``: halve it to check.
"""

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_driver.controller import VirtualDriver
from mp3_sim.errors import InputError
from mp3_sim.simulate import initial_state
from mp3_sim.stepper import Stepper
from mp3_sim.trim import sweep as trim_sweep
from mp3_sim.model import Model

ROW_KEYS = ('roll_rad', 'steer_rad', 'steering_torque_nm', 'drive_force_n', 'pitch_rad',
            'yaw_rate_rps', 'residual')


class QuasiSteadyResult(list):
    """Rows (dicts like ``TrimResult.row()`` plus ``speed_mps``), with a run status.

    ``status``: 'completed' | 'capsized' | 'diverged' | 'not_settled'; ``reason``: text.
    """

    def __init__(self, rows: list[dict[str, float]], status: str = 'completed',
                 reason: str = '') -> None:
        """Store the rows and the status."""
        super().__init__(rows)
        self.status = status
        self.reason = reason


def _pitch(model: Model, x: NDArray[np.float64], z: NDArray[np.float64],
           u: NDArray[np.float64]) -> float:
    if 'theta3' in model.state_names:
        return float(x[model.index('theta3')])
    out = model.outputs(x, z if model.nz else None, u)
    return float(out['q_full'][model.defn.coords_full.index('theta3')])


def _row(model: Model, speed: float, x: NDArray[np.float64], z: NDArray[np.float64],
         u: NDArray[np.float64], ramp_force: float = 0.0) -> dict[str, float]:
    zz = z if model.nz else None
    f = model.f(x, zz, u)
    row = {'speed_mps': float(speed),
           'roll_rad': float(x[model.index('phi')]),
           'steer_rad': float(x[model.index('delta')]),
           'steering_torque_nm': float(u[0]), 'drive_force_n': float(u[1]) - ramp_force,
           'pitch_rad': _pitch(model, x, z, u),
           'yaw_rate_rps': float(x[model.index('r')]),
           'residual': float(np.max(np.abs(f)))}
    return row


def _sample_speeds(v_start: float, v_end: float, speeds: Sequence[float] | None) -> list[float]:
    """Sorted sample speeds (m/s): ``speeds``, or every 0.5 m/s from v_start to v_end."""
    if speeds is None:
        n = int(math.floor((v_end - v_start) / 0.5 + 1e-9))
        speeds = [v_start + 0.5 * k for k in range(n + 1)]
        if speeds[-1] < v_end - 1e-9:
            speeds.append(v_end)
    return sorted(float(s) for s in speeds)


def _on_path(pose: Sequence[float] | NDArray[np.float64], radius: float) -> bool:
    """Return True when the rear contact is within 1 % of the circle (0.2 m of a line)."""
    if math.isinf(radius):
        return abs(pose[1]) < 0.2
    return abs(math.hypot(pose[0], pose[1] - radius) - abs(radius)) < 0.01 * abs(radius)


class _Sampler:
    """Rows at the instants the measured speed crosses each sample speed (linear in between)."""

    def __init__(self, model: Model, speeds: list[float],
                 progress: Callable[[dict[str, float]], object] | None) -> None:
        self.model, self.speeds, self.progress = model, speeds, progress
        self.rows: list[dict[str, float]] = []
        self.next = 0
        #: (speed, x, z, u) of the previous call: the rows interpolate between two calls
        self.previous: tuple[float, NDArray[np.float64], NDArray[np.float64],
                             NDArray[np.float64]] | None = None

    @property
    def done(self) -> bool:
        """True once every sample speed has its row."""
        return self.next >= len(self.speeds)

    def take(self, speed: float, x: NDArray[np.float64], z: NDArray[np.float64],
             u: ArrayLike, ramp_force: float) -> None:
        """Add the rows of every sample speed passed by ``speed`` (m/s) since the last call.

        ``ramp_force`` (N): the ramp's inertial part m a, subtracted from the drive force
        (what a steady state needs); the wheels' spin inertia (a few % of it) is left in.
        """
        u_now = np.asarray(u, float)
        while not self.done and (speed >= self.speeds[self.next] or
                                 (self.next == 0 and speed > self.speeds[0] - 0.02)):
            target = self.speeds[self.next]
            prev = self.previous
            if prev is not None and speed > target and prev[0] < target:
                w = (target - prev[0]) / (speed - prev[0])
                xs, zs, us = (a + w * (b - a) for a, b in zip(prev[1:], (x, z, u_now)))
            else:
                xs, zs, us = x, z, u_now
            self.rows.append(_row(self.model, target, xs, zs, us, ramp_force))
            if self.progress:
                self.progress(self.rows[-1])
            self.next += 1
        self.previous = (speed, x.copy(), z.copy(), u_now)


def _check_sweep_arguments(v_start: float, v_end: float, acceleration: float, dt: float,
                           hold: float) -> None:
    for name, val in (('v_start', v_start), ('v_end', v_end), ('acceleration', acceleration),
                      ('dt', dt), ('hold', hold)):
        if not (math.isfinite(val) and val > 0):
            raise InputError(f'{name} {val!r}: a finite number > 0')
    if v_end < v_start:
        raise InputError(f'v_end {v_end} m/s < v_start {v_start} m/s: the ramp goes up')


def quasi_steady_sweep(model: Model, radius: float, v_start: float, v_end: float, *,
                       acceleration: float = 0.2, dt: float = 1e-3,
                       speeds: Sequence[float] | None = None, hold: float = 5e-3,
                       settle_max: float = 30.0, settle_time: float = 3.0,
                       compiled: bool = False, max_roll: float = 1.2, max_steer: float = 1.2,
                       driver: VirtualDriver | None = None,
                       progress: Callable[[dict[str, float]], object] | None = None
                       ) -> 'QuasiSteadyResult':
    """Steady states from v_start to v_end (m/s) on ``radius`` (m) by the virtual driver.

    ``speeds``: sample speeds (m/s, default every 0.5 m/s from v_start to v_end);
    ``acceleration`` (m/s^2): the ramp; ``dt`` (s): the RK4 step; ``hold`` (s): the
    zero-order hold of the command; ``settle_max`` (s): the longest wait for the path
    before the ramp, which starts once the radius error is below 1 % (0.2 m straight), the
    roll rate below 0.01 rad/s and the speed within 0.05 m/s for ``settle_time`` (s).
    ``compiled``: as for :class:`mp3_sim.integrators.RK4`. Returns a
    :class:`QuasiSteadyResult`; a run that capsizes (|roll| > max_roll), passes the
    steering lock or diverges stops there with the samples so far and says so (the stop
    rules of :class:`mp3_sim.stepper.Stepper`).
    """
    _check_sweep_arguments(v_start, v_end, acceleration, dt, hold)
    sampler = _Sampler(model, _sample_speeds(v_start, v_end, speeds), progress)
    steps = max(1, int(round(hold / dt)))
    start = initial_state(model, v_start)
    stepper = Stepper(model, start, np.zeros(2), dt, chunk=steps, compiled=compiled,
                      max_roll=max_roll, max_steer=max_steer)
    drv = driver or VirtualDriver(model, speed=v_start, radius=radius)
    drv.set_target(speed=v_start, radius=radius)
    steady_for, ramping = 0.0, False
    time_limit = settle_max + 5.0 * (v_end - v_start + 1.0) / acceleration + 30.0
    while True:
        pose, x, _z = stepper.parts()
        u = drv.command(stepper.t, pose, x)
        stepper.advance([u] * steps)
        if stepper.stopped:
            return QuasiSteadyResult(sampler.rows, stepper.status, stepper.reason)
        pose, x, z = stepper.parts()
        speed = stepper.speed()
        if not ramping:
            ok = _on_path(pose, radius) and abs(x[model.index('phi_dot')]) < 0.01 \
                and abs(speed - v_start) < 0.05
            steady_for = steady_for + steps * dt if ok else 0.0
            if steady_for >= settle_time or stepper.t >= settle_max:
                if not ok:
                    return QuasiSteadyResult(sampler.rows, 'not_settled',
                                             f'no steady state at {v_start} m/s within '
                                             f'{settle_max} s')
                ramping = True
                drv.set_target(speed=v_end + 0.5, acceleration=acceleration)
            continue
        sampler.take(speed, x, z, u, model.vehicle.total_mass() * drv.last_acceleration)
        if sampler.done:
            return QuasiSteadyResult(sampler.rows)
        if stepper.t > time_limit:
            return QuasiSteadyResult(sampler.rows, 'not_settled',
                                     f'speed stuck at {speed:.2f} m/s')


def compare_with_trim(model: Model, radius: float, speeds: Sequence[float], *,
                      acceleration: float = 0.2, dt: float = 1e-3,
                      **kwargs: Any) -> list[dict[str, float]]:
    """Driver method against the direct trim solver at ``speeds`` (m/s) on ``radius`` (m).

    Returns one dict per speed: ``speed_mps`` and, for each of roll, steer, steering torque,
    drive force, pitch and yaw rate, the driver value, the trim value and the difference
    (driver minus trim) as ``<key>_driver``, ``<key>_trim``, ``<key>_diff``.
    """
    speeds = sorted(float(s) for s in speeds)
    qs = quasi_steady_sweep(model, radius, speeds[0], speeds[-1], acceleration=acceleration,
                            dt=dt, speeds=speeds, **kwargs)
    trims = trim_sweep(model, speeds, radius)
    out = []
    for row, tr in zip(qs, trims):
        ref = tr.row()
        d = {'speed_mps': row['speed_mps'], 'trim_converged': bool(tr.converged)}
        for key in ROW_KEYS[:-1]:
            d[f'{key}_driver'] = row[key]
            d[f'{key}_trim'] = ref[key]
            d[f'{key}_diff'] = row[key] - ref[key]
        out.append(d)
    return out
