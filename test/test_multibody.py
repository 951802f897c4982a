# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The virtual-power (Kane) equations the models use equal Lagrange's equations by AD."""

import casadi as ca
import numpy as np
import pytest

from mp3_sim import tyre_adapter
from mp3_sim.vehicle_model import _Builder
from mp3_sim.vehicle_params import load_vehicle


@pytest.mark.parametrize('name, variant', [('mp3', 'full'), ('scooter_2w', 'simplified'),
                                           ('sport_2004', 'full'),
                                           ('benchmark_bicycle', 'simplified')])
def test_kane_form_equals_lagrange(name, variant):
    vehicle = load_vehicle(name)
    builder = _Builder(vehicle, variant, tyre_adapter.load_vehicle_tyres(vehicle), None)
    builder.build()
    system = builder.sys
    b1, h1 = system.equations()
    b2, h2 = system.lagrange_terms()     # d/dt dT/dq' - dT/dq, all by AD (paper eq. 1)
    syms = ca.symvar(ca.vertcat(ca.vec(b1), h1, ca.vec(b2), h2))
    fun = ca.Function('diff', [ca.vertcat(*syms)], [b1 - b2, h1 - h2, h2, b2])
    rng = np.random.default_rng(11)
    for _ in range(5):
        db, dh, h, b = (np.array(a) for a in fun(rng.normal(size=len(syms))))
        # the same sums in another order: equal to rounding
        assert np.max(np.abs(db)) <= 1e-12 * max(1.0, np.max(np.abs(b)))
        assert np.max(np.abs(dh)) <= 1e-12 * max(1.0, np.max(np.abs(h)))


@pytest.mark.parametrize('name, variant', [('mp3', 'full'), ('sport_2004', 'full'),
                                           ('scooter_2w', 'simplified')])
def test_joint_chain_angular_velocities_equal_the_rotation_derivative(name, variant):
    # The builder gives each frame's angular velocity as a sum of joint rates times joint
    # axes; it must equal vee(R' R^T) obtained by differentiating the rotation matrix.
    from mp3_sim.multibody import vee

    vehicle = load_vehicle(name)
    builder = _Builder(vehicle, variant, tyre_adapter.load_vehicle_tyres(vehicle), None)
    builder.build()
    system = builder.sys
    rng = np.random.default_rng(5)
    checked = 0
    for body in system.bodies:
        assert body.omega is not None, body.name
        rdot = ca.reshape(ca.jtimes(ca.vec(body.rot), system.q, system.qd), 3, 3)
        diff = body.omega - vee(rdot @ body.rot.T)
        syms = ca.symvar(ca.vertcat(diff, body.omega))
        fun = ca.Function('d', [ca.vertcat(*syms)], [diff, body.omega])
        for _ in range(3):
            d, w = (np.array(a) for a in fun(rng.normal(size=len(syms))))
            assert np.max(np.abs(d)) <= 1e-12 * max(1.0, np.max(np.abs(w))), body.name
        checked += 1
    assert checked >= 6
