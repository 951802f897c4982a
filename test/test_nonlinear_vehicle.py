# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The vehicle side of the nonlinear tools: exact forms against finite differences, `hopf`.

The reference for the vehicle's forms is the reduced field F(y) = f(y, w(y)) itself, with the
algebraic variables (contact loads, drive force) solved by Newton at every evaluation, and
differentiated by central finite differences: nothing shared with the AD chain but f and h.
"""

import io
import math
from contextlib import redirect_stderr, redirect_stdout

import numpy as np
import pytest

from mp3_analysis.cli.parser import main
from mp3_analysis.nonlinear.vehicle import VehicleDAE, hopf_point
from mp3_sim.model import Model
from mp3_sim.trim import sweep
from mp3_sim.vehicle_params import load_vehicle

MP3_WOBBLE = 44.6385                          # EigenSweep crossing, simplified model (m/s)


@pytest.fixture(scope='module')
def mp3_hopf():
    model = Model(load_vehicle('mp3'), 'simplified', compiled=False)
    trim = sweep(model, [MP3_WOBBLE])[0]
    return model, hopf_point(model, trim, omega_guess=2 * math.pi * 7.76)


def _reduced_field(dae, y, w0, a):
    """F(y): Newton on h(y, w) = 0 for w (numerically), then f."""
    w = np.array(w0, float)
    for _ in range(30):
        _f, h = (np.array(v).ravel() for v in dae.phi(y, w, a, *dae.consts))
        jac = np.array(dae._blocks(y, w, a, *dae.consts)[3])
        step = np.linalg.solve(jac, -h)
        w = w + step
        if np.max(np.abs(step)) < 1e-13 * max(1.0, np.max(np.abs(w))):
            break
    return np.array(dae.phi(y, w, a, *dae.consts)[0]).ravel()


def test_vehicle_forms_match_finite_differences_of_the_reduced_field(mp3_hopf):
    _model, hp = mp3_hopf
    dae, at = hp.dae, hp.at
    rng = np.random.default_rng(3)
    # a direction of physical size: 1 mrad, 0.01 (m, rad)/s, 1 um of tyre deflection
    scale = np.array([1e-6 if 'slip' in n else 1e-2 if n.endswith('_dot') or n in ('v', 'r')
                      else 1e-3 for n in dae.state_names])
    u = rng.standard_normal(dae.n) * scale
    h = 0.1
    F = [_reduced_field(dae, hp.y0 + k * h * u, hp.w0, hp.a0) for k in (-2, -1, 0, 1, 2)]
    b_fd = (F[3] - 2 * F[2] + F[1]) / h ** 2
    c_fd = (F[4] - 2 * F[3] + 2 * F[1] - F[0]) / (2 * h ** 3)
    # measured: B within 2e-5 and C within 1.1e-3 of the largest entry; at this step the
    # third difference's rounding (loads solved to 1e-13, divided by h^3) and truncation meet
    assert np.max(np.abs(at.B(u, u) - b_fd)) < 1e-4 * np.abs(b_fd).max()
    assert np.max(np.abs(at.C(u, u, u) - c_fd)) < 3e-3 * np.abs(c_fd).max()
    a_fd = np.column_stack([(_reduced_field(dae, hp.y0 + 1e-3 * s * e, hp.w0, hp.a0)
                             - _reduced_field(dae, hp.y0 - 1e-3 * s * e, hp.w0, hp.a0))
                            / (2e-3 * s) for s, e in zip(scale, np.eye(dae.n))])
    assert np.max(np.abs(at.A - a_fd)) < 1e-5 * np.abs(a_fd).max()


def test_mp3_wobble_is_subcritical_and_its_pair_is_the_sweeps(mp3_hopf):
    _model, hp = mp3_hopf
    h = hp.hopf
    assert hp.speed == pytest.approx(MP3_WOBBLE, abs=2e-4)
    assert abs(h.re_lambda) < 1e-9
    assert h.omega / (2 * math.pi) == pytest.approx(7.7647, abs=1e-3)
    assert h.l1 > 0 and h.verdict == 'subcritical'
    assert h.dmu_da > 0 and h.cycle_side() == -1          # unstable cycles below 44.64 m/s


def test_l1_does_not_depend_on_the_trims_rounding(mp3_hopf):
    # the straight-running state is symmetrized before the forms (sign(slip) terms)
    model, hp = mp3_hopf
    trim = sweep(model, [MP3_WOBBLE + 1e-3])[0]
    other = hopf_point(model, trim, omega_guess=hp.hopf.omega / (2 * math.pi) * 2 * math.pi)
    assert other.hopf.l1 == pytest.approx(hp.hopf.l1, rel=1e-8)


def test_turning_dae_holds_the_steering_torque():
    model = Model(load_vehicle('mp3'), 'simplified', compiled=False)
    dae = VehicleDAE(model, steering_torque=2.5)
    assert dae.consts[1][0] == 2.5 and dae.n == model.nx - 1 and dae.m == model.nz + 1


def _cli(argv):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


def test_hopf_command_prints_the_wobble_row():
    code, out, err = _cli(['hopf', 'mp3', '--speeds', '42:47:1', '--format', 'json'])
    assert code == 0, err
    import json
    rows = json.loads(out)
    assert [r['mode'] for r in rows] == ['wobble']
    row = rows[0]
    assert row['verdict'] == 'subcritical' and row['cycle_side'] == 'below'
    assert row['speed_mps'] == pytest.approx(MP3_WOBBLE, abs=2e-4)
    assert all(math.isfinite(v) for v in row.values() if isinstance(v, float))


@pytest.mark.parametrize('argv, words', [
    (['hopf', 'mp3', '--speeds', '1:5:1'], 'no complex pair'),
    (['hopf', 'mp3', '--speeds', '5'], 'at least two speeds'),
    (['limit-cycles', 'mp3', '--mode', 'capsize', '--out', 'x'], 'invalid choice'),
    (['limit-cycles', 'mp3', '--mode', 'wobble', '--speeds', '50:40', '--out', 'x'],
     'need 0 < a < b'),
    (['limit-cycles', 'mp3', '--mode', 'wobble', '--speeds', 'a:b', '--out', 'x'],
     "use 'a:b'"),
    (['limit-cycles', 'mp3', '--mode', 'wobble', '--speeds', '2:20', '--out', 'x'],
     'no wobble crossing'),
    (['hopf', 'mp3', '--speeds', '50:40:1'], "speed spec '50:40:1': need a <= b"),
    (['hopf', 'mp3', '--speeds', '1:inf:1'], "speed spec '1:inf:1': speeds must be finite"),
    (['hopf', 'mp3', '--speeds', 'nan,40'], 'finite'),
    (['limit-cycles', 'mp3', '--mode', 'weave', '--speeds', '40:47', '--out', 'x'],
     'no weave crossing'),
    (['limit-cycles', 'mp3', '--mode', 'wobble', '--drive', 'gas', '--out', 'x'],
     'invalid choice'),
    (['limit-cycles', 'mp3', '--mode', 'wobble', '--points', '2', '--out', 'x'],
     'between 3 and 1000'),
    (['limit-cycles', 'mp3', '--mode', 'wobble', '--speeds', '40:inf', '--out', 'x'],
     'need 0 < a < b'),
])
def test_bad_input_is_one_line_and_exit_2(argv, words, tmp_path):
    argv = [str(tmp_path / a) if a == 'x' else a for a in argv]
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(argv)
        except SystemExit as exc:                  # argparse's usage errors
            code = exc.code
    assert code == 2
    assert len(err.getvalue().strip().splitlines()) == 1 and words in err.getvalue()
    assert out.getvalue() == ''
    assert not any(tmp_path.iterdir())             # nothing written


def test_limit_cycles_command_writes_csv_json_figure(tmp_path, monkeypatch):
    monkeypatch.setenv('MP3_STABILITY_NO_COMPILE', '1')       # the VM: no compile in tests
    out = tmp_path / 'cycles'
    code, _out, err = _cli(['limit-cycles', 'mp3', '--mode', 'wobble', '--speeds', '40:47',
                            '--points', '4', '--out', str(out)])
    assert code == 0, err
    import csv
    import json
    with open(out / 'limit_cycles.csv') as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 4
    speeds = [float(r['speed_mps']) for r in rows]
    assert all(40 <= v < MP3_WOBBLE for v in speeds)          # subcritical: below
    assert all(r['stable'] == 'False' for r in rows)
    assert all(math.isfinite(float(r[k])) for r in rows for k in
               ('period_s', 'steer_amp_deg', 'roll_amp_deg', 'floquet_max_abs'))
    summary = json.loads((out / 'limit_cycles.json').read_text())
    assert summary['hopf'][0]['verdict'] == 'subcritical'
    assert (out / 'limit_cycles.png').stat().st_size > 5000
    assert (out / 'limit_cycles_folds.csv').read_text().startswith('vehicle,model,mode,')


def test_limit_cycles_command_at_a_throttle(tmp_path, monkeypatch):
    monkeypatch.setenv('MP3_STABILITY_NO_COMPILE', '1')
    out = tmp_path / 'cycles'
    code, _out, err = _cli(['limit-cycles', 'mp3', '--mode', 'wobble', '--drive', 'throttle',
                            '--speeds', '40:47', '--points', '4', '--out', str(out)])
    assert code == 0, err
    import csv
    import json
    with open(out / 'limit_cycles.csv') as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 4 and all(r['drive'] == 'throttle' for r in rows)
    # the throttle branch starts supercritical (it folds back later, at about 1 deg)
    assert all(r['stable'] == 'True' for r in rows)
    forces = [float(r['drive_force_mean_n']) for r in rows]
    assert all(704.0 < f < 705.0 for f in forces) and forces == sorted(forces)
    assert all(abs(float(r['speed_mps']) - MP3_WOBBLE) < 0.05 for r in rows)
    summary = json.loads((out / 'limit_cycles.json').read_text())
    assert summary['drive'] == 'throttle'
    assert summary['hopf'][0]['verdict'] == 'subcritical'
    assert summary['hopf'][0]['verdict_throttle'] == 'supercritical'
