# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""MCAP sub-commands of `mp3-stability`: ``mcap-recover IN OUT``."""

import argparse
import sys

from mp3_analysis.cli.common import SubParsers
from mp3_analysis.recording.recover import recover


def _recover(args: argparse.Namespace) -> int:
    report = recover(args.input, args.output)
    print(f'mcap-recover: {args.output}: {report.summary()}', file=sys.stderr)
    return 0


def register(subparsers: SubParsers) -> None:
    """Add the ``mcap-recover`` sub-command."""
    p = subparsers.add_parser(
        'mcap-recover', help='rebuild a valid, indexed MCAP file from one whose writer died',
        description='Rewrite every complete chunk and record of IN (an MCAP file without '
                    'summary or footer, e.g. from a killed logger) into OUT, with a fresh '
                    'index. Reports on stderr how many messages were recovered and what was '
                    'dropped.')
    p.add_argument('input', metavar='IN', help='the damaged MCAP file')
    p.add_argument('output', metavar='OUT', help='the recovered MCAP file to write')
    p.set_defaults(func=_recover)
