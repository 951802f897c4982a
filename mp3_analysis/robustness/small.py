# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The small robustness study that `make study` runs: Sobol over a few influential parameters.

By default the six parameters the motorcycle literature finds decisive for weave and wobble
(Sharp 1971; Cossalter 2006 ch. 7; Meijaard et al. 2007): rider mass and mass-centre height,
steering damping, trail, caster and wheelbase, all shared by mp3 and scooter_2w.
``screen=True`` derives the top ones from the vehicle files' ranges instead:

1. Morris screening (SALib elementary effects, ``trajectories`` x (D + 1) samples on a coarse
   grid) over every ranged parameter except inertia-tensor components: those ranges are
   independent per component, and most joint draws violate the triangle inequality the loader
   enforces (a sample that is no rigid body), so they need a joint distribution first. Score:
   each parameter's mean absolute effect mu* on every output present in all samples, divided
   by that output's largest mu*, averaged over the outputs (``screening.csv``).
2. A Sobol study of ``samples`` rows over the ``top`` parameters on the study's grid
   (:func:`runner.run`), into ``out_dir``.
"""

import json
import os
import sys
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from SALib.analyze import morris as morris_analyze
from SALib.sample import morris as morris_sample

from mp3_analysis.robustness import cluster, space
from mp3_analysis.robustness.evaluate import make_tasks, metric_columns
from mp3_analysis.robustness.metrics import Grid
from mp3_analysis.robustness.report import write_csv
from mp3_analysis.robustness.runner import Options, run
from mp3_analysis.robustness.space import Parameter
from mp3_analysis.robustness.summary import (conclusion_summary, output_matrix,
                                             sensitivity_outputs)
from mp3_analysis.study.sweeps import Study
from mp3_sim.vehicle_params import load_vehicle

VEHICLES = ('mp3', 'scooter_2w')
DEFAULT_PARAMETERS = ('rider.mass', 'rider.com.z', 'steering.damping', 'steering.trail',
                      'steering.caster', 'wheelbase')
SCREEN_GRID = Grid(tuple(float(v) for v in np.arange(2.0, 50.0 + 1e-9, 4.0)), 8)


def screen(client: Any, params: Sequence[Parameter], vehicles: Sequence[str] = VEHICLES,
           trajectories: int = 2, seed: int = 0,
           grid: Grid = SCREEN_GRID) -> list[tuple[str, float]]:
    """Rank the parameters by Morris screening; return [(name, score)] best first."""
    problem = space.salib_problem(params)
    x = morris_sample.sample(problem, trajectories, num_levels=4, seed=seed)
    tasks = make_tasks(params, x, list(vehicles), 'simplified', grid, range(len(x)))
    rows: dict[int, dict[str, Any]] = {}
    cluster.run_tasks(client, tasks, lambda r: rows.__setitem__(r['sample'], r))
    ordered = [rows[i] for i in range(len(x))]
    score = np.zeros(len(params))
    used = 0
    for out in sensitivity_outputs(metric_columns(list(vehicles))):
        y, _why = output_matrix(ordered, out)
        if y is None:
            continue
        mu = np.asarray(morris_analyze.analyze(problem, x, y, num_levels=4,
                                               seed=seed + 1)['mu_star'])
        if np.max(mu) > 0:
            score += mu / np.max(mu)
            used += 1
    score = score / max(used, 1)
    return sorted(zip((p.name for p in params), score.tolist()), key=lambda t: -t[1])


def screening_candidates(params: Sequence[Parameter]) -> list[Parameter]:
    """Every parameter except the inertia-tensor scales (see the module docstring)."""
    return [p for p in params if not p.name.endswith('.inertia_scale')]


def run_small_study(out_dir: str, samples: int = 64, top: int = 6, workers: int | None = None,
                    seed: int = 0, screening: bool = False,
                    log: Callable[[str], object] | None = None) -> list[dict[str, Any]]:
    """Run a Sobol study over six influential parameters (or the ``top`` screened ones).

    Parameters
    ----------
    out_dir : str
        the study folder (new, or one to resume).
    samples : int
        Sobol rows (64 = 8 base samples x (6 + 2)).
    top : int
        parameters kept after a screening.
    workers : int or None
        local Dask workers (default: the cores).
    seed : int
    screening : bool
        derive the parameters by Morris screening instead of :data:`DEFAULT_PARAMETERS`.

    Returns
    -------
    list of dict
        the rows of the Sobol study (``out_dir/report.md`` is its report).
    """
    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    keep = list(DEFAULT_PARAMETERS)
    ranked: list[tuple[str, float]] | None = None
    resume = os.path.exists(os.path.join(out_dir, 'run.json'))
    if resume:
        with open(os.path.join(out_dir, 'run.json')) as fh:
            keep = [p['name'] for p in json.load(fh)['parameters']]
    elif screening:
        params = screening_candidates(space.build_space([load_vehicle(n) for n in VEHICLES]))
        client, local = cluster.open_client(workers, dashboard='127.0.0.1:0')
        try:
            log(f'robustness screening: Morris, {len(params)} parameters')
            ranked = screen(client, params, seed=seed)
        finally:
            client.close()
            if local is not None:
                local.close()
        keep = [name for name, _s in ranked[:top]]
    opts = Options(out=out_dir, vehicles=VEHICLES, samples=samples, method='sobol', seed=seed,
                   parameters=tuple(keep), workers=workers, resume=resume, dashboard='127.0.0.1:0')
    rows = run(opts, log=log)
    if ranked:
        write_csv(os.path.join(out_dir, 'screening.csv'),
                  [{'parameter': n, 'morris_score': s} for n, s in ranked],
                  ['parameter', 'morris_score'])
    return rows


def study_page(st: Study, samples: int = 64, workers: int | None = None) -> tuple[str, str]:
    """Run the small study into ``<study folder>/robustness``; return a study report page.

    One of the study's extra pages (mp3_analysis.cli.study; a page is ``page(study) ->
    (title, markdown)``): the conclusions' shares with their intervals, and a link to the
    robustness report.
    """
    out = os.path.join(st.out, 'robustness')
    rows = run_small_study(out, samples=samples, workers=workers, log=st.log)
    lines = [f'{len(rows)} parameter sets (Sobol, seed 0) over {", ".join(DEFAULT_PARAMETERS)}'
             ' within the ranges of the vehicle files; the share of them in which each check '
             'holds, with its 95 % Wilson interval. Full report: '
             '[robustness/report.html](robustness/report.html).', '',
             '| check | holds in | 95 % interval |', '|---|---|---|']
    for s in conclusion_summary(rows):
        if s['samples']:
            lines.append(f"| {s['claim']}: {s['conclusion']} | {s['holds']}/{s['samples']} | "
                         f"{100 * s['ci95_low']:.0f}-{100 * s['ci95_high']:.0f} % |")
    return 'Robustness of the conclusions', '\n'.join(lines) + '\n'
