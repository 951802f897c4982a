# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The robustness study: the Dask-free parts alone, then the same study on three clusters.

Sampling, store, summary and Sobol without a cluster; then one 4-sample study on a 2-worker
LocalCluster, on a scheduler with 2 workers started by hand (interrupted and resumed, and with
one worker killed mid-run): every run gives the same rows.

Cheap on purpose: 2 parameters, 4 Sobol rows (N = 1), a 6-speed straight grid and 3-speed turns.
Only loopback addresses are used.
"""

import csv
import math
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections import namedtuple

import numpy as np
import pytest

from mp3_analysis.cli.parser import main
from mp3_analysis.robustness import metrics, sampling, space, summary
from mp3_analysis.robustness.evaluate import Task, run_sample
from mp3_analysis.robustness.store import ResultStore
from mp3_sim.errors import InputError
from mp3_sim.vehicle_params import Vehicle

PR = namedtuple('ParameterRange', 'key nominal low high unit source')
PARAMS = 'rider.mass,steering.damping'
ARGS = ['robustness', '--vehicles', 'mp3,scooter_2w', '--samples', '4', '--seed', '3',
        '--parameters', PARAMS, '--speeds', '4:44:8', '--turn-points', '3',
        '--dashboard', ':0', '--no-progress']
ROWS = 4


def _standin_ranges(vehicle):
    """Test stand-in for Vehicle.parameter_ranges (the vehicle files' ranges)."""
    d = vehicle.get('steering.damping')
    return [PR('rider.mass', 75.0, 60.0, 95.0, 'kg', 'test stand-in'),
            PR('steering.damping', d, 0.5 * d, 2.0 * d, 'N m s/rad', 'test stand-in')]


@pytest.fixture(scope='module')
def ranges():
    """Vehicle ranges: the files' own once they exist, else the stand-in."""
    with pytest.MonkeyPatch.context() as mp:
        if not hasattr(Vehicle, 'parameter_ranges'):
            mp.setattr(Vehicle, 'parameter_ranges', _standin_ranges, raising=False)
        yield


def _rows(out_dir):
    """Rows of samples.csv (text fields) sorted by sample."""
    with open(os.path.join(out_dir, 'samples.csv'), newline='') as fh:
        rows = list(csv.DictReader(fh))
    return sorted(rows, key=lambda r: int(r['sample']))


def _run(*extra):
    return main(ARGS + list(extra))


@pytest.fixture(scope='module')
def reference(ranges, tmp_path_factory):
    """Run the study on a 2-worker LocalCluster; return its folder."""
    out = str(tmp_path_factory.mktemp('rob') / 'local')
    assert _run('--workers', '2', '--out', out) == 0
    return out


# ---- without a cluster ------------------------------------------------------------------

class _FakeVehicle:
    def __init__(self, name, rows):
        self.name = name
        self._rows = rows

    def parameter_ranges(self):
        return self._rows


def test_space_shares_equal_keys_and_names_the_others():
    a = _FakeVehicle('mp3', [PR('rider.mass', 75, 60, 95, 'kg', ''),
                             PR('steering.damping', 1, 0.5, 2, 'N m s/rad', ''),
                             PR('track', 0.42, 0.4, 0.44, 'm', '')])
    b = _FakeVehicle('scooter_2w', [PR('rider.mass', 75, 60, 95, 'kg', ''),
                                    PR('steering.damping', 1.2, 0.5, 2, 'N m s/rad', '')])
    params = space.build_space([a, b])
    names = [p.name for p in params]
    assert names == ['rider.mass', 'mp3:steering.damping', 'mp3:track',
                     'scooter_2w:steering.damping']
    assert params[0].targets == (('mp3', 'rider.mass'), ('scooter_2w', 'rider.mass'))
    # a bare key selects every column of that key; a column name selects one
    assert [p.name for p in space.build_space([a, b], ['steering.damping'])] == \
        ['mp3:steering.damping', 'scooter_2w:steering.damping']
    ov = space.overrides(params[:2], [80.0, 1.5], ['mp3', 'scooter_2w'])
    assert ov == {'mp3': {'rider.mass': 80.0, 'steering.damping': 1.5},
                  'scooter_2w': {'rider.mass': 80.0}}


def test_inertia_tensor_components_are_one_scale_column():
    # a thin wheel sits on the triangle inequality (iyy = ixx + izz): its components drawn one by
    # one would give a non-physical tensor in about half the samples
    a = _FakeVehicle('mp3', [PR('front_wheel.ixx', 0.1, 0.08, 0.13, 'kg m^2', ''),
                             PR('front_wheel.iyy', 0.2, 0.15, 0.22, 'kg m^2', ''),
                             PR('main_body.inertia.ixz', -1.0, -1.5, -0.8, 'kg m^2', ''),
                             PR('track', 0.42, 0.4, 0.44, 'm', '')])
    params = space.build_space([a])
    assert [p.name for p in params] == ['front_wheel.inertia_scale', 'main_body.inertia_scale',
                                        'track']
    wheel, body = params[0], params[1]
    # the largest factor range keeping every component inside its own range
    assert (wheel.low, wheel.high) == pytest.approx((0.8, 1.1))
    assert (body.low, body.high) == pytest.approx((0.8, 1.5))
    ov = space.overrides(params, [1.05, 1.2, 0.41], ['mp3'])
    assert ov == {'mp3': pytest.approx({'front_wheel.ixx': 0.105, 'front_wheel.iyy': 0.21,
                                        'main_body.inertia.ixz': -1.2, 'track': 0.41})}
    # the scale column is selected by its name
    assert [p.name for p in space.build_space([a], ['front_wheel.inertia_scale'])] == \
        ['front_wheel.inertia_scale']


def test_space_refuses_unknown_and_empty():
    a = _FakeVehicle('mp3', [PR('rider.mass', 75, 60, 95, 'kg', '')])
    with pytest.raises(InputError, match="unknown parameter 'nope'"):
        space.build_space([a], ['nope'])
    empty = _FakeVehicle('mp3', [PR('rider.mass', 75, 80, 80, 'kg', '')])
    with pytest.raises(InputError, match='empty range'):
        space.build_space([empty])


@pytest.mark.parametrize('method', sampling.METHODS)
def test_samples_are_reproducible_and_in_range(method):
    a = _FakeVehicle('mp3', [PR('x', 1, 0, 2, '', ''), PR('y', 5, 4, 9, '', '')])
    params = space.build_space([a])
    m1 = sampling.sample_matrix(method, params, 16, seed=7)
    m2 = sampling.sample_matrix(method, params, 16, seed=7)
    assert np.array_equal(m1, m2)
    assert not np.array_equal(m1, sampling.sample_matrix(method, params, 16, seed=8))
    assert m1.shape == (16, 2)
    assert np.all((m1 >= [0, 4]) & (m1 <= [2, 9]))
    if method == 'sobol':   # Saltelli: N (D + 2) rows, rounded up
        assert sampling.rows_for('sobol', 17, 2) == 20


def test_store_round_trips_floats_and_drops_a_torn_line(tmp_path):
    cols = ['sample', 'x', 'status', 'error', 'v_a', 'holds_b']
    st = ResultStore(str(tmp_path), cols)
    rows = [{'sample': 0, 'x': 0.1 + 0.2, 'status': 'ok', 'error': '', 'v_a': None,
             'holds_b': True},
            {'sample': 1, 'x': 1e-300, 'status': 'failed', 'error': 'E: a, "b"',
             'v_a': None, 'holds_b': None}]
    for r in rows:
        st.append(r)
    st.close()
    with open(st.path, 'a') as fh:
        fh.write('2,0.5,o')                     # a kill in the middle of a line
    again = ResultStore(str(tmp_path), cols).load()
    assert again == {0: rows[0], 1: rows[1]}
    with open(st.path) as fh:
        assert fh.read().endswith('\n')         # the torn tail is gone before appending


def test_conclusion_share_has_the_wilson_interval():
    cid = metrics.CLAIMS[0][0]
    rows = [{'sample': i, 'status': 'ok', f'holds_{cid}': i < 3, f'value_{cid}': float(i)}
            for i in range(10)]
    rows.append({'sample': 10, 'status': 'failed'})
    s = summary.conclusion_summary(rows)[0]
    assert s['claim'] == cid and s['not_evaluable'] == 0
    n, p, z = 10, 0.3, 1.959963984540054        # Wilson (1927) score interval, closed form
    mid = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    assert (s['samples'], s['holds'], s['share']) == (10, 3, 0.3)
    assert s['ci95_low'] == pytest.approx(mid - half, abs=1e-9)
    assert s['ci95_high'] == pytest.approx(mid + half, abs=1e-9)
    assert s['value_median'] == 4.5


def test_sobol_indices_of_a_linear_function():
    """Check y = 2 x1 + x2 on the unit square: S1 = ST = 4/5 and 1/5 (variance shares)."""
    a = _FakeVehicle('mp3', [PR('x1', 0.5, 0, 1, '', ''), PR('x2', 0.5, 0, 1, '', '')])
    params = space.build_space([a])
    m = sampling.sample_matrix('sobol', params, 512 * 4, seed=1)
    rows = [{'sample': i, 'status': 'ok', 'v_y': 2 * x1 + x2, 'v_none': None}
            for i, (x1, x2) in enumerate(m)]
    table, skipped = summary.sobol_indices(rows, params, ['v_y', 'v_none'])
    assert skipped == {'v_none': 'absent in 2048 of 2048 samples'}
    got = {r['parameter']: r for r in table}
    for name, share in (('x1', 0.8), ('x2', 0.2)):
        assert got[name]['S1'] == pytest.approx(share, abs=0.03)
        assert got[name]['ST'] == pytest.approx(share, abs=0.03)
        assert 0 < got[name]['S1_conf'] < 0.2      # bootstrap interval at N = 512
    again, _ = summary.sobol_indices(rows, params, ['v_y'])
    assert again == table                              # the seeded bootstrap repeats


def test_a_failing_sample_is_a_row_with_its_reason():
    task = Task(5, ('rider.mass',), (-5.0,), {'mp3': {'rider.mass': -5.0}})
    row = run_sample(task)
    assert row['sample'] == 5 and row['status'] == 'failed'
    assert 'rider.mass' in row['error']
    assert all(row[c] is None for c in metrics.critical_columns(['mp3']))


# ---- on a cluster -------------------------------------------------------------------------

def test_local_cluster_writes_every_output(reference):
    rows = _rows(reference)
    assert [int(r['sample']) for r in rows] == list(range(ROWS))
    assert all(r['status'] == 'ok' for r in rows), [r['error'] for r in rows]
    with open(os.path.join(reference, 'summary.csv'), newline='') as fh:
        shares = list(csv.DictReader(fh))
    assert [s['claim'] for s in shares] == [c[0] for c in metrics.CLAIMS]
    for s in shares:
        assert int(s['samples']) + int(s['not_evaluable']) == ROWS
        if int(s['samples']):
            assert 0 <= float(s['ci95_low']) <= float(s['share']) <= float(s['ci95_high']) <= 1
    with open(os.path.join(reference, 'sobol.csv'), newline='') as fh:
        sob = list(csv.DictReader(fh))
    assert sob and set(sob[0]) >= {'output', 'parameter', 'S1', 'S1_conf', 'ST', 'ST_conf'}
    per_output = {}
    for r in sob:
        per_output.setdefault(r['output'], set()).add(r['parameter'])
    assert all(v == set(PARAMS.split(',')) for v in per_output.values())
    import pyarrow.parquet as pq
    table = pq.read_table(os.path.join(reference, 'samples.parquet')).to_pylist()
    assert [r['sample'] for r in table] == list(range(ROWS))
    assert [repr(r['rider.mass']) for r in table] == [r['rider.mass'] for r in rows]
    with open(os.path.join(reference, 'report.html')) as fh:
        html = fh.read()
    assert '<table>' in html and 'critical_mp3.png' in html and 'scatter_scooter_2w.png' in html
    for png in ('critical_mp3.png', 'critical_scooter_2w.png', 'sobol_critical.png'):
        assert os.path.getsize(os.path.join(reference, png)) > 1000


def _free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


@pytest.fixture(scope='module')
def scheduler(tmp_path_factory):
    """`dask scheduler` and two `dask worker` processes on 127.0.0.1: (address, workers)."""
    from distributed import Client
    dask = os.path.join(os.path.dirname(sys.executable), 'dask')
    addr = f'tcp://127.0.0.1:{_free_port()}'
    # the nanny of a LocalCluster sets these; bare workers get them here
    env = dict(os.environ, OMP_NUM_THREADS='1', OPENBLAS_NUM_THREADS='1', MKL_NUM_THREADS='1')
    log = open(tmp_path_factory.mktemp('dasklog') / 'dask.log', 'w')
    procs = [subprocess.Popen([dask, 'scheduler', '--host', '127.0.0.1', '--port',
                               addr.rsplit(':', 1)[1], '--no-dashboard'],
                              env=env, stdout=log, stderr=log)]
    try:
        for i in range(2):
            procs.append(subprocess.Popen(
                [dask, 'worker', addr, '--nworkers', '1', '--nthreads', '1', '--no-nanny',
                 '--host', '127.0.0.1', '--no-dashboard', '--name', f'w{i}'],
                env=env, stdout=log, stderr=log))
        with Client(addr, timeout=30) as client:
            client.wait_for_workers(2, timeout=60)
        yield addr, procs[1:]
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        log.close()


def test_scheduler_and_two_workers_match_the_local_cluster(reference, scheduler, tmp_path):
    out = str(tmp_path / 'sched')
    assert _run('--scheduler', scheduler[0], '--out', out) == 0
    assert _rows(out) == _rows(reference)


def _when_rows(out, n, action, limit=300.0):
    """Call ``action(rows seen)`` from a thread once samples.csv holds ``n`` rows."""
    path = os.path.join(out, 'samples.csv')
    seen = []

    def watch():
        end = time.monotonic() + limit
        while time.monotonic() < end:
            if os.path.exists(path):
                with open(path) as fh:
                    count = fh.read().count('\n') - 1
                if count >= n:
                    seen.append(count)
                    action()
                    return
            time.sleep(0.05)
    t = threading.Thread(target=watch, daemon=True)
    t.start()
    return t, seen


def test_resume_after_an_interruption_gives_the_same_rows(reference, scheduler, tmp_path, capsys):
    out = str(tmp_path / 'resumed')
    watcher, seen = _when_rows(out, 1, lambda: os.kill(os.getpid(), signal.SIGTERM))
    assert _run('--scheduler', scheduler[0], '--out', out) == 130
    watcher.join(5)
    done = len(_rows(out))
    assert seen and 0 < done < ROWS, f'interrupted with {done} rows done'
    capsys.readouterr()
    assert _run('--scheduler', scheduler[0], '--resume', '--out', out) == 0
    assert f'{done} already done' in capsys.readouterr().err
    assert _rows(out) == _rows(reference)


def test_screening_ranks_the_parameter_that_matters(scheduler):
    from distributed import Client
    from mp3_analysis.robustness.small import screen
    a = _FakeVehicle('mp3', [PR('rider.mass', 75, 60, 95, 'kg', ''),
                             PR('aero.cd_area', 0.55, 0.54, 0.56, 'm^2', '')])
    params = space.build_space([a])
    grid = metrics.Grid((4.0, 12.0, 20.0, 28.0, 36.0, 44.0), 3)
    with Client(scheduler[0], timeout=30) as client:
        ranked = screen(client, params, vehicles=('mp3',), trajectories=2, grid=grid)
    # the rider's 35 kg move the weave speeds; 2 % of the drag area barely does
    assert [name for name, _score in ranked] == ['rider.mass', 'aero.cd_area']
    assert ranked[0][1] > 5 * ranked[1][1]


# last of the scheduler's tests: it leaves one worker
def test_a_killed_worker_loses_no_sample(reference, scheduler, tmp_path):
    out = str(tmp_path / 'killed')
    victim = scheduler[1][0]
    watcher, seen = _when_rows(out, 1, lambda: victim.send_signal(signal.SIGKILL))
    assert _run('--scheduler', scheduler[0], '--out', out) == 0
    watcher.join(5)
    assert seen and seen[0] < ROWS, 'the worker was not killed mid-run'
    assert victim.wait(10) == -signal.SIGKILL
    assert _rows(out) == _rows(reference)


# ---- bad input ----------------------------------------------------------------------------

@pytest.mark.parametrize('extra, message', [
    (['--parameters', 'rider.mass,no.such.key'], "unknown parameter 'no.such.key'"),
    (['--samples', '0'], '--samples 0'),
    (['--scheduler', 'tcp://127.0.0.1:{port}', '--connect-timeout', '2'], 'unreachable'),
    (['--scheduler', '127.0.0.1'], 'tcp://HOST:PORT'),
    (['--vehicles', 'mp3,nonexistent_vehicle'], 'nonexistent_vehicle'),
])
def test_bad_input_is_one_line_exit_2_and_no_folder(ranges, tmp_path, capsys, extra, message):
    out = str(tmp_path / 'bad')
    extra = [e.format(port=_free_port()) for e in extra]
    assert main(ARGS + extra + ['--out', out]) == 2   # a later option wins
    err = capsys.readouterr().err.strip()
    assert message in err and '\n' not in err, err
    assert not os.path.exists(out)


def test_an_empty_range_is_refused(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(Vehicle, 'parameter_ranges', lambda v: [
        PR('rider.mass', 75.0, 80.0, 80.0, 'kg', 'test')], raising=False)
    out = str(tmp_path / 'bad')
    assert main(['robustness', '--samples', '4', '--out', out]) == 2
    err = capsys.readouterr().err.strip()
    assert 'rider.mass: empty range' in err and '\n' not in err
    assert not os.path.exists(out)


def test_workers_and_scheduler_exclude_each_other(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(ARGS + ['--workers', '2', '--scheduler', 'tcp://127.0.0.1:1', '--out',
                     str(tmp_path / 'x')])
    assert exc.value.code == 2
    assert 'not allowed with argument' in capsys.readouterr().err


def test_a_used_folder_needs_resume(reference, capsys):
    before = sorted(os.listdir(reference))
    assert _run('--workers', '1', '--out', reference) == 2
    assert '--resume' in capsys.readouterr().err
    assert sorted(os.listdir(reference)) == before


def test_full_space_groups_and_incomplete_blocks():
    """Families as Sobol groups (y = 2 x1 + x2 + 0 z: groups a, b), a failed block dropped."""
    a = _FakeVehicle('mp3', [PR('a.x1', 0.5, 0, 1, '', ''), PR('a.x2', 0.5, 0, 1, '', ''),
                             PR('b.z', 0.5, 0, 1, '', '')])
    params = space.build_space([a])
    assert [space.family(p) for p in params] == ['a', 'a', 'b']
    assert sampling.use_groups('auto', 'sobol', 1000, params * 10)
    assert not sampling.use_groups('auto', 'sobol', 1000, params)
    assert not sampling.use_groups('auto', 'lhs', 10, params)
    m = sampling.sample_matrix('sobol', params, 512 * 4, seed=1, groups=True)
    assert m.shape == (512 * 4, 3)                     # N (G + 2), G = 2 families
    rows = [{'sample': i, 'status': 'ok', 'v_y': 2 * x1 + x2, 'a.x1': x1, 'a.x2': x2,
             'b.z': z} for i, (x1, x2, z) in enumerate(m)]
    rows[5]['status'] = 'failed'                       # drops the second block (rows 4-7)
    groups = [space.family(p) for p in params]
    table, skipped = summary.sobol_indices(rows, params, ['v_y'], groups=groups)
    assert skipped == {'v_y': '1 of 512 blocks dropped'}
    got = {r['parameter']: r for r in table}
    assert got['a']['ST'] == pytest.approx(1.0, abs=0.05)
    assert got['b']['ST'] == pytest.approx(0.0, abs=0.02)
    ranked = summary.deciding_parameters(rows, params, ['v_y'], top=2)
    assert [r['parameter'] for r in ranked] == ['a.x1', 'a.x2']


def test_every_verdict_has_its_number_and_they_agree(reference):
    """A sample's value_<id> exists wherever its verdict does and passes the same test.

    The numbers use the checks' nan-aware reductions (a mode absent at some speeds left C9's
    median NaN, so absent, in every sample before); value_C2_re50 is in every good sample.
    """
    tests = {'C1': lambda v: v < 0, 'C4': lambda v: v > 0, 'C6': lambda v: v < 0,
             'C7': lambda v: v < 0, 'C8': lambda v: v < 0.25, 'C9': lambda v: v >= 0.1}
    good = [r for r in _rows(reference) if r['status'] == 'ok']
    assert good
    for r in good:
        assert r['value_C2_re50'] != ''
        for cid, test in tests.items():
            if r[f'holds_{cid}'] != '':
                assert r[f'value_{cid}'] != '', (r['sample'], cid)
                assert test(float(r[f'value_{cid}'])) == (r[f'holds_{cid}'] == 'true'), \
                    (r['sample'], cid, r[f'value_{cid}'])
