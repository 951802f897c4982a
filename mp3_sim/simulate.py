# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Simulation API: integrate a vehicle model from an initial state under rider inputs.

``simulate(model, duration, ...)`` returns a :class:`SimResult` with the time history of the
augmented state (pose, spin angles, model state, contact loads) and a status. A run that
diverges (non-finite state, a contact-load Newton that stops converging) or capsizes (|roll|
beyond ``max_roll``) stops cleanly at the last good step and says why and when; no NaN is
ever returned in the history.
"""

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Protocol, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_sim.errors import InputError
from mp3_sim.integrators import Layout
from mp3_sim.stepper import Event, joint_values, METHODS, Stepper

if TYPE_CHECKING:
    from mp3_sim.model import Model

#: A float array (times, states, inputs).
FloatArray = NDArray[np.float64]
#: Rider inputs as a function of time: t (s) -> (steering torque N m, drive force N[, lean
#: torque N m]).
InputFunction = Callable[[float], ArrayLike]


class HasValue(Protocol):
    """A manoeuvre: anything whose ``value(t)`` gives the inputs at t (s)."""

    def value(self, t: float, /) -> ArrayLike:
        """Return the inputs at ``t`` (s)."""
        ...


#: What :func:`simulate` takes as ``inputs``.
Inputs = Sequence[float] | InputFunction | HasValue | None


class SimResult:
    """Time history and status of one run (SI units, radians)."""

    def __init__(self, model: 'Model', layout: Layout, t: ArrayLike, states: ArrayLike,
                 inputs: ArrayLike, status: str, reason: str, t_stop: float) -> None:
        """Store the run."""
        self.model = model
        self.layout = layout
        self.t = np.asarray(t)
        self.states = np.asarray(states)
        self.inputs = np.asarray(inputs)
        self.status = status          # 'completed' | 'capsized' | 'diverged' | 'event'
        self.reason = reason
        self.t_stop = t_stop
        # per event of simulate(events=...): times (s)
        self.t_events: list[FloatArray] = []

    def __repr__(self) -> str:
        """Model, status, samples and stop time."""
        return (f'SimResult({self.model.name}, {self.status}, {len(self.t)} samples, '
                f't_stop = {self.t_stop:.4g} s' + (f': {self.reason}' if self.reason else '')
                + ')')

    @property
    def names(self) -> list[str]:
        """Names of the columns of ``states``."""
        return self.layout.names()

    def column(self, name: str) -> FloatArray:
        """Time history of one state by name."""
        return self.states[:, self.names.index(name)]

    def ok(self) -> bool:
        """Return True when the run reached its duration."""
        return self.status == 'completed'

    def joints(self) -> tuple[list[str], FloatArray, FloatArray]:
        """Return (names, positions, velocities): every generalized coordinate by its paper name.

        Positions and velocities have shape (len(t), len(names)); see
        :func:`mp3_sim.stepper.joint_values` (dependent coordinates of the simplified variant
        filled in, ground-frame rates of x and y).
        """
        m, lay = self.model, self.layout
        names = list(m.defn.coords_full)
        pos = np.zeros((len(self.t), len(names)))
        vel = np.zeros_like(pos)
        for k, state in enumerate(self.states):
            _pose, x, z = lay.split(state)
            out = m.outputs(x, z if m.nz else None, self.inputs[k])
            _names, pos[k], vel[k] = joint_values(m, lay, state, out)
        return names, pos, vel


def _input_function(inputs: Inputs) -> InputFunction:
    if inputs is None:
        return lambda t: (0.0, 0.0)
    if callable(inputs):
        return inputs
    if hasattr(inputs, 'value'):
        return cast(HasValue, inputs).value
    u = tuple(float(v) for v in inputs)
    if len(u) not in (2, 3):
        raise InputError('inputs: give (steering torque N m, drive force N[, rider lean torque '
                         'N m]) or a function of t')
    return lambda t: u


def initial_state(model: 'Model', speed: float, x0: ArrayLike | None = None) -> FloatArray:
    """Augmented initial state: straight running at ``speed`` unless ``x0`` (model state).

    Parameters
    ----------
    model : mp3_sim.model.Model
    speed : float
        Forward speed (m/s) of the first guess :meth:`~mp3_sim.model.Model.straight_state`
        (used when ``x0`` is None).
    x0 : array_like, shape (model.nx,), optional
        Model state (order ``model.state_names``).

    Returns
    -------
    numpy.ndarray, shape (Layout(model).size,)
        Pose and spin angles 0, the model state, its contact loads.
    """
    lay = Layout(model)
    x = model.straight_state(speed) if x0 is None else np.asarray(x0, float)
    if x.shape != (model.nx,):
        raise InputError(f'x0: {x.size} values given, the {model.name} model state has '
                         f'{model.nx} ({", ".join(model.state_names[:4])}, ...); give an '
                         'augmented state as state0')
    z = model.solve_z(x) if model.nz else np.zeros(0)
    return lay.pack(np.zeros(lay.npose), x, z)


def _start_state(model: 'Model', speed: float, x0: ArrayLike | None,
                 state0: ArrayLike | None) -> FloatArray:
    """Return the augmented start: from ``x0`` (model state) or ``state0``, not both."""
    if state0 is None:
        return initial_state(model, speed, x0)
    if x0 is not None:
        raise InputError('x0 and state0: give the model state or the augmented state, not both')
    lay = Layout(model)
    state = np.asarray(state0, float)
    if state.shape != (lay.size,):
        raise InputError(f'state0: {state.size} values given, the augmented state of '
                         f'{model.name} has {lay.size} ({", ".join(lay.names()[:4])}, ...)')
    return state


def _check_options(duration: float, dt: float, method: str, record_every: int) -> None:
    if not (duration > 0 and math.isfinite(duration)):
        raise InputError(f'duration {duration!r}: a finite number of seconds > 0')
    if not (dt > 0 and math.isfinite(dt)):
        raise InputError(f'dt {dt!r}: a finite step > 0 s')
    if method not in METHODS:
        raise InputError(f'method {method!r}: one of {", ".join(map(repr, METHODS))}')
    if int(record_every) != record_every or record_every < 1:
        raise InputError(f'record_every {record_every!r}: an integer >= 1')


def simulate(model: 'Model', duration: float, *, speed: float = 10.0,
             x0: ArrayLike | None = None, state0: ArrayLike | None = None,
             inputs: Inputs = None, dt: float = 1e-3, method: str = 'rk4',
             record_every: int = 1, max_roll: float = 1.2, max_steer: float = 1.2,
             diss: float = 1.0, compiled: bool = False, chunk: int = 100,
             events: Sequence[Event] = ()) -> SimResult:
    """Integrate ``model`` for ``duration`` s; return a :class:`SimResult`.

    Every method runs through the one :class:`mp3_sim.stepper.Stepper`, so the options and
    the stop rules (non-finite state, contact loads, ``max_steer``, ``max_roll``, ``events``)
    and ``record_every`` mean the same for all of them.

    Parameters
    ----------
    model : mp3_sim.model.Model
    duration : float
        Simulated time (s).
    speed : float
        Forward speed (m/s) of the upright first guess when neither ``x0`` nor ``state0``.
    x0 : array_like, shape (model.nx,), optional
        Initial model state (order ``model.state_names``); pose and spins start at 0.
    state0 : array_like, shape (Layout(model).size,), optional
        Initial augmented state (:class:`mp3_sim.integrators.Layout`); not with ``x0``.
    inputs
        None (0), a constant (steering torque N m, drive force N[, rider lean torque N m]),
        a function of t (s), or a manoeuvre (anything with ``value(t)``); held over each step.
    dt : float
        Step (s): RK4's fixed step, Radau's sampling interval.
    method : {'rk4', 'radau'}
        RK4 (loop in CasADi) or Radau (adaptive implicit, exact Jacobian: stiff models).
    record_every : int
        Keep every n-th step (the step that stops a run is always kept).
    max_roll, max_steer : float
        |roll| beyond ``max_roll`` (rad) stops the run as capsized, |steer| beyond
        ``max_steer`` (past any steering lock, where the tyre and contact models no longer
        hold) as diverged.
    diss : float
        Dissipation switch: 1, or 0 for energy checks.
    compiled : bool
        RK4's loop in C (cached).
    chunk : int
        Steps per call of the integrator.
    events : sequence of callables
        ``event(t, state) -> float``, as :class:`mp3_sim.stepper.Stepper`; their times are in
        ``SimResult.t_events``.

    Returns
    -------
    SimResult

    Examples
    --------
    >>> from mp3_sim.model import Model
    >>> from mp3_sim.trim import straight
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    >>> trim = straight(model, 10.0)
    >>> res = simulate(model, 0.1, x0=trim.x, inputs=tuple(trim.u), record_every=10)
    >>> res.status, len(res.t)
    ('completed', 11)
    """
    _check_options(duration, dt, method, record_every)
    ufun = _input_function(inputs)
    state = _start_state(model, speed, x0, state0)
    nsteps = int(round(duration / dt))
    stepper = Stepper(model, state, ufun(0.0), dt, chunk=chunk, compiled=compiled,
                      max_roll=max_roll, max_steer=max_steer, diss=diss, method=method,
                      events=events)
    times, states, ins = _record(stepper, state, ufun, nsteps=nsteps, dt=dt,
                                 record_every=record_every)
    status, reason, t_stop = ((stepper.status, stepper.reason, stepper.t) if stepper.stopped
                              else ('completed', '', nsteps * dt))
    result = SimResult(model, stepper.layout, times, states, ins, status, reason, t_stop)
    result.t_events = [np.array(t) for t in stepper.t_events]
    return result


def _record(stepper: Stepper, start: FloatArray, ufun: InputFunction, *, nsteps: int,
            dt: float, record_every: int
            ) -> tuple[list[float], list[FloatArray], list[FloatArray]]:
    """Run ``stepper`` from ``start`` to ``nsteps`` steps of ``dt`` or its stop.

    Return the kept (t, state, input): the start, every ``record_every``-th step, and the
    state that passed a limit whatever ``record_every`` says.
    """
    model = stepper.model
    times, states, ins = [0.0], [start], [stepper.u.copy()]
    while stepper.steps < nsteps and not stepper.stopped:
        first = stepper.steps
        per_step = [ufun((first + k) * dt) for k in range(stepper.chunk)]
        kept = stepper.advance(cast(ArrayLike, per_step), steps=nsteps - first)
        for k, state in enumerate(kept):
            step = first + k + 1
            # The state that passed a limit is recorded whatever record_every says.
            if step % record_every == 0 or (stepper.limit_passed and k == len(kept) - 1):
                times.append(step * dt)
                states.append(state)
                ins.append(model.full_input(per_step[k]))
    return times, states, ins
