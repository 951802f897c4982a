# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `sensitivity`: exact d lambda / dp of the named modes and critical speeds.

``mp3-stability sensitivity VEHICLE [--model] [--speeds] [--radius] [--parameters a,b,...]
[--set KEY=VALUE] [--format csv|json] [--out DIR]``: the mode rows on stdout (or
``DIR/modes.csv|json``), with ``--out`` also ``DIR/critical.csv|json`` and a tornado figure
per critical speed (docs/contracts.md).
"""

import argparse
import os
import sys

from mp3_analysis.cli.common import (SubParsers, add_vehicle_args, load_model, parse_radius,
                                     parse_speeds, write_rows)
from mp3_analysis.sensitivity.analysis import CRITICAL_FIELDS, MODE_FIELDS, sensitivities
from mp3_analysis.sensitivity.figures import tornado_figures


def add_parser(sub: SubParsers) -> None:
    """Add the `sensitivity` parser."""
    p = sub.add_parser('sensitivity', help='exact eigenvalue and critical-speed sensitivities '
                                           'to every ranged parameter')
    add_vehicle_args(p, speeds_default='2:50:2')
    p.add_argument('--parameters', default='',
                   help='comma list of ranged keys (default: every ranged key)')
    p.add_argument('--out', default=None,
                   help='folder for modes, critical and tornado figures (default: mode rows '
                        'to stdout)')
    p.set_defaults(func=run)


#: The CLI's registration name (mp3_analysis/cli/parser.py calls ``register``).
register = add_parser


def run(args: argparse.Namespace) -> int:
    """Compute and write the sensitivities; return the exit code."""
    names = [n.strip() for n in args.parameters.split(',') if n.strip()]
    speeds, radius = parse_speeds(args.speeds), parse_radius(args.radius)
    model = load_model(args)
    _sweep, modes, critical = sensitivities(model, speeds, radius, names=names or None)
    if args.out is None:
        write_rows(modes, MODE_FIELDS, args.format)
        return 0
    os.makedirs(args.out, exist_ok=True)
    ext = 'json' if args.format == 'json' else 'csv'
    for rows, fields, name in ((modes, MODE_FIELDS, 'modes'),
                               (critical, CRITICAL_FIELDS, 'critical')):
        with open(os.path.join(args.out, f'{name}.{ext}'), 'w', encoding='utf-8') as fh:
            write_rows(rows, fields, args.format, stream=fh)
    paths = tornado_figures(critical, args.out)
    print(f'sensitivity: {len(modes)} mode rows, {len(critical)} critical rows, '
          f'{len(paths)} tornado figures in {args.out}', file=sys.stderr)
    return 0
