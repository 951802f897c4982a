# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Eigen sweeps: 100 speeds of trim + Jacobian + eigenvalues + branch tracking + naming.

The first lines are the unit of cost: the closed-form eigenvalues of the Meijaard et al. 2007
benchmark bicycle at 100 speeds (bench.meijaard; the matrices built once, and rebuilt at each
speed), measured in the same process; every sweep line gives its ratio to both (issue 11 asks
for at most about 40 for the full three-wheeler). Medians on a shared machine: compare ratios
from one run only.
"""

import numpy as np

from bench import meijaard
from bench import harness
from bench.harness import measure, report
from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle

CASES = (('mp3', 'full', np.inf, 50.0), ('mp3', 'full', 13.0, 10.4),
         ('mp3', 'simplified', np.inf, 50.0), ('mp3', 'simplified', 100.0, 28.0))


def run(args):
    # A 100 m turn has no steady state past ~33 m/s within the 40 deg lean limit
    # (atan(v^2/gR)), so the turning sweep stops at 28 m/s.
    p = meijaard.parameters()
    grid = np.linspace(0.5, 10.0, 100)
    unit, spread, _ = measure(lambda: meijaard.eigenvalues(grid, p), repeat=args.repeat)
    report('Meijaard closed form, 100 speeds (M, C, K once)', unit, spread)
    unit2, spread2, _ = measure(lambda: meijaard.eigenvalues(grid, p, per_speed=True),
                                repeat=args.repeat)
    report('Meijaard closed form, 100 speeds (per speed)', unit2, spread2)
    for compiled in (True, False):
        label = 'compiled' if compiled else 'VM'
        for name, variant, radius, top in CASES:
            speeds = np.linspace(1.0, top, 100)
            model = Model(load_vehicle(name), variant, compiled=compiled)
            model.functions()   # a compile is not part of the sweep time
            med, spread, _ = measure(lambda: EigenSweep(model, speeds, radius),
                                     repeat=max(1 if harness.QUICK else 3, args.repeat // 2),
                                     min_time=0.0)
            where = 'straight' if np.isinf(radius) else f'R={radius:g} m'
            report(f'{name} {variant} {where}, 100 speeds ({label})', med, spread,
                   extra=f'{med / unit:.0f}x / {med / unit2:.0f}x Meijaard (once / per speed)')
