# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The computed cycles checked with the project's own simulator (mp3_sim.simulate, RK4).

* mp3 wobble (subcritical at 44.64 m/s): an unstable cycle below the crossing. A start on it
  returns to it after one period; at the same speed (steady state linearly stable) a kick of
  0.7 times the cycle decays and one of 1.3 times grows.
* sport_2004 weave (supercritical at 44.46 m/s): a stable cycle above the crossing (speed
  held). A start on it returns after one period. That starts at half and 1.5 times the cycle
  end on it is NOT shown: in the simulator, whose speed is free, they do not (strict xfail
  below, reported as open in issue 20).

Tolerances: the return check's deviation is measured in units of each state's amplitude on the
cycle (floored at 1e-3 of the largest); RK4 at <= 0.5 ms with the cycle's drive force sampled
at mid-step gives 2e-4 (sport_2004 at 46.5 m/s, measured; 2.4e-5 at a quarter of the step),
1e-3 allowed.
"""

import math

import pytest

from mp3_analysis.nonlinear import timedomain as td
from mp3_analysis.nonlinear.cycles import cycle_branch
from mp3_analysis.nonlinear.vehicle import hopf_point
from mp3_sim.model import Model
from mp3_sim.trim import straight, sweep
from mp3_sim.vehicle_params import load_vehicle

RETURN_TOL = 1e-3


def _branch(name, speed, freq, stop):
    model = Model(load_vehicle(name), 'simplified', compiled=False)
    hp = hopf_point(model, sweep(model, [speed])[0], omega_guess=2 * math.pi * freq)
    branch = cycle_branch(hp, (speed - 10, speed + 10), n_points=20, n_elements=20,
                          ds_max=1.0)
    picked = min(branch.points, key=lambda p: abs(p.a - stop))
    return model, hp, branch, picked


@pytest.fixture(scope='module')
def mp3_wobble():
    return _branch('mp3', 44.6385, 7.76, 43.1)


@pytest.fixture(scope='module')
def sport_weave():
    return _branch('sport_2004', 44.4601, 3.91, 46.5)


def test_mp3_wobble_cycle_is_unstable_below_the_crossing(mp3_wobble):
    _model, hp, branch, point = mp3_wobble
    assert hp.hopf.verdict == 'subcritical'
    assert point.a < hp.speed and not point.stable
    assert abs(point.a - 43.1) < 0.5
    # near the Hopf point the cycle follows the l1 law (measured ratio 1.06 at 0.2 deg)
    first = branch.points[0]
    law = hp.hopf.amplitude_coefficients()[hp.dae.index('delta')] * math.sqrt(
        abs(first.a - hp.speed))
    assert branch.amplitude(first, 'delta') / law == pytest.approx(1.0, abs=0.1)


def test_mp3_wobble_start_on_the_cycle_returns_after_one_period(mp3_wobble):
    model, _hp, branch, point = mp3_wobble
    assert td.return_check(model, branch, point, compiled=True) < RETURN_TOL


def test_mp3_wobble_kicks_beside_the_unstable_cycle(mp3_wobble):
    model, _hp, branch, point = mp3_wobble
    steady = straight(model, point.a)
    drive = float(steady.u[1])
    small = td.amplitude_after(model, td.kicked_state(branch, point, steady, 0.7), point.a,
                               point.period, 30, drive, compiled=True)
    large = td.amplitude_after(model, td.kicked_state(branch, point, steady, 1.3), point.a,
                               point.period, 30, drive, compiled=True)
    assert small.status == 'completed'
    assert small.steer_amp_deg < 0.5 * small.start_steer_amp_deg       # decays
    assert large.status != 'completed' or large.steer_amp_deg > 2 * large.start_steer_amp_deg


def test_sport_weave_cycle_is_stable_and_returns(sport_weave):
    model, hp, branch, point = sport_weave
    assert hp.hopf.verdict == 'supercritical'
    assert point.a > hp.speed and point.stable            # speed held: multipliers < 1
    assert td.return_check(model, branch, point, compiled=True) < RETURN_TOL


@pytest.mark.xfail(strict=True, reason='open (issue 20): in the simulator, whose speed is '
                   'free, starts at 0.5 and 1.5 times the sport_2004 weave cycle at 46.5 m/s '
                   'do not settle on it (constant drive force: the amplitude grows past it and '
                   'the run diverges at 15 s, the speed falling 5 m/s; a cruise control does '
                   'not change it), although its multipliers with the speed held are all '
                   'inside the unit circle (largest 0.953)')
def test_sport_weave_cycle_attracts_nearby_starts(sport_weave):
    model, _hp, branch, point = sport_weave
    cycle = math.degrees(branch.amplitude(point, 'delta'))
    steady = straight(model, point.a)
    drive = td.mean_drive_force(branch, point)
    for factor in (0.5, 1.5):
        run = td.amplitude_after(model, td.kicked_state(branch, point, steady, factor),
                                 point.a, point.period, 60, drive, compiled=True)
        assert run.status == 'completed'
        assert abs(run.start_steer_amp_deg - cycle) > 0.3 * cycle          # started away
        assert run.steer_amp_deg == pytest.approx(cycle, rel=0.05)         # ended on it
