# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Issue 19: the rider's upper body as a share, and parameters as inputs built once.

References nobody here wrote: the parallel-axis theorem (the two rider parts recombine into the
file's rider), the model's own constant-coefficient build (the parametric tyre gives the same
numbers), and CasADi's serialization (equal structure keys build identical functions).
"""

import numpy as np
import pytest

from mp3_analysis.robustness.space import build_space, overrides
from mp3_sim import model as model_module
from mp3_sim.model import Model
from mp3_sim.trim import sweep
from mp3_sim.tyre_adapter import load_vehicle_tyres
from mp3_sim.vehicle_model import build_model, parameters, structure_key
from mp3_sim.vehicle_params import load_vehicle
from mp3_sim.vehicle_params.schema import rider_parts

SHARED = ('mp3', 'scooter_2w')


def _steiner(mass, d):
    return mass * (d @ d * np.eye(3) - np.outer(d, d))


@pytest.mark.parametrize('name', SHARED)
def test_upper_body_share_keeps_the_nominal_split(name):
    (m, c, inertia), (mu, cu, iu) = rider_parts(load_vehicle(name).data)
    assert mu == pytest.approx(41.0, rel=1e-14)
    assert cu == pytest.approx([0.47, 0.0, 1.10], abs=1e-14)
    assert iu[0, 0] == pytest.approx(1.74, rel=1e-14)


@pytest.mark.parametrize('name', SHARED)
def test_model_parts_recombine_into_the_rider(name):
    """Upper body + rest, by parallel axes about the rider's centre, give the file's rider."""
    vehicle = load_vehicle(name, overrides=['rider.mass=95', 'rider.com.z=1.06'])
    # the rider's upper body is a body of its own only where its lean joint is free: the
    # compliant variant (the paper's 14-DOF full model keeps the rider in one piece)
    model = Model(vehicle, 'compliant', compiled=False)
    bodies = {b.name: b for b in model.bodies()}
    poses = model.body_poses(model.straight_state(5.0))
    (m, c, inertia), (mu, cu, iu) = rider_parts(vehicle.data)
    up, rest = bodies['rider_upper'], bodies['rider']
    assert up.mass + rest.mass == pytest.approx(m, rel=1e-14)
    assert up.mass == pytest.approx(mu, rel=1e-14)
    assert up.inertia == pytest.approx(iu, abs=1e-12)
    # mass centres from the poses (upright, rear contact at the origin: file coordinates)
    pu, pr = poses['rider_upper'][0], poses['rider'][0]
    centre = (up.mass * pu + rest.mass * pr) / m
    assert centre[[0, 2]] == pytest.approx(c[[0, 2]], abs=1e-4)     # tyre sag moves it a little
    total = (up.inertia + _steiner(up.mass, pu - centre) + rest.inertia
             + _steiner(rest.mass, pr - centre))
    assert total == pytest.approx(inertia, abs=1e-9)
    assert np.linalg.eigvalsh(rest.inertia).min() > 0.0


def test_no_rider_sample_fails_on_the_split():
    """Every rider and upper-body range, drawn jointly: the loader accepts every draw."""
    vehicles = [load_vehicle(n) for n in SHARED]
    params = [p for p in build_space(vehicles) if any(
        t[1].startswith(('rider.', 'rider_lean.upper_body')) for t in p.targets)]
    assert len(params) >= 6
    rng = np.random.default_rng(19)
    for _ in range(200):
        row = [p.low + (p.high - p.low) * rng.random() for p in params]
        for v in vehicles:
            v.with_overrides(overrides(params, row, list(SHARED))[v.name])


def _samples(vehicle, count, seed):
    params = build_space([vehicle], ranges=lambda v: [r for r in v.parameter_ranges()
                                                       if r.low < r.high])
    rng = np.random.default_rng(seed)
    for _ in range(count):
        row = [p.nominal + 0.2 * (p.high - p.low) * (rng.random() - 0.5) for p in params]
        yield vehicle.with_overrides(overrides(params, row, [vehicle.name])[vehicle.name])


@pytest.mark.parametrize('name,variant', [('mp3', 'simplified'), ('scooter_2w', 'full'),
                                          ('sport_2004', 'simplified')])
def test_equal_keys_build_identical_functions(name, variant):
    nominal = load_vehicle(name)
    key = structure_key(nominal, variant, load_vehicle_tyres(nominal))
    reference = build_model(nominal, variant).f.serialize()
    for sample in _samples(nominal, 2, seed=3):
        assert structure_key(sample, variant, load_vehicle_tyres(sample)) == key
        assert build_model(sample, variant).f.serialize() == reference


def test_structure_changes_change_the_key():
    mp3 = load_vehicle('mp3')
    key = structure_key(mp3, 'simplified', load_vehicle_tyres(mp3))
    assert structure_key(mp3, 'full', load_vehicle_tyres(mp3)) != key
    other = mp3.with_overrides({'front_wheel.tyre': 'scooter_2w_front_120_70_12'})
    riderless = load_vehicle('mp3', overrides=['rider.mass=0', 'rider.inertia.ixx=0',
                                               'rider.inertia.iyy=0', 'rider.inertia.izz=0',
                                               'rider.inertia.ixz=0'])
    for v in (riderless, other):
        assert structure_key(v, 'full', load_vehicle_tyres(v)) != structure_key(
            mp3, 'full', load_vehicle_tyres(mp3))
    # a number that is zero at nominal is still only a number (a product of inertia)
    tilted = mp3.with_overrides({'four_link.upper_arm.inertia.ixz': 0.001})
    assert structure_key(tilted, 'simplified', load_vehicle_tyres(tilted)) == key


def test_new_parameter_set_is_not_rebuilt(monkeypatch):
    first = Model(load_vehicle('mp3'), 'simplified', compiled=False)
    first.functions()

    def refuse(*args, **kwargs):
        raise AssertionError('a known structure was rebuilt')
    monkeypatch.setattr(model_module, 'build_model', refuse)
    key = 'front_wheel.tyre.lateral.pKy1'
    second = Model(load_vehicle('mp3', overrides=[f'{key}=1.1x', 'rider.mass=90']),
                   'simplified', compiled=False)
    assert second.definition is first.definition
    assert second.functions() is first.functions()
    assert not np.array_equal(second.p, first.p)
    x = first.straight_state(10.0)
    assert not np.allclose(second.f(x), first.f(x))


@pytest.mark.parametrize('name,variant', [('mp3', 'simplified'), ('scooter_2w', 'full'),
                                          ('sharp_1971', 'simplified')])
def test_parametric_tyres_give_the_constant_tyres_numbers(name, variant, monkeypatch):
    """Check f, g with tyre coefficients as parameters against them as constants."""
    vehicle = load_vehicle(name)
    tyres = load_vehicle_tyres(vehicle)
    new = build_model(vehicle, variant, tyres)
    monkeypatch.setattr(parameters, 'SYMBOLIC_TYRES', {})
    old = build_model(vehicle, variant, tyres)
    assert len(new.param.names) > len(old.param.names)
    p_new, p_old = new.param.values(vehicle, tyres), old.param.values(vehicle, tyres)
    model = Model(vehicle, variant, compiled=False)
    for t in sweep(model, [6.0, 30.0], 40.0):
        for fn in ('f', 'g'):
            u = model.full_input(t.u)
            a = np.array(getattr(new, fn)(t.x, t.z, u, p_new, 1.0))
            b = np.array(getattr(old, fn)(t.x, t.z, u, p_old, 1.0))
            if b.size:      # (a compliant model has no algebraic residual)
                assert np.abs(a - b).max() <= 1e-12 * max(1.0, np.abs(b).max())
