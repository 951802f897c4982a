# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The computed cycles checked with the project's own simulator (mp3_sim.simulate, RK4).

* mp3 wobble (subcritical at 44.64 m/s): an unstable cycle below the crossing. A start on it
  returns to it after one period; at the same speed (steady state linearly stable) a kick of
  0.7 times the cycle decays and one of 1.3 times grows.
* sport_2004 weave (supercritical at 44.46 m/s): a stable cycle above the crossing (speed
  held). A start on it returns after one period. The simulator's speed is free (constant
  drive force), so attraction is checked on the throttle system's cycles
  (:mod:`mp3_analysis.nonlinear.throttle`), which are the simulator's: the cycle at 403 N
  attracts starts at 0.8 and 1.2 times it as its multipliers say. The held cycle at 46.5 m/s
  is not a cycle at its own mean drive force (426 N): there the throttle cycle runs 1.5 m/s
  slower with 1.8x the steer, and a start on the held cycle leaves it.
* mp3 wobble at a throttle: supercritical (l1 < 0), but the branch folds back 0.3 N above the
  Hopf force at about 1 deg; the throttle cycle returns after one period.
* The l1 law near the Hopf point, up to the constant offset a non-smooth |x| x term gives.

Tolerances: the return check's deviation is measured in units of each state's amplitude on the
cycle (floored at 1e-3 of the largest); RK4 at <= 0.5 ms with the cycle's drive force sampled
at mid-step gives 2e-4 (sport_2004 at 46.5 m/s, measured; 2.4e-5 at a quarter of the step),
1e-3 allowed; at a constant drive force (throttle cycles) 1.3e-6 measured, 1e-5 allowed.
"""

import math

import numpy as np
import pytest

from mp3_analysis.nonlinear import timedomain as td
from mp3_analysis.nonlinear.continuation import HopfStart, predicted_orbit
from mp3_analysis.nonlinear.cycles import cycle_branch
from mp3_analysis.nonlinear.throttle import throttle_point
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


@pytest.fixture(scope='module')
def sport_throttle(sport_weave):
    """Continue the sport_2004 weave at a constant drive force (speed free), past 426 N."""
    model, hp, _branch, _point = sport_weave
    tp = throttle_point(hp)
    branch = cycle_branch(tp, (hp.speed - 10, hp.speed + 10), n_points=20, n_elements=20,
                          ds_max=1.5)
    picked = min((p for p in branch.points if p.stable), key=lambda p: abs(p.a - 400.0))
    return model, tp, branch, picked


def test_mp3_wobble_cycle_is_unstable_below_the_crossing(mp3_wobble):
    _model, hp, branch, point = mp3_wobble
    assert hp.hopf.verdict == 'subcritical'
    assert point.a < hp.speed and not point.stable
    assert abs(point.a - 43.1) < 0.5
    # near the Hopf point the cycle follows the l1 law up to the offset of
    # test_amplitude_follows_the_l1_law_near_the_hopf_point (measured +0.012 deg at 0.2 deg)
    first = branch.points[0]
    law = hp.hopf.amplitude_coefficients()[hp.dae.index('delta')] * math.sqrt(
        abs(first.a - hp.speed))
    assert abs(math.degrees(branch.amplitude(first, 'delta') - law)) < 0.015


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


def test_sport_weave_throttle_cycle_is_stable_and_returns(sport_throttle):
    model, tp, branch, point = sport_throttle
    assert tp.hopf.verdict == 'supercritical'            # constant drive force, speed free
    assert point.stable and abs(point.a - 400.0) < 5.0
    # a constant force needs no interpolated input: measured 1.3e-6
    assert td.return_check(model, branch, point, compiled=True) < 1e-5


def test_sport_weave_throttle_cycle_attracts_nearby_starts(sport_throttle):
    # the system the simulator integrates: the throttle cycle attracts starts at 0.8 and 1.2
    # times it (speed included) as its Floquet multipliers say: the deviation shrinks by
    # |mu|^k over k periods (mu = 0.981 e^(+-0.024 i) here, the speed's slow spiral)
    model, _tp, branch, point = sport_throttle
    cycle = math.degrees(branch.amplitude(point, 'delta'))
    steady = td.steady_state(model, branch, point)
    periods = 200
    left = abs(point.multipliers[0]) ** periods                # 0.024
    for factor in (0.8, 1.2):
        run = td.amplitude_after(model, td.kicked_state(branch, point, steady, factor),
                                 steady.speed, point.period, periods, point.a, compiled=True)
        assert run.status == 'completed'
        assert abs(run.start_steer_amp_deg / cycle - 1) > 0.15              # started away
        # measured 0.5 % and 6 mm/s against 0.47 % and 5 mm/s from |mu|^200: 2x allowed
        assert abs(run.steer_amp_deg / cycle - 1) < 2 * 0.2 * left
        assert abs(run.speed_mps - branch.speed(point)) < 2 * 0.2 * left * abs(
            steady.speed - branch.speed(point))


def test_held_weave_cycle_is_not_a_cycle_at_a_constant_drive_force(sport_weave,
                                                                    sport_throttle):
    # why the held-speed cycle does not attract in the simulator: at its own mean drive force
    # the throttle system's cycle runs 1.5 m/s slower with 1.8x the steer (the weave's tyre
    # drag eats the force), so a start on the held cycle at that constant force leaves it
    model, _hp, held, point = sport_weave
    _m, _tp, throttle, _p = sport_throttle
    force = td.mean_drive_force(held, point)                           # 426 N at 46.5 m/s
    near = min((p for p in throttle.points if p.stable), key=lambda p: abs(p.a - force))
    there = throttle.cont.at_parameter(near.v, force)              # the throttle cycle there
    assert there is not None and there.stable                    # |mu| 0.987 (measured)
    speed, steer = throttle.speed(there), throttle.amplitude(there, 'delta')
    # measured: 44.97 m/s and 5.4 deg against 46.51 m/s and 3.0 deg held
    assert speed < point.a - 1.0 and steer > 1.5 * held.amplitude(point, 'delta')
    run = td.amplitude_after(model, td.orbit_state(held, point), point.a, point.period, 24,
                             force, compiled=True)
    cycle = math.degrees(held.amplitude(point, 'delta'))
    # measured: 3.0 -> 6.2 deg of steer and 46.51 -> 46.15 m/s in 6 s
    assert run.steer_amp_deg > 1.5 * cycle and run.speed_drift_mps < -0.2


def _law_check(hp, branch, steers):
    """(amplitude, l1 law) in deg at the cycles the law puts at the given steer (deg)."""
    h, k = hp.hopf, hp.dae.index('delta')
    coeff = h.amplitude_coefficients()[k]
    start = HopfStart(hp.y0, hp.w0, hp.a0, hp.at, h)
    out = []
    for steer in steers:
        da = h.cycle_side() * (math.radians(steer) / coeff) ** 2
        got = branch.cont.at_parameter(predicted_orbit(branch.col, start, hp.a0 + da),
                                       hp.a0 + da)
        assert got is not None
        out.append((math.degrees(branch.col.amplitude(got.v, k)),
                    math.degrees(coeff * math.sqrt(abs(da)))))
    return np.array(out)


def test_amplitude_follows_the_l1_law_near_the_hopf_point(sport_weave, mp3_wobble):
    # The l1 law holds up to a constant offset of the amplitude: amplitude = law + c + O(da)
    # with c = 0.0037 deg (sport_2004 weave), about 0.01 deg (mp3 wobble). An additive c is
    # what a term in |x| x of the vector field gives (first harmonic 8/(3 pi) A^2: a
    # quadratic amplitude term that the C^3 normal form has not; the Magic Formula's |camber|
    # terms are of that kind). So the relative error shrinks with da down to about 0.3 deg,
    # then grows as c / amplitude; the tolerance is on the offset: constant to 15 % between
    # 0.1 and 0.05 deg, and after removing it the law's error falls with da (measured
    # -1.4 %, -0.6 %, -0.3 % at 0.8, 0.4, 0.2 deg), as an O(da) correction does.
    _m, hp, branch, _p = sport_weave
    amp, law = _law_check(hp, branch, (0.8, 0.4, 0.2, 0.1, 0.05)).T
    offset = amp - law
    assert 0 < offset[3] < 0.005 and offset[4] == pytest.approx(offset[3], rel=0.15)
    rel = (amp - law - offset[3:].mean()) / law
    assert abs(rel[0]) > abs(rel[1]) > abs(rel[2]) and abs(rel[2]) < 0.005
    assert abs(rel[0]) < 0.02
    _m, hp, branch, _p = mp3_wobble
    amp, law = _law_check(hp, branch, (0.4, 0.2)).T
    assert np.all(np.abs(amp - law) < 0.015)                 # measured 0.0096, 0.0118 deg


def test_mp3_wobble_at_a_throttle_folds_back_at_once(mp3_wobble):
    # at a constant drive force (speed free) the mp3 wobble's l1 is negative: a stable cycle
    # is born, but it folds back 0.3 N above the Hopf force at about 1 deg of steer and the
    # branch then runs down in force and mean speed, unstable, like the held-speed one: the
    # straight run below the crossing is still stable only for small disturbances
    model, hp, _branch, _point = mp3_wobble
    tp = throttle_point(hp)
    assert tp.hopf.verdict == 'supercritical' and hp.hopf.verdict == 'subcritical'
    branch = cycle_branch(tp, (hp.speed - 5, hp.speed + 5), n_points=10, n_elements=20,
                          ds_max=3.0)
    assert len(branch.folds) == 1
    fold = branch.folds[0]
    # measured: 704.40 N (0.30 N above the Hopf force 704.10 N), 0.99 deg, 44.60 m/s mean
    assert 0 < fold.a - tp.a0 < 1.0
    steer = math.degrees(branch.col.amplitude(fold.v, tp.dae.index('delta')))
    assert 0.5 < steer < 1.5
    assert branch.points[0].stable and not branch.points[-1].stable
    assert branch.points[-1].a < tp.a0 and branch.speed(branch.points[-1]) < hp.speed
    # and the simulator at that constant force agrees with the cycle after one period
    assert td.return_check(model, branch, branch.points[-1], compiled=True) < 1e-5
