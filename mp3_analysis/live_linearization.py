# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Linearization of a running simulation at its current state, with labelled modes.

What the simulator node's ``~/linearize`` service answers (``mp3_sim.ros.simulator_node``),
kept here without ROS (the node only serializes it to JSON).
"""

import math

import numpy as np

from mp3_sim import modes
from mp3_sim.trim import newton


def linearize_report(stepper):
    """Linearize ``stepper`` at its current state; return the result as a dict.

    When the state is near a steady state (the trim Newton at the current speed and yaw
    rate converges to a state within 0.05 rad of roll and steer), the refined steady state is
    used and ``refined`` is true; otherwise the instantaneous state, with ``refined`` false.

    Parameters
    ----------
    stepper : mp3_sim.stepper.Stepper
        The run (its model, current state, inputs and time).

    Returns
    -------
    dict
        speed_mps, radius_m (None = straight), yaw_rate_rps, sim_time_s, refined,
        trim_residual, note, model, state {name: value}, inputs {steering_torque_nm,
        drive_force_n}, eigenvalues [{re, im, mode}] (1/s).
    """
    m = stepper.model
    _pose, x, z = (np.array(a) for a in stepper.parts())
    u = stepper.u.copy()
    speed = stepper.speed()
    r = stepper.value('r')
    radius = math.inf if abs(r) < 1e-9 or abs(speed / r) > 1e5 else speed / r
    refined, residual, note = False, None, 'linearized at the instantaneous state'
    if speed > 0.1:
        tr = newton(m, speed, radius, x, z if m.nz else np.zeros(0), u)
        near = (tr.converged and abs(tr.value('phi') - x[m.index('phi')]) < 0.05
                and abs(tr.value('delta') - x[m.index('delta')]) < 0.05)
        if near:
            x, z, u = tr.x, tr.z, np.asarray(tr.u, float)
            refined, residual = True, float(tr.residual)
            note = ('refined to the steady state at the current speed and yaw rate '
                    '(mp3_sim.trim.newton), then linearized')
    a, _b = m.linearize(x, z if m.nz else None, u)
    eig = [{'re': float(lam.real), 'im': float(lam.imag), 'mode': label}
           for lam, label, _v in modes.analyse(m, a)]
    return {
        'speed_mps': float(math.hypot(x[m.index('u')], x[m.index('v')])),
        'radius_m': None if math.isinf(radius) else float(radius),
        'yaw_rate_rps': float(x[m.index('r')]),
        'sim_time_s': stepper.t,
        'refined': refined,
        'trim_residual': residual,
        'note': note,
        'model': m.name,
        'state': {n: float(v) for n, v in zip(m.state_names, x)},
        'inputs': {'steering_torque_nm': float(u[0]), 'drive_force_n': float(u[1])},
        'eigenvalues': eig,
    }
