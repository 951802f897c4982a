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

import numpy as np

from mp3_sim.errors import InputError
from mp3_sim.integrators import Layout, radau, RK4


class SimResult:
    """Time history and status of one run (SI units, radians)."""

    def __init__(self, model, layout, t, states, inputs, status, reason, t_stop):
        """Store the run."""
        self.model = model
        self.layout = layout
        self.t = np.asarray(t)
        self.states = np.asarray(states)
        self.inputs = np.asarray(inputs)
        self.status = status          # 'completed' | 'capsized' | 'diverged'
        self.reason = reason
        self.t_stop = t_stop

    @property
    def names(self):
        """Names of the columns of ``states``."""
        return self.layout.names()

    def column(self, name):
        """Time history of one state by name."""
        return self.states[:, self.names.index(name)]

    def ok(self):
        """Return True when the run reached its duration."""
        return self.status == 'completed'

    def joints(self):
        """Return (names, positions, velocities): every generalized coordinate by its paper name.

        Dependent coordinates of the simplified variant are filled in from the model; the
        rates of x and y are ground-frame velocities (the model itself uses u, v).
        """
        m, lay = self.model, self.layout
        names = list(m.defn.coords_full)
        pos = np.zeros((len(self.t), len(names)))
        vel = np.zeros_like(pos)
        for k, big in enumerate(self.states):
            pose, x, z = lay.split(big)
            out = m.outputs(x, z if m.nz else None, self.inputs[k])
            q, qd = np.array(out['q_full'], float), np.array(out['qd_full'], float)
            for i, n in enumerate(names):
                if n in lay.pose_names:
                    q[i] = pose[lay.pose_names.index(n)]
            c, s = np.cos(q[names.index('psi')]), np.sin(q[names.index('psi')])
            u, v = qd[names.index('x')], qd[names.index('y')]
            qd[names.index('x')], qd[names.index('y')] = u * c - v * s, u * s + v * c
            pos[k], vel[k] = q, qd
        return names, pos, vel


def _input_function(inputs):
    if inputs is None:
        return lambda t: (0.0, 0.0)
    if callable(inputs):
        return inputs
    if hasattr(inputs, 'value'):
        return inputs.value
    u = tuple(float(v) for v in inputs)
    if len(u) != 2:
        raise InputError('inputs: give (steering torque N m, drive force N) or a function of t')
    return lambda t: u


def initial_state(model, speed, x0=None):
    """Augmented initial state: straight running at ``speed`` unless ``x0`` (model state)."""
    lay = Layout(model)
    x = model.straight_state(speed) if x0 is None else np.asarray(x0, float)
    z = model.solve_z(x) if model.nz else np.zeros(0)
    return lay.pack(np.zeros(lay.npose), x, z)


def simulate(model, duration, speed=10.0, x0=None, inputs=None, dt=1e-3, method='rk4',
             record_every=1, max_roll=1.2, max_steer=1.2, diss=1.0, compiled=False,
             chunk=100):
    """Integrate ``model`` for ``duration`` s.

    ``inputs``: None, a constant (steering torque N m, drive force N), a function of t, or a
    manoeuvre (anything with ``value(t)``). ``method``: 'rk4' (fixed step ``dt``, loop in
    CasADi) or 'radau' (adaptive implicit, for stiff models; samples every ``dt``).
    ``max_roll`` (rad): beyond it the run stops as capsized. ``max_steer`` (rad): beyond it
    (past any steering lock, where the tyre and contact models no longer hold) the run stops
    as diverged.
    """
    if not (duration > 0 and math.isfinite(duration)):
        raise InputError(f'duration {duration!r}: a finite number of seconds > 0')
    if not (dt > 0 and math.isfinite(dt)):
        raise InputError(f'dt {dt!r}: a finite step > 0 s')
    if method not in ('rk4', 'radau'):
        raise InputError(f"method {method!r}: 'rk4' or 'radau'")
    ufun = _input_function(inputs)
    lay = Layout(model)
    big = initial_state(model, speed, x0) if x0 is None or len(x0) != lay.size else \
        np.asarray(x0, float)
    iphi = lay.npose + model.index('phi')
    idelta = lay.npose + model.index('delta')
    nsteps = int(round(duration / dt))
    if method == 'radau':
        return _run_radau(model, lay, big, nsteps, dt, ufun, max_roll, diss, iphi)
    integ = RK4(model, chunk=chunk, compiled=compiled)
    times, states, ins = [0.0], [big], [ufun(0.0)]
    status, reason, t_stop = 'completed', '', nsteps * dt
    done = 0
    while done < nsteps:
        n = integ.chunk
        u = np.array([ufun((done + k) * dt) for k in range(n)], float)
        if not np.all(np.isfinite(u)):
            raise InputError('inputs: non-finite steering torque or drive force')
        out, res = integ.run_chunk(big, u, dt, diss)
        for k in range(n):
            if done + k >= nsteps:
                break
            xk = out[:, k]
            t = (done + k + 1) * dt
            if not np.all(np.isfinite(xk)) or (model.nz and not res[k] < 1e-3 *
                                                model.total_weight()):
                status, t_stop = 'diverged', t - dt
                reason = (f'state became non-finite at t = {t:.4f} s' if not
                          np.all(np.isfinite(xk)) else
                          f'contact loads stopped converging at t = {t:.4f} s '
                          f'(residual {res[k]:.3g} N)')
                break
            if abs(xk[idelta]) > max_steer:
                status, t_stop = 'diverged', t
                reason = (f'|steer| {abs(xk[idelta]):.3f} rad > {max_steer} rad (past the '
                          f'steering lock) at t = {t:.4f} s')
                times.append(t)
                states.append(xk)
                ins.append(u[k])
                break
            if abs(xk[iphi]) > max_roll:
                status, t_stop = 'capsized', t
                reason = f'|roll| {abs(xk[iphi]):.3f} rad > {max_roll} rad at t = {t:.4f} s'
                times.append(t)
                states.append(xk)
                ins.append(u[k])
                break
            if (done + k + 1) % record_every == 0:
                times.append(t)
                states.append(xk)
                ins.append(u[k])
            big = xk
        if status != 'completed':
            break
        done += n
    return SimResult(model, lay, times, states, ins, status, reason, t_stop)


def _run_radau(model, lay, big, nsteps, dt, ufun, max_roll, diss, iphi):
    t_eval = np.arange(nsteps + 1) * dt

    def capsize(t, y):
        return max_roll - abs(y[model.index('phi')])
    capsize.terminal = True
    sol, states = radau(model, big, (0.0, nsteps * dt), ufun, diss=diss, t_eval=t_eval,
                        events=capsize)
    ins = [ufun(t) for t in sol.t]
    if sol.status == 1:
        return SimResult(model, lay, sol.t, states, ins, 'capsized',
                         f'|roll| reached {max_roll} rad at t = {sol.t_events[0][0]:.4f} s',
                         float(sol.t_events[0][0]))
    if sol.status != 0 or not np.all(np.isfinite(states)):
        good = np.all(np.isfinite(states), axis=1) if states.size else np.zeros(0, bool)
        k = int(np.argmin(good)) if not good.all() else len(good)
        return SimResult(model, lay, sol.t[:k], states[:k], ins[:k], 'diverged',
                         f'integration failed at t = {sol.t[-1]:.4f} s ({sol.message})',
                         float(sol.t[k - 1]) if k else 0.0)
    return SimResult(model, lay, sol.t, states, ins, 'completed', '', float(sol.t[-1]))
