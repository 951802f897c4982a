# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Virtual driver: closed-loop tracking, mirror symmetry, saturation, and the driver method.

All on the CasADi virtual machine. The closed loops step RK4 at 4 ms with the command held
over each step (the simplified models' fastest modes, ~80 rad/s, are well inside RK4's
stability limit at that step), to keep the suite quick.
"""

import math

import numpy as np
import pytest

from mp3_analysis.driver_method import compare_with_trim, quasi_steady_sweep
from mp3_driver.controller import VirtualDriver
from mp3_sim.errors import InputError
from mp3_sim.integrators import RK4
from mp3_sim.model import Model
from mp3_sim.simulate import initial_state
from mp3_sim.stepper import straight_stepper
from mp3_sim.vehicle_params import load_vehicle

DT = 4e-3


@pytest.fixture(scope='module')
def mp3():
    """Return the mp3 simplified model on the virtual machine."""
    return Model(load_vehicle('mp3'), 'simplified', compiled=False)


def _closed_loop(model, speed, radius, duration, x0_speed=None, disturb=0.0):
    integ = RK4(model, chunk=1)
    lay = integ.layout
    big = initial_state(model, x0_speed or speed)
    big[lay.npose + model.index('phi_dot')] += disturb
    drv = VirtualDriver(model, speed=speed, radius=radius)
    t, hist = 0.0, []
    for _ in range(int(round(duration / DT))):
        pose, x, _z = lay.split(big)
        u = drv.command(t, pose, x)
        assert all(math.isfinite(c) for c in u)
        out, _res = integ.run_chunk(big, [u], DT)
        big = out[:, -1]
        t += DT
        hist.append((t, big.copy(), u))
        assert abs(big[lay.npose + model.index('phi')]) < 1.2, 'capsized'
    return lay, hist


def test_straight_recovers_from_a_roll_kick_and_holds_speed(mp3):
    """Straight at 8 m/s from 7 m/s with a 0.3 rad/s roll-rate kick: upright, on the line."""
    lay, hist = _closed_loop(mp3, 8.0, math.inf, 8.0, x0_speed=7.0, disturb=0.3)
    pose, x, _ = lay.split(hist[-1][1])
    assert abs(x[mp3.index('phi')]) < 0.01
    assert abs(pose[1]) < 0.3
    assert abs(math.hypot(x[mp3.index('u')], x[mp3.index('v')]) - 8.0) < 0.1


@pytest.mark.parametrize('radius', [13.0, -13.0])
def test_circle_tracks_radius_and_speed_mirrored(mp3, radius):
    """R = +-13 m at 6 m/s: radius error < 2 % after settling, speed held, roll mirrored."""
    lay, hist = _closed_loop(mp3, 6.0, radius, 10.0)
    errs, rolls = [], []
    for t, big, _u in hist:
        if t > 7.0:
            pose, x, _ = lay.split(big)
            errs.append(math.hypot(pose[0], pose[1] - radius) / abs(radius) - 1.0)
            rolls.append(x[mp3.index('phi')])
    pose, x, _ = lay.split(hist[-1][1])
    assert max(abs(e) for e in errs) < 0.02
    assert abs(math.hypot(x[mp3.index('u')], x[mp3.index('v')]) - 6.0) < 0.15
    # left turn: positive yaw rate, negative roll (README signs); right turn the mirror
    assert math.copysign(1.0, x[mp3.index('r')]) == math.copysign(1.0, radius)
    assert math.copysign(1.0, np.mean(rolls)) == -math.copysign(1.0, radius)
    _ROLL[radius] = np.mean(rolls)
    if len(_ROLL) == 2:
        assert abs(_ROLL[13.0] + _ROLL[-13.0]) < 1e-3


_ROLL = {}


def test_no_nan_with_absurd_targets(mp3):
    """Absurd finite targets and states are saturated; non-finite targets raise."""
    drv = VirtualDriver(mp3, speed=1e9, radius=1e-6)
    x = mp3.straight_state(5.0)
    for pose in [(0, 0, 0), (1e9, -1e9, 1e6), (0, 0, float('nan'))]:
        tau, force = drv.command(0.1, pose, x)
        assert math.isfinite(tau) and math.isfinite(force)
        assert abs(tau) <= drv.gains['max_torque']
    xbad = x.copy()
    xbad[mp3.index('phi')] = float('inf')
    assert all(math.isfinite(c) for c in drv.command(0.2, (0, 0, 0), xbad))
    for kw in ({'speed': float('nan')}, {'radius': float('nan')}, {'speed': float('inf')},
               {'acceleration': float('nan')}, {'radius': 0.0}):
        with pytest.raises(InputError):
            drv.set_target(**kw)
    drv.set_target(speed=-5, radius=-math.inf, acceleration=1e6)
    drv.reset()
    assert all(math.isfinite(c) for c in drv.command(0.0, (0, 0, 0), x))


def test_driver_method_agrees_with_trim(mp3):
    """mp3 simplified, R = 13 m, 4-8 m/s: roll 0.5 deg, steer 10 % / 0.2 deg, torque 10 %."""
    rows = compare_with_trim(mp3, 13.0, [4.0, 6.0, 8.0], acceleration=0.3, dt=DT, hold=DT)
    assert len(rows) == 3
    for r in rows:
        assert r['trim_converged']
        assert abs(math.degrees(r['roll_rad_diff'])) < 0.5
        assert abs(r['steer_rad_diff']) < max(0.1 * abs(r['steer_rad_trim']),
                                              math.radians(0.2))
        assert abs(r['steering_torque_nm_diff']) < 0.1 * abs(r['steering_torque_nm_trim'])


def test_driver_method_stops_cleanly_on_capsize(mp3):
    """A driver that steers the wrong way: the sweep stops with a status, no NaN."""
    drv = VirtualDriver(mp3, gains={'kp': -400.0, 'kd': 0.0, 'cs': 0.0, 'ki_roll': 0.0})
    res = quasi_steady_sweep(mp3, 13.0, 3.0, 4.0, dt=DT, hold=DT, settle_max=5.0,
                             driver=drv)
    assert res.status in ('capsized', 'diverged')
    assert 'rad' in res.reason


def test_roll_reference_starts_at_the_measured_roll_and_is_rate_limited(mp3):
    """Entering a turn from upright: no step in the roll reference on the first call."""
    drv = VirtualDriver(mp3, speed=10.0, radius=20.0)
    x = initial_state(mp3, 10.0)[RK4(mp3, chunk=1).layout.npose:]
    tau, _force = drv.command(0.0, (0.0, 0.0, 0.0), x)
    assert drv.last['roll_ref'] == pytest.approx(float(x[mp3.index('phi')]), abs=1e-12)
    assert abs(tau) < 0.1 * drv.gains['max_torque']       # not a saturated kick
    drv.command(0.01, (0.1, 0.0, 0.0), x)
    assert abs(drv.last['roll_ref']) <= drv.gains['max_roll_rate'] * 0.01 + 1e-12


def test_full_mp3_with_its_compliance_enters_a_20_m_circle_at_10_mps():
    """Regression: the compliant full mp3 from straight trim onto a 20 m circle at 10 m/s.

    Frame twist, rider lean and engine spin on; stepped as the simulator node does (1 ms
    RK4, command held 10 ms). The first-call roll-reference step used to saturate the
    steering torque, excite the lightly damped steering-head (frame-twist) wobble and pass
    the steering lock at 0.47 s.
    """
    model = Model(load_vehicle('mp3'), 'compliant', compiled=False)
    assert {'frame_twist', 'rider_lean'} <= set(model.state_names) and model.nu == 3
    stepper = straight_stepper(model, 10.0, 1e-3, chunk=10)
    drv = VirtualDriver(model, speed=10.0, radius=20.0)
    peak_steer = 0.0
    while stepper.t < 6.0 - 1e-9:
        pose, x, _z = stepper.parts()
        tau, force = drv.command(stepper.t, pose, x)
        assert stepper.set_input(0, tau) and stepper.set_input(1, force)
        stepper.advance()
        assert not stepper.stopped, (stepper.status, stepper.reason)
        peak_steer = max(peak_steer, abs(stepper.value('delta')))
    pose, x, _z = stepper.parts()
    assert peak_steer < 0.5, peak_steer        # a 20 m turn needs ~0.08 rad
    assert abs(math.hypot(pose[0], pose[1] - 20.0) - 20.0) < 2.0      # back near the circle
