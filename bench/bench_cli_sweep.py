# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The CLI's 100-speed full-model sweep (`eigen mp3 --model full`) against Meijaard's closed form.

In one process: ``mp3_analysis.cli.main(['eigen', 'mp3', '--model', 'full', '--speeds',
'0.5:50:0.5'])`` (load, trim, Jacobian, eigenvalues, branches, names, CSV to a null stream), the
compiled default, after one warm-up run that compiles or loads the cache and builds the model
(a second command in one process reuses the model definition); and the closed-form
eigenvalues of the Meijaard et al. 2007 benchmark bicycle at 100 speeds (matrices rebuilt at
each speed, bench.meijaard), measured in turns with the sweeps so that both see the same load.
Issue 22 asks for a ratio of at most 20.
"""

import contextlib
import io
import os
import statistics
import time

import numpy as np

from bench import harness, meijaard
from bench.harness import report
from mp3_analysis.cli.parser import main

ARGS = ['eigen', 'mp3', '--model', 'full', '--speeds', '0.5:50:0.5']
UNIT_CALLS = 10     # closed-form sweeps per unit measurement


def sweep(extra=()):
    """Run the CLI once, output to a null stream; return its exit code."""
    with open(os.devnull, 'w') as null, contextlib.redirect_stdout(null), \
            contextlib.redirect_stderr(io.StringIO()):
        return main(ARGS + list(extra))


def _interleaved(sweep_once, unit_once, repeat):
    """Median seconds of a CLI sweep and of the unit, measured in turns (the same load)."""
    sweeps, units = [], []
    for _ in range(repeat):
        t0 = time.perf_counter()
        sweep_once()
        sweeps.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        for _ in range(UNIT_CALLS):
            unit_once()
        units.append((time.perf_counter() - t0) / UNIT_CALLS)
    return statistics.median(sweeps), statistics.median(units)


def run(args):
    p = meijaard.parameters()
    grid = np.linspace(0.5, 10.0, 100)
    repeat = 1 if harness.QUICK else max(5, args.repeat)
    for label, extra in (('compiled default', ()), ('--no-compile', ('--no-compile',))):
        assert sweep(extra) == 0       # warm-up: compile or load the cache, build the model
        med, unit = _interleaved(lambda: sweep(extra),
                                 lambda: meijaard.eigenvalues(grid, p, per_speed=True), repeat)
        report(f'CLI eigen mp3 --model full, 100 speeds ({label})', med,
               extra=f'{med / unit:.1f}x Meijaard (per speed, {1e3 * unit:.1f} ms, '
                     'measured in turns)')
