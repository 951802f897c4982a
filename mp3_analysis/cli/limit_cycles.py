# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `limit-cycles`: the cycle branch of wobble or weave, continued in speed.

``--drive cruise`` holds the speed (the parameter); ``--drive throttle`` holds the drive force
(the parameter) and lets the speed free, as the simulator and a rider at a fixed throttle
do: the cycles' stability can differ (docs/numerics.md); the CSV's speed is then the cycle's
mean speed.

Writes into ``--out``: ``limit_cycles.csv`` (one row per cycle), ``limit_cycles_folds.csv``,
``limit_cycles.json`` (the Hopf data and folds) and ``limit_cycles.png`` (bifurcation diagram:
steer and roll amplitude against speed, stable and unstable cycles, the steady state's
linear stability). docs/contracts.md has the fields.
"""

import argparse
import json
import math
import os
import sys
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from mp3_analysis.cli.common import SubParsers, load_model, progress_printer, write_rows
from mp3_analysis.modes.sweep import EigenSweep
from mp3_analysis.nonlinear.cycles import cycle_branch
from mp3_analysis.nonlinear.figure import bifurcation_figure, steady_stability
from mp3_analysis.nonlinear.throttle import throttle_point, throttle_row
from mp3_analysis.nonlinear.vehicle import crossing_hopf_points, hopf_row
from mp3_sim.errors import InputError
from mp3_sim.model import Model

FIELDS = ['vehicle', 'model', 'mode', 'drive', 'hopf_speed_mps', 'speed_mps', 'period_s',
          'freq_hz', 'steer_amp_deg', 'roll_amp_deg', 'floquet_max_abs', 'floquet_leading',
          'stable', 'fold', 'drive_force_mean_n', 'newton_iterations', 'residual']
FOLD_FIELDS = ['vehicle', 'model', 'mode', 'drive', 'hopf_speed_mps', 'fold_speed_mps',
               'fold_drive_force_n']


def add_parser(sub: SubParsers) -> argparse.ArgumentParser:
    """Add the `limit-cycles` parser."""
    p = sub.add_parser('limit-cycles', help='limit cycles of wobble or weave continued in '
                                            'speed from the Hopf point (collocation)')
    p.add_argument('vehicle', help='shipped vehicle name or a YAML path')
    p.add_argument('--mode', required=True, choices=('wobble', 'weave'))
    p.add_argument('--model', default='simplified', choices=('full', 'simplified'))
    p.add_argument('--speeds', default='1:70', help="speed range 'a:b' (m/s) searched for "
                                                    'the crossing and followed by the branch')
    p.add_argument('--drive', default='cruise', choices=('cruise', 'throttle'),
                   help='cruise: speed held (drive force algebraic), branch in speed; '
                        'throttle: constant drive force, speed free (the simulator\'s and '
                        'a rider\'s system), branch in drive force (default cruise)')
    p.add_argument('--points', type=int, default=30, help='cycles on the branch (default 30)')
    p.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                   help='override a vehicle parameter, e.g. steering_damping=2x')
    p.add_argument('--out', required=True, help='output folder')
    p.set_defaults(func=run)
    return p


def parse_range(text: object) -> tuple[float, float]:
    """'a:b' with 0 < a < b, finite (m/s)."""
    try:
        lo, hi = (float(x) for x in str(text).split(':'))
    except ValueError:
        raise InputError(f"speed range {text!r}: use 'a:b' in m/s") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise InputError(f'speed range {text!r}: need 0 < a < b, finite')
    return lo, hi


def run(args: argparse.Namespace) -> int:
    """Compute the branch(es) of the mode's crossings in the range and write the files."""
    lo, hi = parse_range(args.speeds)
    if not 3 <= args.points <= 1000:
        raise InputError(f'--points {args.points}: between 3 and 1000')
    model = load_model(args)
    grid = np.linspace(lo, hi, max(21, math.ceil(hi - lo) + 1))
    bar = progress_printer(f'{args.vehicle} {args.model}', grid.size)
    try:
        sweep = EigenSweep(model, grid, math.inf, progress=bar)
    finally:
        bar.close()
    found = crossing_hopf_points(sweep, modes=(args.mode,))
    if not found:
        raise InputError(f'no {args.mode} crossing between {lo:g} and {hi:g} m/s')
    fast = Model(model.vehicle, model.variant, compiled='auto')
    rows, fold_rows, summary, branches = [], [], [], []
    for cross, hp in found:
        start = throttle_point(hp) if args.drive == 'throttle' else hp
        branch = cycle_branch(start, (lo, hi), n_points=args.points, fast_model=fast)
        branches.append(branch)
        common = {'vehicle': model.vehicle.name, 'model': model.variant, 'mode': args.mode,
                  'drive': args.drive, 'hopf_speed_mps': hp.speed}
        rows += [dict(r, **common) for r in branch.rows()]
        fold_rows += [dict(common, fold_speed_mps=branch.fold_speed(f),
                           fold_drive_force_n=branch.fold_force(f)) for f in branch.folds]
        summary.append(dict(hopf_row(cross, hp), **throttle_row(hp),
                            folds=[branch.fold_speed(f) for f in branch.folds]))
    bad = _non_finite(rows + fold_rows)
    if bad:
        print(f'limit-cycles: {bad}; nothing written', file=sys.stderr)
        return 1
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, 'limit_cycles.csv'), 'w') as fh:
        write_rows(rows, FIELDS, 'csv', stream=fh)
    with open(os.path.join(args.out, 'limit_cycles_folds.csv'), 'w') as fh:
        write_rows(fold_rows, FOLD_FIELDS, 'csv', stream=fh)
    with open(os.path.join(args.out, 'limit_cycles.json'), 'w') as fh:
        json.dump({'vehicle': model.vehicle.name, 'model': model.variant, 'mode': args.mode,
                   'drive': args.drive,
                   'speed_range_mps': [lo, hi], 'hopf': summary}, fh, indent=1)
    fig = bifurcation_figure(branches, steady_stability(sweep),
                             f'{model.vehicle.name} {model.variant}: {args.mode} cycles, '
                             f'{args.drive}')
    fig.savefig(os.path.join(args.out, 'limit_cycles.png'), dpi=110, bbox_inches='tight')
    import matplotlib.pyplot as plt
    plt.close(fig)
    return 0


def _non_finite(rows: Sequence[Mapping[str, Any]]) -> str:
    """Return a line naming the first non-finite field (speed, key), or '' when none."""
    for r in rows:
        for key, val in r.items():
            if isinstance(val, float) and not math.isfinite(val):
                return (f"{key} is not finite at "
                        f"{r.get('speed_mps', r.get('fold_speed_mps'))} m/s")
    return ''
