# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""hopf + limit-cycles + the time-domain checks on vehicles the tools were not tuned on.

scooter_2w (simplified), wobble at 55.83 m/s (6.94 Hz): subcritical with the speed held and at
a constant drive force (speed free, :mod:`mp3_analysis.nonlinear.throttle`). The throttle
branch, the system the simulator integrates, is checked there: a start on a cycle returns
after one period; the cycle is unstable (leading multiplier 1.039 at 54.9 m/s), and at the
same constant force a kick of 0.7 times it decays while one of 1.3 times grows.

mp3 full model (28 states), wobble at 51.21 m/s: subcritical held and at a throttle; the first
held cycles below the crossing are unstable and a start on one returns after one period.
"""

import math

import pytest

from mp3_analysis.nonlinear import timedomain as td
from mp3_analysis.nonlinear.cycles import cycle_branch
from mp3_analysis.nonlinear.throttle import throttle_point
from mp3_analysis.nonlinear.vehicle import hopf_point
from mp3_sim.model import Model
from mp3_sim.trim import sweep
from mp3_sim.vehicle_params import load_vehicle

WOBBLE = 55.828                 # EigenSweep crossing (m/s), simplified scooter_2w


@pytest.fixture(scope='module')
def scooter_wobble():
    model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    hp = hopf_point(model, sweep(model, [WOBBLE])[0], omega_guess=2 * math.pi * 6.94)
    tp = throttle_point(hp)
    branch = cycle_branch(tp, (WOBBLE - 10, WOBBLE + 10), n_points=11, n_elements=20,
                          ds_max=1.0)
    return model, hp, tp, branch, branch.points[-1]


def test_scooter_wobble_is_subcritical_held_and_at_a_throttle(scooter_wobble):
    _model, hp, tp, branch, point = scooter_wobble
    assert hp.speed == pytest.approx(WOBBLE, abs=2e-3)
    assert hp.hopf.verdict == 'subcritical' and tp.hopf.verdict == 'subcritical'
    assert tp.a0 == pytest.approx(float(hp.trim.u[1]), rel=1e-12)    # the same steady state
    assert all(not p.stable for p in branch.points)
    assert branch.speed(point) < hp.speed - 0.5 and point.a < tp.a0       # below: unstable
    first = branch.points[0]
    law = tp.hopf.amplitude_coefficients()[tp.dae.index('delta')] * math.sqrt(
        abs(first.a - tp.a0))
    # the l1 law up to the non-smooth offset (test_nonlinear_timedomain): measured 0.012 deg
    assert abs(math.degrees(branch.amplitude(first, 'delta') - law)) < 0.015


def test_scooter_wobble_start_on_the_cycle_returns(scooter_wobble):
    model, _hp, _tp, branch, point = scooter_wobble
    assert td.return_check(model, branch, point, compiled=True) < 1e-5


def test_scooter_wobble_kicks_beside_the_unstable_cycle(scooter_wobble):
    model, _hp, _tp, branch, point = scooter_wobble
    steady = td.steady_state(model, branch, point)
    runs = {f: td.amplitude_after(model, td.kicked_state(branch, point, steady, f),
                                  steady.speed, point.period, 40, point.a, compiled=True)
            for f in (0.7, 1.3)}
    small, large = runs[0.7], runs[1.3]
    # measured over 40 periods (5.8 s): 1.95 -> 1.29 deg (the steady state 0.9 m/s below the
    # crossing is only weakly damped); the 1.3x kick grows or diverges
    assert small.status == 'completed', runs
    assert small.steer_amp_deg < 0.75 * small.start_steer_amp_deg, runs
    assert large.status != 'completed' or large.steer_amp_deg > 1.5 * large.start_steer_amp_deg, \
        runs


def test_mp3_full_model_wobble_end_to_end():
    model = Model(load_vehicle('mp3'), 'full', compiled=False)
    hp = hopf_point(model, sweep(model, [51.208])[0], omega_guess=2 * math.pi * 7.23)
    # measured: 51.2085 m/s, l1 2.9e-3 held and 2.3e-3 at a throttle
    assert hp.speed == pytest.approx(51.2085, abs=2e-3) and abs(hp.hopf.re_lambda) < 1e-9
    assert hp.hopf.verdict == 'subcritical'
    assert throttle_point(hp).hopf.verdict == 'subcritical'
    branch = cycle_branch(hp, (hp.speed - 5, hp.speed + 5), n_points=4, n_elements=20,
                          ds_max=1.0)
    assert len(branch.points) == 4
    assert all(p.a < hp.speed and not p.stable for p in branch.points)
    # measured 5.3e-5 with the cycle's own (interpolated) drive force
    assert td.return_check(model, branch, branch.points[-1], compiled=True) < 1e-3
