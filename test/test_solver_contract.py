# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""One solver contract: RK4 and Radau run through the same stop rules, options and output.

The reference for the agreement is the pair itself: two integrators that share no code (RK4 at
1 ms, error O(dt^4); scipy's Radau IIA at rtol 1e-8) must give the same run of the same model
from the same perturbed trim under constant inputs.
"""

import csv
import io
import re
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO
from mp3_sim.errors import InputError
from mp3_sim.integrators import Layout
from mp3_sim.model import Model
from mp3_sim.simulate import initial_state, simulate
from mp3_sim.trim import straight
from mp3_sim.vehicle_params import load_vehicle

METHODS = ('rk4', 'radau')


@pytest.fixture(scope='module')
def scooter():
    """Return the simplified scooter (rigid contacts: the load Newton runs) and its trim."""
    model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    return model, straight(model, 10.0)


def _kick(model, trim):
    dx = np.zeros(model.nx)
    dx[model.index('phi_dot')] = 0.05
    return trim.x + dx


@pytest.mark.parametrize('vehicle, variant', [('scooter_2w', 'simplified'), ('mp3', 'full')])
def test_rk4_and_radau_give_the_same_run(vehicle, variant):
    model = Model(load_vehicle(vehicle), variant, compiled=False)
    trim = straight(model, 10.0)
    runs = {m: simulate(model, 0.3, x0=_kick(model, trim), inputs=tuple(trim.u), method=m,
                        record_every=10) for m in METHODS}
    rk4, radau = runs['rk4'], runs['radau']
    assert rk4.ok() and radau.ok() and np.array_equal(rk4.t, radau.t)
    lay = Layout(model)
    moved = np.max(np.abs(rk4.states[:, lay.npose:lay.npose + model.nx] - trim.x), axis=0)
    diff = np.max(np.abs(rk4.states - radau.states)[:, lay.npose:lay.npose + model.nx],
                  axis=0)
    # 1e-5 of the motion each state makes (the lateral ones move by ~1e-2 rad, rad/s)
    assert np.all(diff <= 1e-5 * moved + 1e-9), dict(zip(model.state_names, diff))


@pytest.mark.parametrize('method', METHODS)
def test_past_the_steering_lock_every_method_stops_with_the_same_message(scooter, method):
    model, trim = scooter
    res = simulate(model, 1.0, x0=trim.x, inputs=(20.0, trim.u[1]), max_steer=0.15,
                   method=method)
    assert res.status == 'diverged'
    assert re.fullmatch(r'\|steer\| 0\.15\d rad > 0\.15 rad \(past the steering lock\) at '
                        r't = 0\.\d{4} s', res.reason), res.reason
    assert np.all(np.isfinite(res.states)) and abs(res.column('delta')[-1]) > 0.15
    other = simulate(model, 1.0, x0=trim.x, inputs=(20.0, trim.u[1]), max_steer=0.15,
                     method='rk4')
    assert res.reason == other.reason and res.t_stop == other.t_stop


@pytest.mark.parametrize('method', METHODS)
def test_record_every_and_a_terminal_event_hold_for_every_method(scooter, method):
    model, trim = scooter

    def clock(t, state):
        return t - 0.0235
    res = simulate(model, 0.05, x0=trim.x, inputs=tuple(trim.u), method=method,
                   record_every=10, events=[clock])
    # the event is linear in t: its crossing is found exactly between the steps 23 and 24
    assert res.status == 'event' and res.reason == 'event clock at t = 0.0235 s'
    assert res.t_events[0] == pytest.approx([0.0235], abs=1e-12)
    assert res.t.tolist() == pytest.approx([0.0, 0.01, 0.02, 0.024], abs=1e-12)


def test_a_non_terminal_event_records_and_goes_on(scooter):
    model, trim = scooter

    def two_metres(t, state):
        return state[0] - 2.0          # x (m): at 10 m/s, passed near t = 0.2 s
    two_metres.terminal = False
    res = simulate(model, 0.3, x0=trim.x, inputs=tuple(trim.u), events=[two_metres])
    assert res.ok() and len(res.t_events[0]) == 1
    t = res.t_events[0][0]
    k = int(np.searchsorted(res.t, t))
    x = res.column('x')
    assert x[k - 1] < 2.0 <= x[k]
    # linear between the two steps: exact for the straight run at constant speed
    assert t == pytest.approx(res.t[k - 1] + (2.0 - x[k - 1]) / (x[k] - x[k - 1]) * 1e-3,
                              abs=1e-12)
    assert t == pytest.approx(2.0 / 10.0, rel=1e-6)


def test_x0_is_the_model_state_and_state0_the_augmented_one(scooter):
    model, trim = scooter
    with pytest.raises(InputError, match='x0: .* state0'):
        simulate(model, 0.01, x0=initial_state(model, 10.0, trim.x))
    with pytest.raises(InputError, match='state0: 3 values'):
        simulate(model, 0.01, state0=[0.0, 0.0, 0.0])
    with pytest.raises(InputError, match='not both'):
        simulate(model, 0.01, x0=trim.x, state0=initial_state(model, 10.0, trim.x))
    a = simulate(model, 0.02, x0=trim.x, inputs=tuple(trim.u))
    b = simulate(model, 0.02, state0=initial_state(model, 10.0, trim.x), inputs=tuple(trim.u))
    assert np.array_equal(a.states, b.states)


def test_the_options_are_keywords(scooter):
    model, _trim = scooter
    with pytest.raises(TypeError):
        simulate(model, 0.01, 10.0)


def test_cli_radau_writes_every_tenth_sample():
    res = subprocess.run([sys.executable, '-m', 'mp3_analysis', 'simulate', 'scooter_2w',
                          '--model', 'simplified', '--duration', '0.05', '--method', 'radau',
                          '--every', '10', '--no-compile'],
                         capture_output=True, text=True, cwd=REPO, timeout=600)
    assert res.returncode == 0, res.stderr
    rows = list(csv.DictReader(io.StringIO(res.stdout)))
    assert [float(r['t']) for r in rows] == pytest.approx([0.0, 0.01, 0.02, 0.03, 0.04, 0.05])
