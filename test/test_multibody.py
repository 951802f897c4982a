# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The virtual-power (Kane) equations the models use equal Lagrange's equations by AD."""

import casadi as ca
import numpy as np
import pytest

from mp3_sim.model import Model
from mp3_sim.multibody import vee
from mp3_sim.vehicle_model import assemble_system
from mp3_sim.vehicle_params import load_vehicle


@pytest.mark.parametrize('name, variant', [('mp3', 'full'), ('scooter_2w', 'simplified'),
                                           ('sport_2004', 'full'),
                                           ('benchmark_bicycle', 'simplified')])
def test_kane_form_equals_lagrange(name, variant):
    vehicle = load_vehicle(name)
    system = assemble_system(vehicle, variant).system
    b1, h1 = system.equations()
    b2, h2 = system.lagrange_terms()     # d/dt dT/dq' - dT/dq, all by AD (paper eq. 1)
    syms = ca.symvar(ca.vertcat(ca.vec(b1), h1, ca.vec(b2), h2))
    fun = ca.Function('diff', [ca.vertcat(*syms)], [b1 - b2, h1 - h2, h2, b2])
    # the parameters are symbols of the model too (parameters as inputs): they take the
    # vehicle's own values (a random mass share, radius or spring-table breakpoint has no
    # body); states, rates and inputs are random, of the size of a ride (0.3 rad, 0.3 m/s)
    model = Model(vehicle, variant, compiled=False)
    own = dict(zip(model.definition.param.names, model.p), dissipation=1.0)
    rng = np.random.default_rng(11)
    for _ in range(5):
        point = [own[s.name()] if s.name() in own else 0.3 * rng.normal() for s in syms]
        db, dh, h, b = (np.array(a) for a in fun(point))
        # the same sums in another order: equal to rounding
        assert np.max(np.abs(db)) <= 1e-12 * max(1.0, np.max(np.abs(b)))
        assert np.max(np.abs(dh)) <= 1e-12 * max(1.0, np.max(np.abs(h)))


@pytest.mark.parametrize('name, variant', [('mp3', 'full'), ('sport_2004', 'full'),
                                           ('scooter_2w', 'simplified')])
def test_joint_chain_angular_velocities_equal_the_rotation_derivative(name, variant):
    # The builder gives each frame's angular velocity as a sum of joint rates times joint
    # axes; it must equal vee(R' R^T) obtained by differentiating the rotation matrix.
    vehicle = load_vehicle(name)
    system = assemble_system(vehicle, variant).system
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


def test_four_link_keeps_the_steering_tubes_parallel_to_the_head():
    # Parallelogram: for any roll, pitch and arm angle, both outer tubes keep the main
    # body's orientation (they translate), and their axes stay parallel to the steering head.
    vehicle = load_vehicle('mp3')
    assembled = assemble_system(vehicle, 'compliant')
    bodies = {b.name: b for b in assembled.system.bodies}
    main = bodies['main_body'].rot
    q = assembled.system.q
    p = assembled.params.vector()
    fun = ca.Function('r', [q, p], [bodies['tube_left'].rot - main,
                                    bodies['tube_right'].rot - main,
                                    bodies['tube_left'].com - bodies['tube_right'].com])
    rng = np.random.default_rng(2)
    pv = assembled.params.values(vehicle, assembled.tyres)
    spans = []
    for _ in range(10):
        qv = rng.uniform(-0.5, 0.5, size=q.numel())
        # the frame twist (issue 13) turns the head, and the tubes with it, against the main
        # body: the parallelogram is checked at zero twist
        qv[assembled.coords.full.index('frame_twist')] = 0.0
        dl, dr, sep = (np.array(a) for a in fun(qv, pv))
        assert np.max(np.abs(dl)) < 1e-14 and np.max(np.abs(dr)) < 1e-14
        spans.append(sep.ravel())
    spans = np.array(spans)
    # the rigid arms keep the tubes 2b apart (b = track/2 - tube_offset) while turning:
    # the separation's length is constant and its direction follows beta
    two_b = vehicle.get('track') - 2 * vehicle.get('four_link.tube_offset')
    np.testing.assert_allclose(np.linalg.norm(spans, axis=1), two_b, rtol=1e-12)
    assert np.ptp(spans[:, 2]) > 0.05
