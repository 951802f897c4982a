# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `hopf`: the Hopf character of every complex-pair crossing (docs/contracts.md).

Per crossing: the first Lyapunov coefficient, the verdict (supercritical: a small stable
cycle grows as the square root of the speed excess; subcritical: an unstable cycle exists on
the linearly stable side, so a large enough disturbance starts an oscillation there), the
crossing speed d(Re lambda)/dv and the amplitude law of the cycle near the crossing, with the
speed held; in straight running also at a constant drive force, speed free (the throttle
system: its l1 can differ in sign, docs/numerics.md).
"""

import argparse
import math
import sys

from mp3_analysis.cli.common import (
    SubParsers,
    add_vehicle_args,
    load_model,
    parse_radius,
    parse_speeds,
    progress_printer,
    write_rows,
)
from mp3_analysis.modes.sweep import EigenSweep
from mp3_analysis.nonlinear.throttle import THROTTLE_FIELDS, throttle_row
from mp3_analysis.nonlinear.vehicle import crossing_hopf_points, hopf_row
from mp3_sim.errors import InputError

FIELDS = ['vehicle', 'model', 'radius_m', 'mode', 'branch', 'direction', 'sweep_speed_mps',
          'speed_mps', 'freq_hz', 'l1', 'verdict', 'dre_dv', 're_residual', 'cycle_side',
          'steer_amp_deg_per_sqrt_mps', 'roll_amp_deg_per_sqrt_mps', 'roll_over_steer',
          'roll_phase_deg']


def add_parser(sub: SubParsers) -> argparse.ArgumentParser:
    """Add the `hopf` parser."""
    p = sub.add_parser('hopf', help='Hopf character (first Lyapunov coefficient) of every '
                                    'complex-pair crossing: supercritical or subcritical')
    add_vehicle_args(p, speeds_default='1:60:0.5')
    p.set_defaults(func=run)
    return p


def run(args: argparse.Namespace) -> int:
    """Print one row per complex-pair crossing; exit 2 when the speeds hold none."""
    speeds = parse_speeds(args.speeds)
    radius = parse_radius(args.radius)
    if len(speeds) < 2:
        raise InputError(f'speeds {args.speeds!r}: give at least two speeds to bracket a '
                         'crossing')
    model = load_model(args)
    bar = progress_printer(f'{args.vehicle} {args.model}', len(speeds))
    try:
        sweep = EigenSweep(model, speeds, radius, progress=bar)
    finally:
        bar.close()
    found = crossing_hopf_points(sweep)
    if not found:
        raise InputError(f'no complex pair crosses the imaginary axis between '
                         f'{min(speeds):g} and {max(speeds):g} m/s')
    rows, bad = [], 0
    for cross, hp in found:
        row = dict(hopf_row(cross, hp), vehicle=model.vehicle.name, model=model.variant,
                   radius_m='inf' if math.isinf(radius) else radius)
        if math.isinf(radius):              # and at a constant drive force, speed free
            row.update(throttle_row(hp))
        if all(math.isfinite(v) for v in row.values() if isinstance(v, float)):
            rows.append(row)
        else:
            bad += 1
            print(f"hopf: {row['mode']} at {row['sweep_speed_mps']:.4f} m/s: non-finite "
                  'result, row not written', file=sys.stderr)
    write_rows(rows, FIELDS + THROTTLE_FIELDS if math.isinf(radius) else FIELDS, args.format)
    return 1 if bad else 0
