# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `study`: the paper's whole study, with its extra report pages.

The pages that need packages above the study (validation, robustness, sensitivity,
calibration, nonlinear) are assembled here, so ``mp3_analysis.study`` imports none of them
(docs/architecture.md: no package cycles).
"""

import argparse

from mp3_analysis.cli.common import SubParsers, add_compile_arg, compile_mode
from mp3_analysis.cli.sensitivity_page import study_page as sensitivity_study_page
from mp3_analysis.nonlinear.study_page import nonlinear_page
from mp3_analysis.study import Page, Study, run_study
from mp3_analysis.validation import sharp1971


def robustness_page(st: Study) -> tuple[str, str]:
    """Report page: the small robustness study (Sobol samples of the ranged parameters).

    Minutes of work, so the quick study (tests) leaves it out.
    """
    if st.quick:
        return ('Robustness of the conclusions',
                'Left out of the quick study; `make study` runs it (64 samples).\n')
    # imported here: Dask and SALib cost about a second at start-up of every sub-command
    from mp3_analysis.robustness import small as small_robustness
    return small_robustness.study_page(st)


def sensitivity_page(st: Study) -> tuple[str, str]:
    """Report page: exact sensitivities of the paper's critical speeds (tornado figures)."""
    return sensitivity_study_page(st)


def calibration_page(st: Study) -> tuple[str, str]:
    """Report page: the quick calibration to the paper's conclusions (not in a quick study)."""
    from mp3_analysis.cli import calibration_page     # imported here: optimisers and Dask
    return calibration_page.study_page(st)


PAGES: tuple[Page, ...] = (sharp1971.study_page, robustness_page, nonlinear_page, sensitivity_page,
         calibration_page)


def register(sub: SubParsers) -> None:
    """Add the `study` sub-command."""
    p = sub.add_parser('study', help="the paper's whole study: figures, CSV, report, MCAP")
    p.add_argument('--out', default='results', help='output folder (default results/)')
    p.add_argument('--quick', action='store_true', help='coarse speed grids (for tests)')
    p.add_argument('--no-full', action='store_true', help='skip the full 14-DOF figures')
    add_compile_arg(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the study with every extra page; exit code 0."""
    run_study(args.out, quick=args.quick, full=not args.no_full, pages=PAGES,
              compiled=compile_mode(args))
    return 0
