# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""A robustness study from options to outputs: validate, connect, sample, stream, report.

Every check of the input (vehicles, parameters, ranges, sample count, grid, scheduler) runs
before the output folder is created, so a refused run leaves nothing behind. Then the samples
not yet in ``DIR/samples.csv`` are computed on the cluster and stored as they complete.
"""

import os
import shutil
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from distributed import Client
from numpy.typing import NDArray

from tqdm import tqdm

from mp3_analysis.robustness import cluster, sampling, space
from mp3_analysis.robustness.evaluate import Task, make_tasks, metric_columns
from mp3_analysis.robustness.metrics import Grid
from mp3_analysis.robustness.report import write_outputs
from mp3_analysis.robustness.space import Parameter
from mp3_analysis.robustness.store import ResultStore
from mp3_sim.errors import InputError
from mp3_sim.model import VARIANTS
from mp3_sim.parameter_ranges import ParameterRange
from mp3_sim.vehicle_params import Vehicle, load_vehicle

Ranges = Callable[[Vehicle], Sequence[ParameterRange]]


@dataclass
class Options:
    """What defines a study and how it runs (the CLI's options)."""

    out: str
    vehicles: tuple[str, ...] = ('mp3', 'scooter_2w')
    samples: int = 64
    method: str = 'sobol'
    seed: int = 0
    parameters: tuple[str, ...] = ()
    model: str = 'simplified'
    grid: Grid = field(default_factory=Grid)
    compiled: bool = False
    groups: str = 'auto'        # Sobol factors: 'auto', 'family' (vehicle parts) or 'none'
    workers: int | None = None
    scheduler: str | None = None
    resume: bool = False
    timeout: float = 10.0
    dashboard: str = '127.0.0.1:8787'
    host: str = '127.0.0.1'
    progress: bool = True


def prepare(opts: Options, ranges: Ranges = space.vehicle_ranges,
            ) -> tuple[list[Parameter], NDArray[np.float64], dict[str, Any]]:
    """Validate the options; return (parameters, sample matrix, manifest). Nothing is written.

    Raises InputError on bad input.
    """
    if not opts.vehicles or len(set(opts.vehicles)) != len(opts.vehicles):
        raise InputError(f"--vehicles {','.join(opts.vehicles)}: give distinct vehicle names")
    if opts.model not in VARIANTS:
        raise InputError(f"--model {opts.model}: use {' or '.join(VARIANTS)}")
    if opts.workers is not None and opts.workers < 1:
        raise InputError(f'--workers {opts.workers}: need at least 1')
    if opts.grid.turn_points < 2 or len(opts.grid.straight) < 2:
        raise InputError('speed grid: need at least 2 straight speeds and 2 turn speeds')
    if opts.seed < 0:
        raise InputError(f'--seed {opts.seed}: need a seed >= 0')
    if opts.samples < 1:
        raise InputError(f'--samples {opts.samples}: need at least 1 sample')
    vehicles = [load_vehicle(name) for name in opts.vehicles]
    params = space.build_space(vehicles, list(opts.parameters) or None, ranges)
    if opts.groups not in ('auto', 'family', 'none'):
        raise InputError(f'--groups {opts.groups}: use auto, family or none')
    grouped = sampling.use_groups(opts.groups, opts.method, opts.samples, params)
    matrix = sampling.sample_matrix(opts.method, params, opts.samples, opts.seed, grouped)
    manifest: dict[str, Any] = {'vehicles': list(opts.vehicles), 'model': opts.model,
                'groups': [space.family(p) for p in params] if grouped else None,
                'compiled': bool(opts.compiled), 'method': opts.method,
                'seed': opts.seed, 'rows': int(matrix.shape[0]),
                'parameters': space.to_json(params),
                'grid': {'straight': list(opts.grid.straight),
                         'turn_points': opts.grid.turn_points}}
    return params, matrix, manifest


def _check_out_dir(opts: Options) -> None:
    if opts.resume and not os.path.isdir(opts.out):
        raise InputError(f'--resume: {opts.out} does not exist (run without --resume first)')
    if not opts.resume and os.path.isdir(opts.out) and os.listdir(opts.out):
        raise InputError(f'--out {opts.out} is not empty: add --resume to continue its '
                         'study, or choose a new folder')


def run(opts: Options, ranges: Ranges = space.vehicle_ranges,
        log: Callable[[str], object] | None = None) -> list[dict[str, Any]]:
    """Run (or resume) a study into ``opts.out``; return the rows, sorted by sample."""
    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    params, matrix, manifest = prepare(opts, ranges)
    _check_out_dir(opts)
    columns = (['sample'] + [p.name for p in params] + ['status', 'error']
               + metric_columns(list(opts.vehicles)))
    store = ResultStore(opts.out, columns)
    if opts.resume:
        store.check_manifest(manifest)
    client, local = cluster.open_client(opts.workers, opts.scheduler, opts.timeout,
                                        opts.dashboard, opts.host,
                                        warn=lambda text: log(f'warning: {text}'))
    created = not os.path.isdir(opts.out)
    try:
        os.makedirs(opts.out, exist_ok=True)
        if not opts.resume:
            store.write_manifest(manifest)
        rows = store.load()
        _announce(log, client, manifest, params, len(rows), opts.samples)
        missing = [i for i in range(manifest['rows']) if i not in rows]
        tasks = make_tasks(params, matrix, list(opts.vehicles), opts.model, opts.grid, missing,
                           opts.compiled)
        _compute(client, tasks, store, rows, opts.progress)
    except BaseException:
        if created and not os.listdir(opts.out):
            shutil.rmtree(opts.out, ignore_errors=True)
        raise
    finally:
        store.close()
        client.close()
        if local is not None:
            local.close()
    ordered = [rows[i] for i in sorted(rows)]
    store.write_parquet(ordered)
    write_outputs(opts.out, ordered, params, manifest, columns)
    failed = sum(r['status'] != 'ok' for r in ordered)
    log(f'robustness: {len(ordered)} samples ({failed} failed) written to {opts.out}/')
    return ordered


def _announce(log: Callable[[str], object], client: Client, manifest: dict[str, Any],
              params: Sequence[Parameter], done: int, requested: int) -> None:
    factors = len(set(manifest['groups'])) if manifest.get('groups') else len(params)
    base = manifest['rows'] // (factors + 2)
    if manifest.get('groups'):
        log(f'note: {len(params)} parameters in {factors} families (Sobol groups: too few '
            'samples for one index per parameter; --groups none asks for them anyway)')
    if manifest['rows'] != requested:
        log(f"note: Sobol (Saltelli) needs N (D + 2) rows: --samples {requested} -> "
            f"{manifest['rows']} (N = {base}, D = {factors})")
    if manifest['method'] == 'sobol' and base & (base - 1):
        log(f'note: Sobol base sample {base} is not a power of 2 (rows = N (D + 2) = '
            f"{manifest['rows']}); the indices converge best with N = 2^k")
    log(f'dask dashboard: {client.dashboard_link}  ({cluster.worker_count(client)} workers)')
    log(f"robustness: {manifest['rows']} samples over {len(params)} parameters, "
        f'{done} already done')


def _compute(client: Client, tasks: Sequence[Task], store: ResultStore,
             rows: dict[int, dict[str, Any]], progress: bool) -> None:
    bar = tqdm(total=len(tasks), desc='samples', unit='sample', file=sys.stderr,
               disable=not progress or not tasks, dynamic_ncols=True)

    def on_row(row: dict[str, Any]) -> None:
        if row['sample'] in rows:      # a duplicate completion: the first one stands
            return
        rows[row['sample']] = row
        store.append(row)
        bar.update(1)
    try:
        cluster.run_tasks(client, tasks, on_row)
    finally:
        bar.close()
