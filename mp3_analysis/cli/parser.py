# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The `mp3-stability` command line (docs/contracts.md).

Each sub-command lives in its own module, which exposes ``register(subparsers)``; that function
adds its parser and sets ``func`` (called with the parsed arguments, returns an exit code).
Machine-readable output goes to stdout or files, progress to stderr. An ``InputError`` becomes
one line on stderr and exit code 2.
"""

import argparse
import sys
from collections.abc import Sequence
from typing import NoReturn

from mp3_analysis.cli import (calibrate, eigen, hopf, limit_cycles, mcap, params, robustness,
                              sensitivity, simulate, study, tyre, urdf, validate)
from mp3_sim.errors import InputError

# Modules providing sub-commands, in the order of `--help`.
SUBCOMMAND_MODULES = [eigen, simulate, study, mcap, tyre, validate, params, urdf, robustness,
                      sensitivity, calibrate, hopf, limit_cycles]


class _Parser(argparse.ArgumentParser):
    """Argparse with exit code 2 and a one-line message for usage errors."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f'{self.prog}: error: {message}\n')


def build_parser() -> argparse.ArgumentParser:
    """Return the top-level parser with every available sub-command."""
    parser = _Parser(prog='mp3-stability',
                     description='Tilting three-wheeler stability analysis (SAE 2008-32-0062).')
    sub = parser.add_subparsers(dest='command', metavar='COMMAND', parser_class=_Parser)
    for module in SUBCOMMAND_MODULES:
        # modules of the planned cli layout expose add_parser(sub) (setting func=run)
        (module.register if hasattr(module, 'register') else module.add_parser)(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, 'func', None):
        parser.print_help(sys.stderr)
        return 2
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        print(f'mp3-stability {args.command}: error: {exc}', file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0
