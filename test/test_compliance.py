# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Compliance joints of the full model: frame twist, rear twist, rider lean (issue 13).

Checks against numbers nobody here wrote: a very stiff joint is the rigid model (eigenvalues),
energy with dissipation off, mirror symmetry, and Sharp et al. (2004)'s trend for their sport
machine with its declared frame twist and rider lean (config/reference/
sharp2004_compliance.yaml: wobble about 7.6 Hz, least damped near 13 m/s).
"""

import os

import numpy as np
import pytest
from test_models import _symmetric_tyres

from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.simulate import simulate
from mp3_sim.trim import straight
from mp3_sim.vehicle_params import config_dir, load_vehicle

JOINTS = ('frame_twist', 'rear_twist', 'rider_lean')
STIFF = 1e12     # N m/rad: the eigenvalues converge as 1/k (1.3e-6 at 1e10, 1.3e-8 here)


def _without_joints(name, tmp_path):
    """Write a copy of a shipped vehicle file without its compliance sections."""
    path = os.path.join(config_dir('vehicles'), f'{name}.yaml')
    kept, skipping = [], False
    with open(path, encoding='utf-8') as src:
        for line in src:
            top = line[:1].isalpha()
            if top:
                skipping = line.split(':')[0] in JOINTS
            if not skipping:
                kept.append(line)
    out = tmp_path / f'{name}.yaml'
    out.write_text(''.join(kept).replace(f'name: {name}', f'name: {name}_rigid'))
    return str(out)


def _stiff(name):
    vehicle = load_vehicle(name)
    return load_vehicle(name, {f'{j}.stiffness': STIFF for j in JOINTS if vehicle.has(j)})


def _eigenvalues(model, speed):
    trim = straight(model, speed)
    assert trim.converged
    return np.linalg.eigvals(model.linearize(trim.x, trim.z, trim.u)[0])


@pytest.mark.parametrize('name', ['sport_2004', 'mp3'])
def test_stiff_joints_reproduce_the_rigid_model(name, tmp_path):
    rigid = Model(load_vehicle(_without_joints(name, tmp_path)), 'full', compiled=False)
    stiff = Model(_stiff(name), 'compliant', compiled=False)
    added = [n for n in stiff.state_names if n not in rigid.state_names]
    assert added and all(n.split('_dot')[0] in JOINTS for n in added), added
    for speed in (8.0, 30.0):
        lam_rigid, lam_stiff = _eigenvalues(rigid, speed), _eigenvalues(stiff, speed)
        for lam in lam_rigid:
            err = np.min(np.abs(lam_stiff - lam))
            assert err <= 1e-6 * max(abs(lam), 1.0), (speed, lam, err)
        # the extra roots are the joints' own, far above the vehicle's
        extra = sorted(lam_stiff, key=lambda v: -abs(v))[:len(added)]
        assert min(abs(v) for v in extra) > 1e4


def test_energy_is_conserved_with_the_joints():
    m = Model(load_vehicle('sport_2004'), 'compliant', compiled=False)
    x0 = m.straight_state(10.0)
    for name, dv in (('r2', -0.003), ('frame_twist', 0.002), ('rider_lean', 0.02),
                     ('rider_lean_dot', -0.2), ('frame_twist_dot', 0.3)):
        x0[m.index(name)] += dv
    # without tyre side forces nothing holds the steer: 0.4 s, before it reaches the lock
    res = simulate(m, 0.4, x0=x0, dt=1 / 4000, diss=0.0, record_every=20)
    assert res.ok(), res.reason
    lay = res.layout
    energy = np.array([m.energy(s[lay.npose:lay.npose + m.nx]) for s in res.states])
    assert np.max(np.abs(energy - energy[0])) / abs(energy[0]) < 1e-6
    # the joints did move and exchange energy with the rest
    assert np.ptp(res.column('rider_lean')) > 0.01
    assert np.ptp(res.column('frame_twist')) > 1e-4


def _mirror(model):
    """Reflection y -> -y on the state vector (out-of-plane coordinates change sign)."""
    out_of_plane = {'phi', 'delta', 'v', 'r'} | set(JOINTS)
    names = model.state_names
    mirror = np.zeros((len(names), len(names)))
    for i, name in enumerate(names):
        base, _, rest = name.partition('.')
        flip = name.split('_dot')[0] in out_of_plane or name in out_of_plane or rest == 'slip_y'
        mirror[i, i] = -1.0 if flip else 1.0
    return mirror


def test_mirror_symmetry_with_the_joints():
    vehicle = load_vehicle('sport_2004')
    m = Model(vehicle, 'compliant', compiled=False, tyres=_symmetric_tyres(vehicle))
    mirror = _mirror(m)
    flip_u = np.array([-1.0, 1.0, -1.0])     # steering torque, drive force, lean torque
    rng = np.random.default_rng(13)
    base = m.straight_state(15.0)
    for _ in range(3):
        x = base + 0.002 * rng.normal(size=m.nx) * np.maximum(1.0, np.abs(base))
        u = np.array([rng.normal() * 5, 100.0, rng.normal() * 20])
        fx, fm = m.f(x, None, u), m.f(mirror @ x, None, u * flip_u)
        np.testing.assert_allclose(fm, mirror @ fx, rtol=1e-9,
                                   atol=1e-9 * (1 + np.max(np.abs(fx))))


def test_rider_lean_torque_is_an_input():
    m = Model(load_vehicle('sport_2004'), 'compliant', compiled=False)
    assert m.input_names == ['steering_torque', 'drive_force', 'rider_lean_torque']
    trim = straight(m, 10.0)
    assert trim.converged and len(trim.u) == 2       # the lean torque is held at 0
    np.testing.assert_array_equal(m.f(trim.x, None, trim.u),
                                  m.f(trim.x, None, [*trim.u, 0.0]))
    _a, b = m.linearize(trim.x, None, trim.u)
    lean = b[:, 2]
    # a lean torque accelerates the lean joint first (positive: upper body leans right)
    assert lean[m.index('rider_lean_dot')] > 0
    assert lean[m.index('rider_lean')] == 0.0
    # the simplified variant locks the joint and has no lean input
    assert Model(load_vehicle('sport_2004'), 'simplified', compiled=False).nu == 2


def test_sport_2004_wobble_least_damped_at_medium_speed():
    """Sharp et al. 2004: with frame twist the wobble is least damped near 13 m/s, ~7.6 Hz."""
    m = Model(load_vehicle('sport_2004'), 'compliant')
    speeds = np.arange(5.0, 60.01, 2.5)
    sweep = EigenSweep(m, speeds)
    assert all(t.converged for t in sweep.trims)
    wobble = sweep.mode_series('wobble')
    damping = -wobble.real / np.abs(wobble)
    i = int(np.nanargmin(damping))
    assert 8.0 <= speeds[i] <= 25.0, (speeds[i], damping)
    assert 6.0 <= wobble[i].imag / (2 * np.pi) <= 9.5, wobble[i]
    # and better damped at high speed than at its minimum (the frame twist's effect)
    assert damping[-1] > 2 * damping[i]
    # weave lightly damped at high speed (below 0.1 from 45 m/s)
    weave = sweep.mode_series('weave')
    high = (speeds >= 45.0) & np.isfinite(weave.real)
    assert high.sum() >= 4
    assert np.all(-weave.real[high] / np.abs(weave[high]) < 0.1)


def test_lean_torque_manoeuvre_drives_the_lean_joint(tmp_path):
    from mp3_analysis.cli.parser import main
    from mp3_driver.manoeuvre import CHANNELS, load
    path = os.path.join(config_dir('manoeuvres'), 'rider_lean_impulse.yaml')
    man = load(path)
    assert man.leans and CHANNELS[2] == 'rider_lean_torque'
    assert man.value(0.55) == (0.0, 0.0, 60.0) and man.value(0.7) == (0.0, 0.0, 0.0)
    out = tmp_path / 'run.csv'
    assert main(['simulate', 'sport_2004', '--model', 'compliant', '--duration', '1.0',
                 '--speed', '20', '--input', path, '--out', str(out), '--every', '20']) == 0
    with open(out, encoding='utf-8') as fh:
        head = fh.readline().strip().split(',')
        rows = np.array([[float(v) for v in line.split(',')] for line in fh])
    assert head[-3:] == ['steering_torque', 'drive_force', 'rider_lean_torque']
    lean = rows[:, head.index('rider_lean')]
    assert np.max(np.abs(lean)) > 1e-3          # the pulse leaned the rider
    assert np.max(rows[:, -1]) == 60.0
    # a model without the joint refuses the channel with one line (exit code 2)
    assert main(['simulate', 'sport_2004', '--model', 'simplified', '--duration', '0.1',
                 '--input', path]) == 2
