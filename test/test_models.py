# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Vehicle models: symmetry, statics, four-link kinematics and the presence of the modes.

All on the CasADi virtual machine (same numbers as the compiled code, no compile wait).
"""

import math

import numpy as np
import pytest

from mp3_sim import modes as modal
from mp3_sim.trim import sweep
from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle

OUT_OF_PLANE = {'phi', 'delta', 'beta', 'v', 'r', 'phi_dot', 'delta_dot', 'beta_dot',
                'frame_twist', 'rear_twist', 'rider_lean'}     # compliances (issue 13)
SWAP = {'theta11': 'theta12', 'chi11': 'chi12', 'left': 'right'}


@pytest.fixture(scope='module', params=['mp3', 'scooter_2w'])
def vehicle(request):
    return load_vehicle(request.param)


def _symmetric_tyres(vehicle):
    """Return the vehicle's tyres with the one asymmetric MF-MC term of Sharp 2004 set to zero.

    rBy3 shifts the combined-slip weighting of Fy in slip angle, so a tyre with rBy3 != 0 is
    not its own mirror image (neither is a vehicle on it); exact mirror checks need rBy3 = 0.
    """
    from mp3_sim.tyre_adapter import load_vehicle_tyres
    tyres = load_vehicle_tyres(vehicle)
    for t in tyres.values():
        if hasattr(t, 'p') and 'rBy3' in t.p:
            t.p = dict(t.p, rBy3=0.0)
    return tyres


@pytest.fixture(scope='module', params=['full', 'simplified'])
def model(request, vehicle):
    return Model(vehicle, request.param, compiled=False, tyres=_symmetric_tyres(vehicle))


def _mirror(model):
    """Matrix of the left-right reflection y -> -y on the state vector."""
    names = model.state_names
    n = len(names)
    m = np.zeros((n, n))
    for i, name in enumerate(names):
        base, _, rest = name.partition('.')
        target = name
        for a, b in SWAP.items():
            if name.startswith(a):
                target = name.replace(a, b, 1)
            elif name.startswith(b):
                target = name.replace(b, a, 1)
        j = names.index(target)
        flip = (name.split('_dot')[0] in OUT_OF_PLANE or name in OUT_OF_PLANE
                or rest == 'slip_y')
        m[j, i] = -1.0 if flip else 1.0
    return m


def test_mirrored_states_give_mirrored_motion(model):
    rng = np.random.default_rng(3)
    mirror = _mirror(model)
    base = model.straight_state(12.0)
    for _ in range(3):
        x = base + 0.02 * rng.normal(size=model.nx) * np.maximum(1.0, np.abs(base)) * 0.1
        u = np.array([rng.normal() * 5, 100.0])
        z = model.solve_z(x, u=u) if model.nz else None
        zm = model.solve_z(mirror @ x, u=u * [-1, 1]) if model.nz else None
        fx = model.f(x, z, u)
        fm = model.f(mirror @ x, zm, u * [-1, 1])
        np.testing.assert_allclose(fm, mirror @ fx, rtol=1e-9, atol=1e-9 * (
            1 + np.max(np.abs(fx))))


def test_straight_running_decouples_in_and_out_of_plane(model):
    trim = sweep(model, [15.0])[0]
    assert trim.converged
    a, _ = model.linearize(trim.x, trim.z, trim.u)
    mirror = _mirror(model)
    # In mirror-symmetric coordinates (sum/difference of left-right pairs) A is block
    # diagonal: symmetric (in-plane) motions never drive antisymmetric (out-of-plane) ones.
    w, v = np.linalg.eigh((mirror + mirror.T) / 2)
    t = v
    ab = t.T @ a @ t
    sym, anti = w > 0, w < 0
    scale = np.max(np.abs(a))
    assert np.max(np.abs(ab[np.ix_(sym, anti)])) < 1e-9 * scale
    assert np.max(np.abs(ab[np.ix_(anti, sym)])) < 1e-9 * scale
    assert abs(trim.value('phi')) < 1e-12 and abs(trim.value('delta')) < 1e-12


def test_static_wheel_loads_sum_to_weight(model):
    trim = sweep(model, [0.5])[0]
    out = model.outputs(trim.x, trim.z, trim.u)
    loads = [out[f'{lab}.fz'] for lab in model.definition.tyre_labels]
    assert sum(loads) == pytest.approx(model.total_weight(), rel=1e-8)
    assert all(f > 0 for f in loads)
    if model.architecture == 'three_wheeler':
        assert out['left.fz'] == pytest.approx(out['right.fz'], rel=1e-9)


@pytest.mark.parametrize('speed', [10.0, 30.0])
def test_capsize_weave_and_wobble_exist(model, speed):
    trim = sweep(model, [speed])[0]
    assert trim.converged
    a, _ = model.linearize(trim.x, trim.z, trim.u)
    labels = {lab for _lam, lab, _v in modal.analyse(model, a)}
    assert {'capsize', 'weave', 'wobble'} <= labels, sorted(labels)


def test_four_link_follows_roll_on_level_ground():
    # With the wheel planes on the tube axes and the arm axis along x (caster -> 0), the
    # parallelogram keeps the arms level: beta = -phi exactly.
    v = load_vehicle('mp3', overrides={'four_link.tube_offset': 0.0, 'steering.caster': 1e-6})
    m = Model(v, 'simplified', compiled=False)
    for phi in (0.05, 0.2, -0.4):
        x = m.straight_state(5.0)
        x[m.index('phi')] = phi
        q = m.outputs(x)['q_full']
        beta = q[m.definition.coords_full.index('beta')]
        assert beta == pytest.approx(-phi, abs=1e-9)
    # In general the lean ratio is (1 + tube_offset/b)/cos(caster) at small angles.
    v = load_vehicle('mp3')
    m = Model(v, 'simplified', compiled=False)
    x = m.straight_state(5.0)
    x[m.index('phi')] = 1e-4
    q = m.outputs(x)['q_full']
    beta = q[m.definition.coords_full.index('beta')]
    assert -beta / 1e-4 == pytest.approx(modal._lean_ratio(v), rel=1e-3)
    assert all(abs(m.outputs(x)[f'penetration{i}']) < 1e-12 for i in range(3))


def test_steady_turns_mirror_left_and_right():
    v = load_vehicle('mp3')
    m = Model(v, 'simplified', compiled=False, tyres=_symmetric_tyres(v))
    speeds = [4.0, 6.0, 8.0, 10.0]
    left = sweep(m, speeds, radius=13.0)
    right = sweep(m, speeds, radius=-13.0)
    for a, b in zip(left, right):
        assert a.converged and b.converged
        ra, rb = a.row(), b.row()
        for key in ('roll_rad', 'steer_rad', 'steering_torque_nm', 'yaw_rate_rps'):
            assert ra[key] == pytest.approx(-rb[key], rel=1e-7, abs=1e-10)
        assert ra['drive_force_n'] == pytest.approx(rb['drive_force_n'], rel=1e-7)
        # a left turn leans left (negative roll) with positive yaw rate
        assert ra['roll_rad'] < 0 and ra['yaw_rate_rps'] > 0
        # thin-tyre closed form (roll from the vertical): within 3 degrees of atan(v^2/gR)
        assert abs(abs(ra['roll_rad']) - math.atan(a.speed ** 2 / (9.81 * 13.0))) < \
            math.radians(3)
