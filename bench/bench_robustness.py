# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Robustness study on Dask: samples/s on 1 and 2 local workers, scaling, per-task overhead.

One sample = the study's metrics for mp3 and scooter_2w (critical speeds straight and at
R = 100 m and 13 m, the conclusion checks: 7 eigen sweeps) on the study's speed grid. The bare
time is :func:`run_sample` called in this process; the cluster times are the wall time of a
batch of samples on a warm LocalCluster (its start and each worker's first model build are
not counted). Bare, 1-worker and 2-worker batches alternate within each repeat, so a change of
the machine's load hits all three alike; each figure is the median over the repeats.
Overhead per task = cluster time per sample on 1 worker - bare time per sample; the Dask
round trip of an empty task is measured on its own too. On a shared 2-core machine the
2-worker figure is bounded by the other load: re-run on a quiet machine before judging the
scaling (the issue asks >= 1.6x).
"""

import statistics
import time

import numpy as np
from distributed import Client, LocalCluster

from bench.harness import report
from mp3_analysis.robustness.cluster import run_tasks
from mp3_analysis.robustness.evaluate import Task, run_sample

BATCH = 8
EMPTY_TASKS = 200


def _tasks(n, seed, first=0):
    """Make n samples varying the rider mass (kg) and the steering damping (N m s/rad)."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(first, first + n):
        mass, damping = 60.0 + 35.0 * rng.random(), 0.5 + 1.5 * rng.random()
        ov = {'rider.mass': mass, 'steering.damping': damping}
        out.append(Task(i, ('rider.mass', 'steering.damping'), (mass, damping),
                        {'mp3': dict(ov), 'scooter_2w': dict(ov)}))
    return out


def _batch(client, seed):
    """Wall time (s) of BATCH samples on ``client`` (None: in this process)."""
    rows = []
    t0 = time.perf_counter()
    if client is None:
        rows = [run_sample(t) for t in _tasks(BATCH, seed)]
    else:
        run_tasks(client, _tasks(BATCH, seed), rows.append)
    seconds = time.perf_counter() - t0
    bad = [r['error'] for r in rows if r['status'] != 'ok']
    if bad:
        raise RuntimeError(f'bench samples failed: {bad[0]}')
    return seconds


def _empty_task_seconds(client):
    """Median round trip (s) per task of EMPTY_TASKS trivial tasks, submitted together."""
    runs = []
    for _ in range(3):
        t0 = time.perf_counter()
        client.gather(client.map(abs, range(-EMPTY_TASKS, 0), pure=False))
        runs.append((time.perf_counter() - t0) / EMPTY_TASKS)
    return statistics.median(runs)


def run(args):
    global BATCH, EMPTY_TASKS
    if getattr(args, 'quick', False):     # smoke run: one small batch
        BATCH, EMPTY_TASKS = 2, 10
    repeat = 1 if getattr(args, 'quick', False) else max(3, min(args.repeat, 5))
    kw = dict(threads_per_worker=1, processes=True, dashboard_address=':0')
    with LocalCluster(n_workers=1, **kw) as c1, Client(c1) as one, \
            LocalCluster(n_workers=2, **kw) as c2, Client(c2) as two:
        run_sample(_tasks(1, seed=98)[0])                  # each process builds its models
        for client, n in ((one, 1), (two, 2)):
            run_tasks(client, _tasks(n, seed=99, first=10_000), lambda row: None)
        runs = (('bare run_sample (no Dask)', None), ('LocalCluster 1 worker', one),
                ('LocalCluster 2 workers', two))
        times = {label: [] for label, _c in runs}
        for k in range(repeat):
            for label, client in runs:
                times[label].append(_batch(client, seed=k))
        empty = _empty_task_seconds(one)
    med = {label: statistics.median(t) for label, t in times.items()}
    for label, t in times.items():
        q = statistics.quantiles(t, n=4) if len(t) >= 2 else [t[0]] * 3
        report(f'{label}, {BATCH} samples', med[label], (q[0], q[2]),
               extra=f'{BATCH / med[label]:.3g} samples/s')
    bare, one_s, two_s = (med[label] for label, _c in runs)
    speedup = one_s / two_s
    print(f'{"scaling 1 -> 2 workers":<48} speed-up {speedup:.2f}x, efficiency '
          f'{100 * speedup / 2:.0f} % (issue: >= 1.6x; needs a quiet machine)', flush=True)
    overhead = (one_s - bare) / BATCH
    print(f'{"overhead per task (1 worker - bare)":<48} {1e3 * overhead:.0f} ms '
          f'({100 * overhead * BATCH / bare:.1f} % of a sample)', flush=True)
    report('Dask round trip of an empty task (1 worker)', empty)
