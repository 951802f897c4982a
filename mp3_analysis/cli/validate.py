# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `validate-sharp1971`: Sharp's 1971 standard machine against Tables 1-3."""

import argparse

from mp3_analysis.cli.common import SubParsers
from mp3_analysis.validation.sharp1971 import write_page


def register(sub: SubParsers) -> None:
    """Add the `validate-sharp1971` parser."""
    p = sub.add_parser('validate-sharp1971',
                       help='Sharp 1971 standard machine against its published eigenvalues')
    p.add_argument('--out', default='results/validation', help='output folder')
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Write the validation page and print it; exit code 0."""
    print(write_page(args.out))
    return 0
