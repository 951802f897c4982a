# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Calibration (issue 19): margins, their exact gradients, bad input.

The gradient of a margin through the exact eigenvalue sensitivities and the data map is
checked against a central difference of the margin itself (sweeps redone at u +- h).
"""

import csv
import math
import subprocess
import sys

import numpy as np
import pytest

from mp3_analysis.calibration.margins import MARGINS, margin_partials
from mp3_analysis.calibration.problem import Problem


def test_margin_partials_of_a_minimum():
    v = np.array([20.0, 30.0, 40.0])
    s = {('mp3', 'wobble'): np.array([1 + 60j, 1 + 55j, 1 + 70j]),
         ('scooter_2w', 'wobble'): np.array([1 + 50j, 1 + 52j, 1 + 50j])}
    fn = MARGINS['C4'][0][1]
    value, parts = margin_partials(fn, v, s, list(s))
    assert value == pytest.approx(3 / (2 * math.pi))
    d_re, d_im = parts[('mp3', 'wobble')]
    assert d_im == pytest.approx([0, 1 / (2 * math.pi), 0], abs=1e-6)
    assert d_re == pytest.approx([0, 0, 0], abs=1e-9)


def test_margin_gradient_matches_a_difference_of_the_margin():
    problem = Problem(['C2', 'C4'], ['rear_wheel.tyre.lateral.pKy1', 'steering.trail'])
    values, grads = problem.evaluate(problem.u0)
    h = 1e-3
    for j in range(len(problem.params)):
        moved = []
        for s in (1, -1):
            u = problem.u0.copy()
            u[j] += s * h
            moved.append(problem.evaluate(u)[0])
        for name in ('C2.unstable_at_50', 'C2.stable_at_30'):
            fd = (moved[0][name] - moved[1][name]) / (2 * h)
            assert grads[name][j] == pytest.approx(fd, rel=1e-4, abs=1e-7), (name, j)


@pytest.mark.parametrize('argv,text', [
    (['--claims', 'C2,C10'], "unknown claim 'C10'"),
    (['--claims', 'C2', '--parameters', 'no.such.key'], "unknown parameter 'no.such.key'"),
    (['--vehicles', 'mp3,sport_2004', '--claims', 'C2'], 'the pair mp3,scooter_2w'),
])
def test_bad_input_is_one_line_and_exit_2(argv, text, tmp_path):
    res = subprocess.run([sys.executable, '-W', 'ignore::UserWarning', '-m', 'mp3_analysis',
                          'calibrate', *argv, '--out', str(tmp_path / 'c')],
                         capture_output=True, text=True)
    assert res.returncode == 2
    assert len(res.stderr.strip().splitlines()) == 1 and text in res.stderr


def test_binding_bounds_and_free_directions():
    """A margin blocked by two bounds; one with a free direction left is not 'infeasible'."""
    from types import SimpleNamespace

    from mp3_analysis.calibration.solve import binding
    params = [SimpleNamespace(name=n) for n in ('a', 'b', 'c')]
    problem = SimpleNamespace(params=params)
    result = {'u': np.array([1.0, 0.0, 0.5]),
              'margins': {'C2.unstable_at_50': -0.3, 'C4': -0.1},
              'gradients': {'C2.unstable_at_50': np.array([3.0, -4.0, 0.0]),
                            'C4': np.array([1.0, 0.0, 2.0])}}
    out = binding(problem, result)
    blocked = out['C2.unstable_at_50']
    assert [b[:2] for b in blocked['bounds']] == [('b', 'low'), ('a', 'high')]
    assert not blocked['free']
    assert blocked['past_bounds'] == pytest.approx(0.3 / 5.0)
    assert out['C4']['free'] and out['C4']['past_bounds'] is None


def test_c2_held_only_by_naming_is_not_feasible():
    """The study's C2 on a real root named weave (0 Hz) is reported as not met."""
    from mp3_analysis.cli.calibrate import _feasible
    result = {'message': 'Optimization terminated successfully'}
    text = _feasible('C2', ['C2'], True, {}, result, crossing=(44.65, 0.0))
    assert text.startswith('no: the study check holds only by naming')
    assert _feasible('C2', ['C2'], True, {}, result, crossing=(41.0, 2.6)) == 'yes'


def test_an_empty_range_is_one_line_and_exit_2(tmp_path, capsys, monkeypatch):
    """A ranged key whose file range is empty (low = high) is refused before any sweep."""
    from collections import namedtuple

    from mp3_analysis.cli.parser import main
    from mp3_sim.vehicle_params import Vehicle
    pr = namedtuple('ParameterRange', 'key nominal low high unit source')
    monkeypatch.setattr(Vehicle, 'parameter_ranges', lambda v: [
        pr('steering.trail', 0.09, 0.09, 0.09, 'm', 'test')], raising=False)
    out = tmp_path / 'c'
    assert main(['calibrate', '--claims', 'C2', '--out', str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert 'steering.trail: empty range' in err and '\n' not in err, err
    assert not out.exists()


def _file_study(paths):
    """Return the study's sample evaluator on written vehicle files (by name: mp3, scooter_2w)."""
    from mp3_analysis.robustness import metrics

    return metrics._SampleStudy({n: {} for n in paths}, 'simplified', metrics.Grid(), False,
                                files=paths)


def test_calibrated_files_meet_the_claims_they_report(tmp_path):
    """Calibrated files alone, loaded afresh, meet the claim calibrate reports.

    Calibrate C4 (one variable): the study's own check holds on the written files and the
    calibration margin recomputed from them equals the reported one (the files load to the
    calibrated numbers to 1e-12; the sweeps agree to the trim tolerance).
    """
    import json

    from mp3_analysis.calibration.problem import GRID
    from mp3_analysis.cli.parser import main
    from mp3_analysis.modes.sweep import EigenSweep
    from mp3_analysis.robustness import metrics
    out = tmp_path / 'cal'
    assert main(['calibrate', '--claims', 'C4', '--parameters', 'mp3:four_link.tube_offset',
                 '--each', '--out', str(out)]) == 0
    report = json.loads((out / 'calibration.json').read_text())
    (row,) = report['claims']
    assert row['feasible'] == 'yes' and row['study'] == 'holds'
    with open(out / 'feasibility.csv', newline='') as fh:
        (alone,) = list(csv.DictReader(fh))          # the claim calibrated by itself
    assert (alone['claim'], alone['feasible'], alone['study']) == ('C4', 'yes', 'holds')
    assert float(alone['distance']) == pytest.approx(report['distance'], abs=1e-3)
    assert '## Each claim alone' in (out / 'report.md').read_text()
    assert report['changed'] == 1 and report['margins']['C4'] >= 0.05 - 1e-6
    st = _file_study(report['files'])
    found = metrics._claims(st, 'simplified')
    assert found['holds_C4'] is True and found['value_C4'] > 0
    # the margin calibrate reports, from the files' own sweeps on the calibration grid
    series = {}
    for model, over in (('mp3', None), ('mp3_2x', ['steering_damping=2x']),
                        ('scooter_2w', None)):
        sweep = EigenSweep(st.model(model.split('_2x')[0], 'simplified', over), GRID)
        for mode in ('weave', 'wobble'):
            series[(model, mode)] = sweep.mode_series(mode)
    name, fn, _unit, _buffer = MARGINS['C4'][0]
    assert fn(np.array(GRID), series) == pytest.approx(report['margins'][name], abs=1e-6)


def test_the_shipped_calibrated_pair_meets_every_conclusion(tmp_path, monkeypatch):
    """config/vehicles/calibrated/: the study's own checks find C1-C9 holding on that pair.

    Loaded from another working directory, so the tyre files are found beside the vehicle
    files (paths relative to them), as the pair's README promises.
    """
    from mp3_analysis.cli.calibration_page import CALIBRATED
    from mp3_analysis.robustness import metrics

    monkeypatch.chdir(tmp_path)
    found = metrics.evaluate({name: {} for name in CALIBRATED}, files=CALIBRATED)
    held = {cid: found[f'holds_{cid}'] for cid, _claim, _number in metrics.CLAIMS}
    assert held == {f'C{k}': True for k in range(1, 10)}, held
    assert 40.0 < found['value_C2'] < 50.0           # the weave's destabilising speed, m/s


def test_the_study_page_tells_bound_claims_from_ones_a_quick_run_did_not_reach():
    """A claim missed with free directions is 'not reached', only a bound one 'cannot'."""
    from mp3_analysis.cli.calibration_page import quick_text

    claims = [{'claim': 'C1', 'study': 'holds', 'feasible': 'yes'},
              {'claim': 'C2', 'study': 'does not hold', 'feasible': 'no: the bounds bind'},
              {'claim': 'C4', 'study': 'does not hold',
               'feasible': 'not shown: the optimiser stopped (Iteration limit) with free '
                           'directions'},
              {'claim': 'C9', 'study': 'does not hold', 'feasible': 'not constrained'}]
    text = quick_text({'claims': claims, 'changed': 3, 'variables': 8, 'distance': 0.5})
    assert 'meets C1.' in text
    assert 'the bounds bind): C2.' in text
    assert 'not shown infeasible): C4.' in text
    assert 'Not constrained, and not holding: C9.' in text
