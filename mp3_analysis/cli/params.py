# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `params`: every parameter of a vehicle with unit, range and source (issue 13).

``mp3-stability params VEHICLE [--set KEY=VALUE] [--format csv|json]`` writes one row per
parameter: ``key, value, unit, low, high, source``. Keys are the override keys of
``config/vehicles/SCHEMA.md`` ("Ranges"): dotted keys, point components (``.x``, ``.z``),
inertia components, table rate scales and tyre coefficients (``front_wheel.tyre.lateral.pKy1``).
``low``/``high`` are empty (CSV) or null (JSON) for a parameter without a range; a table column
is one row whose value is the list (JSON text in CSV).
"""

import argparse
import json

from mp3_analysis.cli.common import SubParsers, write_rows
from mp3_sim.vehicle_params import load_vehicle
from mp3_sim.vehicle_params.ranges import vehicle_parameters

FIELDS = ('key', 'value', 'unit', 'low', 'high', 'source')


def register(sub: SubParsers) -> None:
    """Add the `params` parser."""
    p = sub.add_parser('params', help='list every vehicle parameter with unit, range, source')
    p.add_argument('vehicle', help='shipped vehicle name (mp3, scooter_2w, ...) or a YAML path')
    p.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                   help='override a parameter first (any key listed here)')
    p.add_argument('--format', default='csv', choices=('csv', 'json'))
    p.set_defaults(func=run_params)


def run_params(args: argparse.Namespace) -> int:
    """List the parameters of ``args.vehicle``; return the exit code."""
    vehicle = load_vehicle(args.vehicle, overrides=list(args.set))
    rows = [p._asdict() for p in vehicle_parameters(vehicle)]
    if args.format == 'csv':
        for r in rows:
            if isinstance(r['value'], list):
                r['value'] = json.dumps(r['value'])
            r['low'] = '' if r['low'] is None else r['low']
            r['high'] = '' if r['high'] is None else r['high']
    write_rows(rows, FIELDS, args.format)
    return 0
