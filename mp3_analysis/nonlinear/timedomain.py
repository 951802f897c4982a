# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The cycles checked in the time domain with the project's own simulator (mp3_sim.simulate).

The simulator's drive force is an input (a function of time), its speed a state. So it
integrates the throttle system (:mod:`.throttle`: constant drive force) as it is, and the
throttle branch's cycles are checked with their own constant force. The held-speed cycles
(:mod:`.vehicle`) are checked along one period with the cycle's own drive force
(interpolated, periodic), which holds the speed on the orbit; over many periods the simulator
can only run them at a constant force, under which they are not cycles: the speed drifts by
what the drag and the tyres' longitudinal slip make of the oscillation
(``speed_drift_mps``), and a held cycle need not attract there (docs/numerics.md).

* :func:`return_check` -- a start on the orbit returns to it after one period;
* :func:`amplitude_after` -- the steer amplitude over the last period of a run from a
  start (on or off a cycle), for attraction and for kicks beside an unstable cycle.
"""

import math
from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np
from scipy.interpolate import CubicSpline

from mp3_analysis.nonlinear.continuation import OrbitPoint
from mp3_analysis.nonlinear.cycles import CycleBranch
from mp3_analysis.nonlinear.throttle import straight_at_force
from mp3_sim.model import Model
from mp3_sim.simulate import SimResult, simulate
from mp3_sim.trim import TrimResult, straight

#: Largest RK4 step (s): 2000 steps per second, at least 100 per period.
MAX_STEP = 5e-4


def steps_per_period(period: float) -> int:
    """RK4 steps per period of the cycle (step <= MAX_STEP, at least 100)."""
    return max(100, math.ceil(period / MAX_STEP))


class Run(NamedTuple):
    """What a run tells about a start."""

    status: str                 #: simulator status ('completed', 'diverged', 'capsized')
    steer_amp_deg: float        #: half peak-to-peak steer over the last period run
    start_steer_amp_deg: float  #: the same over the first period
    speed_drift_mps: float      #: final minus initial forward speed u
    t_end: float                #: time reached (s)
    speed_mps: float            #: mean forward speed u over the last period run


def orbit_state(branch: CycleBranch, point: OrbitPoint, s: float = 0.0) -> np.ndarray:
    """Model state (nx,) on the cycle at normalized time s (u = the held speed)."""
    k = round(s * branch.col.N * 16) % (branch.col.N * 16)
    y = branch.col.sample(point.v, 16)[k]
    return branch.hopf.dae.full_state(y, point.a)


def drive_force(branch: CycleBranch, point: OrbitPoint) -> Callable[[float], float]:
    """Periodic drive force (N) of the cycle as a function of time t (s), starting at s = 0."""
    col = branch.col
    _Y, W, T, _a = col.unpack(point.v)
    s = ((np.arange(col.N)[:, None] + col.nodes[None, 1:]) / col.N).ravel()
    force = W[:, :, -1].ravel()
    # periodic cubic spline through the collocation points (linear interpolation's error
    # left 2e-2 of the spin rates' small oscillation after one period; the spline 1e-3)
    spline = CubicSpline(np.append(s, s[0] + 1.0), np.append(force, force[0]),
                         bc_type='periodic')

    def value(t: float) -> float:
        return float(spline((t / T) % 1.0))
    return value


def _held_inputs(branch: CycleBranch, point: OrbitPoint,
                 dt: float) -> Callable[[float], tuple[float, float]]:
    """Return the inputs (steering torque, drive force) of t along a held cycle."""
    force = drive_force(branch, point)

    def value(t: float) -> tuple[float, float]:
        # the simulator holds an input over each step: sampling it at the step's middle
        # makes the hold second order (at the start, the spin rates kept a first-order error)
        return (0.0, force(t + 0.5 * dt))
    return value


def _run(model: Model, x0: np.ndarray, speed: float, duration: float, dt: float,
         inputs: Any, compiled: bool) -> SimResult:
    return simulate(model, duration, speed=speed, x0=x0, inputs=inputs, dt=dt,
                    compiled=compiled)


def return_check(model: Model, branch: CycleBranch, point: OrbitPoint,
                 compiled: bool = False) -> float:
    """Largest deviation after one period from the orbit's start, in units of the cycle.

    Each state's deviation is divided by its amplitude on the cycle (floored at 1e-3 of the
    largest, so that states that hardly move do not divide by zero); the result is the
    largest of these ratios.
    """
    n = steps_per_period(point.period)
    x0 = orbit_state(branch, point)
    dt = point.period / n
    dae = branch.hopf.dae
    inputs = ((dae.steering_torque, point.a) if dae.kind == 'throttle'
              else _held_inputs(branch, point, dt))
    res = _run(model, x0, branch.speed(point), point.period, dt, inputs, compiled)
    lay = res.layout
    x_end = lay.split(res.states[-1])[1]
    samples = branch.col.sample(point.v, 16)
    amp = 0.5 * (samples.max(0) - samples.min(0))
    amp = np.maximum(amp, 1e-3 * amp.max())
    dev = dae.reduced_state(x_end - x0)
    return float(np.max(np.abs(dev) / amp))


def amplitude_after(model: Model, x0: np.ndarray, speed: float, period: float, periods: int,
                    drive: float, compiled: bool = False) -> Run:
    """Run ``periods`` periods from model state x0 at constant drive force ``drive`` (N)."""
    n = steps_per_period(period)
    res = _run(model, x0, speed, periods * period, period / n, (0.0, drive), compiled)
    steer = res.column('delta')
    last = steer[-n:] if len(steer) >= n else steer
    u = res.column('u')
    return Run(res.status, math.degrees(0.5 * (last.max() - last.min())),
               math.degrees(0.5 * (steer[:n].max() - steer[:n].min())),
               float(u[-1] - u[0]), float(res.t[-1]), float(np.mean(u[-n:])))


def mean_drive_force(branch: CycleBranch, point: OrbitPoint) -> float:
    """Mean drive force (N) over the cycle (the parameter of a throttle branch)."""
    return branch.hopf.dae.drive_force(branch.col, point.v)


def steady_state(model: Model, branch: CycleBranch, point: OrbitPoint) -> TrimResult:
    """Return the straight-running steady state at a cycle's speed, or its drive force."""
    if branch.hopf.dae.kind == 'throttle':
        return straight_at_force(model, point.a, branch.hopf.speed)
    return straight(model, point.a)


def kicked_state(branch: CycleBranch, point: OrbitPoint, trim: TrimResult,
                 factor: float) -> np.ndarray:
    """Return the steady state plus ``factor`` times the cycle's deviation at s = 0."""
    x_cycle = orbit_state(branch, point)
    return np.asarray(trim.x, float) + factor * (x_cycle - np.asarray(trim.x, float))

