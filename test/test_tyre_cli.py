# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""`mp3-stability tyre` on every shipped tyre file, and its bad-input behaviour."""

import csv
import io
import json
import os
import subprocess
import sys
from contextlib import redirect_stdout

import numpy as np
import pytest

from conftest import REPO
from mp3_analysis.cli.parser import main
from mp3_sim.tyre import list_tyres

FILES = list_tyres()


def _run(*argv):
    buf = io.StringIO()
    with redirect_stdout(buf):
        rc = main(['tyre', *argv])
    return rc, buf.getvalue()


def _table(*argv):
    rc, out = _run(*argv)
    assert rc == 0
    rows = list(csv.DictReader(io.StringIO(out)))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def test_shipped_files_exist():
    names = {os.path.basename(p) for p in FILES}
    for need in ('mp3_front_120_70_12.yaml', 'mp3_rear_130_70_12.yaml',
                 'sharp2004_front_120_70_ZR17.yaml', 'sharp2004_rear_180_55_ZR17.yaml'):
        assert need in names
    assert any(n.endswith('.tir') for n in names)


@pytest.mark.parametrize('path', FILES, ids=os.path.basename)
def test_every_shipped_file_through_the_cli(path):
    name = os.path.splitext(os.path.basename(path))[0]
    t = _table(name, '--alpha', '-0.6:0.6:0.005', '--gamma', '0', '--fz', '700,1100,1600')
    assert list(t) == ['fz', 'alpha', 'gamma', 'kappa', 'vx', 'fx', 'fy', 'mz', 'mx', 'my',
                       'sigma_alpha', 'sigma_kappa']
    for fz in (700.0, 1100.0, 1600.0):
        m = t['fz'] == fz
        peak = np.max(np.abs(t['fy'][m])) / fz
        assert 0.6 <= peak <= 2.0
        # ISO-W: positive slip angle -> negative side force
        small = m & (np.abs(t['alpha'] - 0.02) < 1e-9)
        assert t['fy'][small][0] < 0
    assert np.all((t['sigma_alpha'] >= 0.01) & (t['sigma_alpha'] <= 0.6))
    # camber thrust at +-0.4 rad: at least 0.1 Fz, to the lean side, antisymmetric
    c = _table(path, '--gamma', '-0.4,0.4', '--alpha', '0', '--vx', '0,20')
    for fz, g, fy in zip(c['fz'], c['gamma'], c['fy']):
        assert abs(fy) >= 0.1 * fz and np.sign(fy) == -np.sign(g)
    np.testing.assert_allclose(c['fy'][c['gamma'] > 0], -c['fy'][c['gamma'] < 0], rtol=1e-9)


def test_rows_are_all_combinations_and_json():
    t = _table('mp3_front_120_70_12', '--fz', '500:900:200', '--alpha', '0,0.1',
               '--gamma', '0.2', '--kappa', '-0.1,0,0.1', '--vx', '5')
    assert len(t['fz']) == 3 * 2 * 1 * 3 * 1
    assert list(t['fz'][:6]) == [500.0] * 6 and t['kappa'][1] == 0.0
    rc, out = _run('mp3_front_120_70_12', '--alpha', '0.05', '--format', 'json')
    doc = json.loads(out)
    assert rc == 0 and doc['rows'][0]['fy'] < 0 and doc['rows'][0]['fz'] == 700.0


def test_plots(tmp_path):
    rc, _ = _run('sharp2004_front_120_70_ZR17_mf61', '--plot', str(tmp_path))
    assert rc == 0
    names = sorted(os.listdir(tmp_path))
    assert len(names) == 4 and all(n.endswith('.png') for n in names)
    for n in names:
        assert (tmp_path / n).read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


def test_fit_tool_round_trip(tmp_path):
    out = tmp_path / 'fit.tir'
    rc, text = _run('mp3_rear_130_70_12', '--fit-tir', str(out))
    rep = json.loads(text)['fit_error']
    assert rc == 0 and rep['fy']['rms'] < 0.05 and rep['fx']['rms'] < 0.02
    t = _table(str(out), '--alpha', '0.05')
    assert t['fy'][0] < 0


BAD = [
    ('missing.tir', None, 'no such tyre file'),
    ('bad.tir', "[MODEL]\nFITTYP = 99\n[VERTICAL]\nFNOMIN = 1000\n", 'bad.tir:2'),
    ('bad2.tir', "[MODEL]\nFITTYP = 61\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n", 'missing key'),
    ('bad3.tir', "[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 1e3x\n", 'bad3.tir:4'),
    ('bad.yaml', "format: mp3_stability/mf-mc/1\ndimensions: {unloaded_radius: 0.3}\n",
     'crown_radius'),
]


@pytest.mark.parametrize('name,text,needle', BAD, ids=[b[0] for b in BAD])
def test_bad_input_one_line_exit_2(tmp_path, name, text, needle):
    path = tmp_path / name
    if text is not None:
        path.write_text(text)
    res = subprocess.run([sys.executable, '-m', 'mp3_analysis', 'tyre', str(path)],
                         capture_output=True, text=True, cwd=REPO)
    assert res.returncode == 2
    assert 'Traceback' not in res.stderr and len(res.stderr.strip().splitlines()) == 1
    assert needle in res.stderr


def test_bad_spec(capsys):
    for spec in ('1:0:0.1', 'a,b', '0:1', 'nan'):
        rc, _ = _run('mp3_front_120_70_12', '--alpha', spec)
        assert rc == 2
        assert '--alpha' in capsys.readouterr().err
