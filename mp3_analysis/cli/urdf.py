# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `urdf`: the URDF of a vehicle (:func:`mp3_sim.urdf.vehicle_urdf`).

``mp3-stability urdf mp3 [--model simplified] [--set KEY=VALUE] [--out mp3.urdf]``: the links
of every body with the vehicle file's masses and inertias, wheels of their radius and tyre
width; the same text the simulator publishes on ``/robot_description``.
"""

import argparse
import sys

from mp3_analysis.cli.common import SubParsers, add_model_arg, load_model
from mp3_sim.errors import InputError
from mp3_sim.urdf import vehicle_urdf


def register(sub: SubParsers) -> None:
    """Add the `urdf` parser."""
    p = sub.add_parser('urdf', help='URDF of a vehicle (links, inertias, wheel sizes)')
    p.add_argument('vehicle', help='shipped vehicle name or a YAML path')
    add_model_arg(p, 'full')
    p.add_argument('--out', default=None, help='FILE.urdf (default: stdout)')
    p.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Write the URDF to ``--out`` or stdout; return 0."""
    text = vehicle_urdf(load_model(args))
    if not args.out:
        sys.stdout.write(text)
        return 0
    try:
        with open(args.out, 'w', encoding='utf-8') as fh:
            fh.write(text)
    except OSError as exc:
        raise InputError(f'--out {args.out}: {exc.strerror}') from None
    return 0
