# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The CLI's 100-speed full-model sweep (`eigen mp3 --model full`) against Meijaard's closed form.

In one process: ``mp3_analysis.cli.main(['eigen', 'mp3', '--model', 'full', '--speeds',
'0.5:50:0.5'])`` (load, trim, Jacobian, eigenvalues, branches, names, CSV to a null stream), the
compiled default, after one warm-up run that compiles or loads the cache; and the closed-form
eigenvalues of the Meijaard et al. 2007 benchmark bicycle at 100 speeds (matrices rebuilt at
each speed, bench.meijaard). Issue 22 asks for a ratio of at most 20.
"""

import contextlib
import io
import os

import numpy as np

from bench import meijaard
from bench.harness import measure, report
from mp3_analysis.cli import main

ARGS = ['eigen', 'mp3', '--model', 'full', '--speeds', '0.5:50:0.5']


def sweep(extra=()):
    """Run the CLI once, output to a null stream; return its exit code."""
    with open(os.devnull, 'w') as null, contextlib.redirect_stdout(null), \
            contextlib.redirect_stderr(io.StringIO()):
        return main(ARGS + list(extra))


def run(args):
    p = meijaard.parameters()
    grid = np.linspace(0.5, 10.0, 100)
    unit, spread, _ = measure(lambda: meijaard.eigenvalues(grid, p, per_speed=True),
                              repeat=args.repeat)
    report('Meijaard closed form, 100 speeds (per speed)', unit, spread)
    for label, extra in (('compiled default', ()), ('--no-compile', ('--no-compile',))):
        assert sweep(extra) == 0       # warm-up: compile or load the cache
        med, spread, _ = measure(lambda: sweep(extra), repeat=max(3, args.repeat // 2),
                                 min_time=0.0)
        report(f'CLI eigen mp3 --model full, 100 speeds ({label})', med, spread,
               extra=f'{med / unit:.1f}x Meijaard')
