# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The one run loop: a vehicle state advanced in chunks of steps, with the stop rules.

:class:`Stepper` holds the augmented state (pose, spin angles, model state, contact loads; see
:class:`mp3_sim.integrators.Layout`), the rider inputs, the simulated time and the status. Both
:func:`mp3_sim.simulate.simulate` and the simulator node (``mp3_sim.ros.simulator_node``) drive
it, so each stop rule, its message and the joint/pose outputs are written once, here. The
integration method is a plug (``method``: fixed-step RK4 or adaptive Radau, both sampled every
``dt``, :mod:`mp3_sim.integrators`): the stop rules below apply to every method alike, the way
scipy's ``solve_ivp`` applies its events to each of its methods.

Stop rules, checked after every step in this order:

1. the state is non-finite -> ``diverged`` (the step is rejected: the state stays the last good);
2. the contact-load Newton did not converge (residual >= 1e-3 of the total weight) ->
   ``diverged`` (step rejected);
3. |steer| > ``max_steer`` (past the steering lock, where the tyre and contact models no longer
   hold) -> ``diverged`` (the step is kept);
4. |roll| > ``max_roll`` -> ``capsized`` (the step is kept);
5. a terminal event (``events``) changes sign -> ``event`` (the step is kept); a non-terminal
   one records its time in ``t_events`` and the run goes on.
"""

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_sim.errors import InputError
from mp3_sim.integrators import Integrator, Layout, Radau, RK4
from mp3_sim.trim import TrimResult, straight

if TYPE_CHECKING:
    from mp3_sim.model import Model

#: A float array (states, inputs).
FloatArray = NDArray[np.float64]
#: ``event(t, state) -> float`` (s, the augmented state); optional attributes ``direction``
#: and ``terminal`` as scipy's ``solve_ivp`` events.
Event = Callable[[float, FloatArray], float]

MAX_TORQUE = 500.0    # N m, largest steering torque accepted by set_input
MAX_FORCE = 20000.0   # N, largest drive force accepted by set_input
MAX_LEAN_TORQUE = 500.0   # N m, largest rider lean torque accepted by set_input
INPUT_NAMES = ('steering_torque', 'drive_force', 'rider_lean_torque')
INPUT_DECAY = 0.1     # s, time constant of a stale input's decay to zero
STOPPED = ('capsized', 'diverged', 'event')
#: Integration methods (:mod:`mp3_sim.integrators`), each sampled every dt.
METHODS: dict[str, type[RK4] | type[Radau]] = {'rk4': RK4, 'radau': Radau}
# The floating base: ground position, heading and rear-wheel-centre height. A ROS
# joint_states leaves them out (they are the base pose: odom, /tf).
FLOATING_BASE = ('x', 'y', 'psi', 'r2')


def joint_values(model: 'Model', layout: Layout, state: FloatArray, outputs: dict[str, Any],
                 floating_base: bool = True) -> tuple[list[str], FloatArray, FloatArray]:
    """Return (names, q, qd): every generalized coordinate by its paper name, and its rate.

    Parameters
    ----------
    model : mp3_sim.model.Model
    layout : mp3_sim.integrators.Layout
    state : ndarray, shape (layout.size,)
        Augmented state.
    outputs : dict
        ``model.outputs`` at that state (holds ``q_full``, ``qd_full``).
    floating_base : bool
        False leaves out the base coordinates :data:`FLOATING_BASE` (the joints of a ROS
        ``joint_states``).

    Returns
    -------
    names : list of str
    q, qd : ndarray, shape (len(names),)
        Positions (m, rad) and rates. Dependent coordinates of the simplified variant come from
        the model; the pose comes from ``state``; the rates of x and y are ground-frame (m/s),
        although the model itself uses the body-frame u, v.
    """
    names = list(model.defn.coords_full)
    pose = layout.split(state)[0]
    q = np.array(outputs['q_full'], float)
    qd = np.array(outputs['qd_full'], float)
    for i, name in enumerate(names):
        if name in layout.pose_names:
            q[i] = pose[layout.pose_names.index(name)]
    ix, iy, ipsi = names.index('x'), names.index('y'), names.index('psi')
    cos_psi, sin_psi = math.cos(q[ipsi]), math.sin(q[ipsi])
    u, v = qd[ix], qd[iy]
    qd[ix], qd[iy] = u * cos_psi - v * sin_psi, u * sin_psi + v * cos_psi
    if not floating_base:
        keep = [i for i, name in enumerate(names) if name not in FLOATING_BASE]
        return [names[i] for i in keep], q[keep], qd[keep]
    return names, q, qd


class Stepper:
    """State, inputs, stop rules and outputs of one run (SI units, radians).

    Parameters
    ----------
    model : mp3_sim.model.Model
    state : array_like, shape (Layout(model).size,)
        Initial augmented state; :meth:`reset` comes back to it.
    inputs : array_like, shape (2,) or (nu,)
        Initial (steering torque N m, drive force N[, rider lean torque N m]); :meth:`reset`
        comes back to them.
    dt : float
        Step (s): the RK4 step, or the sampling interval of Radau.
    chunk : int
        Steps per :meth:`advance` (one call of the CasADi loop).
    compiled : bool
        RK4 loop in C (cached) instead of the CasADi virtual machine (RK4 only).
    method : {'rk4', 'radau'}
        Integration method (:data:`METHODS`); the stop rules are the same for both.
    events : sequence of callables, optional
        ``event(t, state) -> float`` (t in s, the augmented state), as scipy's ``solve_ivp``
        events: a sign change between two steps is an event (attribute ``direction`` > 0 /
        < 0: only rising / falling ones); ``terminal`` (default True) stops the run.
    max_roll, max_steer : float
        Capsize and steer-lock limits (rad).
    diss : float
        Dissipation scale passed to the integrator (1 = the model as built, 0 = none).
    limits : (float, float)
        Largest |steering torque| (N m) and |drive force| (N) that :meth:`set_input` takes.
    """

    def __init__(self, model: 'Model', state: ArrayLike, inputs: ArrayLike, dt: float, *,
                 chunk: int = 100, compiled: bool = False, max_roll: float = 1.2,
                 max_steer: float = 1.2, diss: float = 1.0,
                 limits: Sequence[float] = (MAX_TORQUE, MAX_FORCE), method: str = 'rk4',
                 events: Sequence[Event] = ()) -> None:
        """Build the integrator and start at ``state`` with ``inputs``."""
        self.model = model
        self.layout = Layout(model)
        self.dt = float(dt)
        self.diss = diss
        self.max_roll, self.max_steer = float(max_roll), float(max_steer)
        if method not in METHODS:
            raise InputError(f'method {method!r}: one of {", ".join(map(repr, METHODS))}')
        self.method = method
        self.integrator: Integrator = (RK4(model, chunk=int(chunk), compiled=compiled)
                                       if method == 'rk4'
                                       else METHODS[method](model, chunk=int(chunk)))
        self.events = list(events)
        # times (s) of each event's sign changes
        self.t_events: list[list[float]] = [[] for _ in self.events]
        self.chunk = self.integrator.chunk
        self._initial = (np.array(state, float), model.full_input(inputs))
        self.limits = tuple(limits) + (MAX_LEAN_TORQUE,) * (model.nu - len(limits))
        self._iphi = self.layout.npose + model.index('phi')
        self._idelta = self.layout.npose + model.index('delta')
        self._load_tolerance = 1e-3 * model.total_weight()    # N, contact-load residual
        self.dropped = dict.fromkeys(INPUT_NAMES[:model.nu], 0)
        self.steps = 0         # steps taken since construction (reset keeps counting)
        # the steady state the run started from, when there is one
        self.trim: TrimResult | None = None
        self.reset()

    def __repr__(self) -> str:
        """Model, method, time and status."""
        return (f'Stepper({self.model.name}, {self.method}, dt = {self.dt:g} s, '
                f't = {self.t:.4g} s, {self.status})')

    # --- state ----------------------------------------------------------------------------
    def reset(self) -> None:
        """Back to the initial state and inputs; status 'running' (the time keeps running)."""
        self.state: FloatArray = self._initial[0].copy()
        self.u: FloatArray = self._initial[1].copy()
        self.status, self.reason = 'running', ''
        # sim time (s) each input was last taken
        self.input_time: list[float | None] = [None] * self.model.nu
        self.limit_passed = False    # True when the run stopped at a kept state (rules 3-5)
        self._event_values = [float(event(self.t, self.state)) for event in self.events]

    def restart(self) -> None:
        """Reset (:meth:`reset`) in a new stamp epoch: the time first moves on one chunk.

        A running node's reset: its first state after the reset is stamped one publish
        period after the last one before it, never with the same stamp, so that a consumer
        pairing messages by stamp (joint_states with odom) cannot mix the two runs.
        """
        self.steps += self.chunk
        self.reset()

    @property
    def t(self) -> float:
        """Simulated time (s): steps times dt, so it never goes back (reset keeps it)."""
        return self.steps * self.dt

    @property
    def big(self) -> FloatArray:
        """The augmented state (the name used before the stepper; prefer ``state``)."""
        return self.state

    @big.setter
    def big(self, value: FloatArray) -> None:
        self.state = value

    @property
    def stopped(self) -> bool:
        """True after a capsize or divergence (until :meth:`reset`)."""
        return self.status in STOPPED

    def parts(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(pose, model state x, contact loads z) of the current state (numpy views)."""
        return self.layout.split(self.state)

    # --- inputs ---------------------------------------------------------------------------
    def set_input(self, which: int, value: float) -> bool:
        """Take a steering torque (N m, which 0), drive force (N, 1) or lean torque (N m, 2).

        Returns False when the value is dropped.

        Non-finite values and values beyond ``limits[which]`` are dropped and counted in
        ``dropped``; the last good value is kept.
        """
        value = float(value)
        if not math.isfinite(value) or abs(value) > self.limits[which]:
            self.dropped[INPUT_NAMES[which]] += 1
            return False
        self.u[which] = value
        self.input_time[which] = self.t
        return True

    def decay_stale_inputs(self, timeout: float, elapsed: float) -> list[str]:
        """Decay towards zero each input last taken more than ``timeout`` s of sim time ago.

        An input that was never taken (the trim's) is held. Each call scales a stale input by
        ``exp(-elapsed / INPUT_DECAY)`` (``elapsed`` s of sim time since the previous call) and
        sets it to zero below 1e-9 of its limit.

        Returns
        -------
        list of str
            Names of the stale inputs (empty when ``timeout`` <= 0: no timeout).
        """
        stale: list[str] = []
        if timeout <= 0:
            return stale
        for i, name in enumerate(INPUT_NAMES[:self.model.nu]):
            last = self.input_time[i]
            if last is not None and self.t - last > timeout:
                self.u[i] *= math.exp(-elapsed / INPUT_DECAY)
                if abs(self.u[i]) < 1e-9 * self.limits[i]:
                    self.u[i] = 0.0
                stale.append(name)
        return stale

    # --- integration ----------------------------------------------------------------------
    def advance(self, inputs: ArrayLike | None = None, steps: int | None = None) -> FloatArray:
        """Integrate one chunk and apply the stop rules after every step.

        Parameters
        ----------
        inputs : array_like, shape (chunk, 2), optional
            Inputs of each step (steering torque N m, drive force N); default: hold ``u``.
        steps : int, optional
            Take at most this many of the chunk's steps (default: all).

        Returns
        -------
        ndarray, shape (n, layout.size)
            The states after each kept step (n = 0 when already stopped).
        """
        if self.stopped:
            return np.zeros((0, self.layout.size))
        per_step = np.tile(self.u, (self.chunk, 1)) if inputs is None else \
            np.asarray(inputs, float).reshape(self.chunk, -1)
        if per_step.shape[1] < self.model.nu:    # no lean torque given: 0
            per_step = np.hstack([per_step, np.zeros((self.chunk,
                                                      self.model.nu - per_step.shape[1]))])
        if not np.all(np.isfinite(per_step)):
            raise InputError('inputs: non-finite steering torque or drive force')
        out, residuals = self.integrator.run_chunk(self.state, per_step, self.dt, self.diss)
        count = self.chunk if steps is None else min(int(steps), self.chunk)
        if not self.events and self._all_pass(out[:, :count], residuals[:count]):
            # the usual case, vectorized
            self.state, self.u = out[:, count - 1], per_step[count - 1].copy()
            self.steps += count
            return out[:, :count].T
        for k in range(count):
            reason = self._divergence(out[:, k], residuals[k])
            if reason:
                self.status, self.reason = 'diverged', reason
                return out[:, :k].T
            self.state, self.u = out[:, k], per_step[k].copy()
            self.steps += 1
            status, reason = self._limit_passed(out[:, k])
            if not status and self.events:
                status, reason = self._event_passed(out[:, k])
            if status:
                self.status, self.reason, self.limit_passed = status, reason, True
                return out[:, :k + 1].T
        return out[:, :count].T

    def _all_pass(self, states: FloatArray, residuals: FloatArray) -> bool:
        """Return True when no step of ``states`` (size x n) breaks a stop rule (NaN fails)."""
        return bool(np.all(np.isfinite(states))
                    and (not self.model.nz or np.all(residuals < self._load_tolerance))
                    and np.all(np.abs(states[self._idelta]) <= self.max_steer)
                    and np.all(np.abs(states[self._iphi]) <= self.max_roll))

    def _divergence(self, state: FloatArray, residual: float) -> str:
        """Reason the step to ``state`` is rejected (rules 1 and 2), or ''."""
        t = (self.steps + 1) * self.dt
        if not np.all(np.isfinite(state)):
            note = getattr(self.integrator, 'note', '')
            return f'state became non-finite at t = {t:.4f} s' + (f' ({note})' if note else '')
        if self.model.nz and not residual < self._load_tolerance:
            return f'contact loads stopped converging at t = {t:.4f} s (residual {residual:.3g} N)'
        return ''

    def _limit_passed(self, state: FloatArray) -> tuple[str, str]:
        """(status, reason) when the kept ``state`` passes a limit (rules 3 and 4), or ('', '')."""
        steer, roll = abs(state[self._idelta]), abs(state[self._iphi])
        if steer > self.max_steer:
            return 'diverged', (f'|steer| {steer:.3f} rad > {self.max_steer} rad (past the '
                                f'steering lock) at t = {self.t:.4f} s')
        if roll > self.max_roll:
            return 'capsized', f'|roll| {roll:.3f} rad > {self.max_roll} rad at t = {self.t:.4f} s'
        return '', ''

    def _event_passed(self, state: FloatArray) -> tuple[str, str]:
        """Record the sign changes of the events at the kept ``state``; (status, reason)."""
        values = [float(event(self.t, state)) for event in self.events]
        previous, self._event_values = self._event_values, values
        for i, event in enumerate(self.events):
            a, b = previous[i], values[i]
            direction = getattr(event, 'direction', 0)
            if not (a * b < 0 or (b == 0 and a != 0)) or (direction * (b - a) < 0):
                continue
            t = self.t - self.dt * b / (b - a)        # linear between the two steps
            self.t_events[i].append(t)
            if getattr(event, 'terminal', True):
                name = getattr(event, '__name__', f'event {i}')
                return 'event', f'event {name} at t = {t:.4f} s'
        return '', ''

    # --- outputs --------------------------------------------------------------------------
    def outputs(self) -> dict[str, Any]:
        """Named model outputs (tyre forces, q_full...) at the current state and inputs."""
        _pose, x, z = self.parts()
        return self.model.outputs(x, z if self.model.nz else None, self.u)

    def joints(self, outputs: dict[str, Any] | None = None,
               floating_base: bool = True) -> tuple[list[str], FloatArray, FloatArray]:
        """Return (names, positions, velocities) of the coordinates (see :func:`joint_values`)."""
        return joint_values(self.model, self.layout, self.state,
                            outputs if outputs is not None else self.outputs(), floating_base)

    def value(self, name: str) -> float:
        """Return the current value of a model state by name."""
        return float(self.parts()[1][self.model.index(name)])

    def speed(self) -> float:
        """Speed of the rear contact (m/s)."""
        return math.hypot(self.value('u'), self.value('v'))


def straight_stepper(model: 'Model', speed: float, dt: float, *, chunk: int = 100,
                     compiled: bool = False, max_roll: float = 1.2, max_steer: float = 1.2,
                     limits: Sequence[float] = (MAX_TORQUE, MAX_FORCE),
                     method: str = 'rk4') -> Stepper:
    """Return a :class:`Stepper` started at the straight-running trim at ``speed`` (m/s).

    The trim (:func:`mp3_sim.trim.straight`) is kept as ``stepper.trim``. Raises
    ``InputError`` (naming ``initial_speed``) when no trim converges at that speed.

    >>> from mp3_sim.model import Model
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    >>> stepper = straight_stepper(model, 10.0, 1e-3, chunk=50)
    >>> stepper.advance().shape == (50, stepper.layout.size)     # one chunk of 1 ms steps
    True
    >>> stepper.status, round(stepper.t, 12), round(stepper.speed(), 6)
    ('running', 0.05, 10.0)
    """
    trim = straight(model, speed)
    if not trim.converged:
        raise InputError(f'no straight-running trim at {speed} m/s (residual '
                         f'{trim.residual:.3g})', where="parameter 'initial_speed'")
    layout = Layout(model)
    stepper = Stepper(model, layout.pack(np.zeros(layout.npose), trim.x, trim.z), trim.u, dt,
                      chunk=chunk, compiled=compiled, max_roll=max_roll, max_steer=max_steer,
                      limits=limits, method=method)
    stepper.trim = trim
    return stepper
