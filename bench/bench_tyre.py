# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Tyre layer: vectorised NumPy throughput of forces() (target >= 1e5 states/s), CasADi build."""

import numpy as np

from bench.harness import measure, report


def run(args):
    """Time combined-slip forces on 1e5-state batches for each shipped tyre model kind."""
    import casadi as ca

    from mp3_sim.tyre import load_tyre

    n = 100_000
    rng = np.random.default_rng(0)
    for name in ('sharp2004_front_120_70_ZR17', 'sharp2004_front_120_70_ZR17_mf61'):
        t = load_tyre(name)
        fz = rng.uniform(0.3, 2.0, n) * t.fz_nominal
        k, a = rng.uniform(-0.2, 0.2, n), rng.uniform(-0.3, 0.3, n)
        g, v = rng.uniform(-0.8, 0.8, n), rng.uniform(1, 40, n)
        med, spread, _ = measure(lambda: t.forces(fz, k, a, g, v), repeat=args.repeat)
        report(f'tyre.forces numpy {t.model} (1e5 states)', med, spread,
               extra=f'{n / med:.3g} states/s')
        x = ca.SX.sym('x', 5)
        f = ca.Function('f', [x], [ca.vertcat(*t.forces(x[0], x[1], x[2], x[3], x[4]))])
        med, spread, _ = measure(lambda: f([t.fz_nominal, 0.01, 0.02, 0.3, 10.0]),
                                 repeat=args.repeat)
        report(f'tyre.forces casadi VM call {t.model}', med, spread)
