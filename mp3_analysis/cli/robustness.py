# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `robustness`: the distributed uncertainty and sensitivity study (Dask).

``mp3-stability robustness --vehicles mp3,scooter_2w --samples N [--method sobol|lhs|random]
[--seed S] [--workers K | --scheduler tcp://HOST:PORT] [--resume] [--parameters a,b,...]
[--model simplified|full] --out DIR``
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading
from types import FrameType
from typing import TYPE_CHECKING, NoReturn

from mp3_analysis.cli.common import SubParsers, parse_speeds
from mp3_analysis.robustness.space import METHODS
from mp3_sim.codegen import compiler
from mp3_sim.errors import InputError
from mp3_sim.model import VARIANTS

if TYPE_CHECKING:
    from mp3_analysis.robustness.runner import Options

# Dask, SALib, pyarrow and the models load when the study runs (inside the functions below),
# so that `mp3-stability --help` and the other sub-commands do not pay for them.

DEFAULT_STRAIGHT = '1:50:0.5'   # the study's grid (mp3_analysis.study.sweeps)


def register(sub: SubParsers) -> None:
    """Add the `robustness` parser."""
    p = sub.add_parser('robustness', help="do the paper's conclusions survive the unknown "
                       'parameters? sampling, critical speeds and Sobol indices on Dask')
    p.add_argument('--vehicles', default='mp3,scooter_2w',
                   help='comma list of vehicles (default mp3,scooter_2w)')
    p.add_argument('--samples', type=int, required=True,
                   help='samples to evaluate (Sobol: rounded up to N (D + 2))')
    p.add_argument('--method', default='sobol', choices=METHODS)
    p.add_argument('--seed', type=int, default=0)
    where = p.add_mutually_exclusive_group()
    where.add_argument('--workers', type=int, default=None,
                       help='local Dask worker processes (default: the cores)')
    where.add_argument('--scheduler', default=None, metavar='ADDRESS',
                       help='a running Dask scheduler, e.g. tcp://127.0.0.1:8786')
    p.add_argument('--resume', action='store_true',
                   help='continue the study in --out: compute only the missing samples')
    p.add_argument('--parameters', default='',
                   help='comma list of parameters to sample (default: every ranged one)')
    p.add_argument('--model', default='simplified', choices=VARIANTS)
    p.add_argument('--groups', default='auto', choices=('auto', 'family', 'none'),
                   help='Sobol factors: one per parameter (none), per vehicle part (family: '
                        'rider, steering, front_wheel.tyre, ...), or auto = family when the '
                        'samples give fewer than 32 base samples per parameter')
    machine = p.add_mutually_exclusive_group()
    machine.add_argument('--compiled', action='store_true',
                         help='workers use the compiled models from the cache '
                              '$MP3_STABILITY_CACHE (the default when a C compiler exists: '
                              'about 4x faster per sample, compiled once per structure)')
    machine.add_argument('--vm', action='store_true',
                         help='the CasADi virtual machine instead (no compiler needed)')
    p.add_argument('--speeds', default=DEFAULT_STRAIGHT,
                   help="straight-running speeds 'a:b:step' or a list, m/s (default 1:50:0.5)")
    p.add_argument('--turn-points', type=int, default=40,
                   help='speeds per steady-turn sweep (default 40)')
    p.add_argument('--connect-timeout', type=float, default=10.0,
                   help='seconds to reach --scheduler (default 10)')
    p.add_argument('--dashboard', default='127.0.0.1:8787',
                   help="local cluster's dashboard address (default 127.0.0.1:8787, this "
                        "machine only; port 0 = any free port; another host is warned about)")
    p.add_argument('--host', default='127.0.0.1',
                   help='address the local scheduler and workers listen on (default '
                        '127.0.0.1; another one is warned about)')
    p.add_argument('--no-progress', action='store_true', help='no progress bar')
    p.add_argument('--out', required=True, help='study folder')
    p.set_defaults(func=run_cli)


def options(args: argparse.Namespace) -> Options:
    """Options from parsed arguments (InputError on a bad value)."""
    from mp3_analysis.robustness.metrics import Grid
    from mp3_analysis.robustness.runner import Options
    vehicles = tuple(v.strip() for v in args.vehicles.split(',') if v.strip())
    names = tuple(n.strip() for n in args.parameters.split(',') if n.strip())
    if args.turn_points < 2:
        raise InputError(f'--turn-points {args.turn_points}: need at least 2')
    grid = Grid(straight=tuple(parse_speeds(args.speeds)), turn_points=args.turn_points)
    return Options(out=args.out, vehicles=vehicles, samples=args.samples, method=args.method,
                   seed=args.seed, parameters=names, model=args.model, grid=grid,
                   groups=args.groups,
                   compiled=args.compiled or (not args.vm and compiler() is not None),
                   workers=args.workers, scheduler=args.scheduler, resume=args.resume,
                   timeout=args.connect_timeout, dashboard=args.dashboard, host=args.host,
                   progress=not args.no_progress)


def _terminate(signum: int, frame: FrameType | None) -> NoReturn:
    raise KeyboardInterrupt(f'signal {signum}')


def run_cli(args: argparse.Namespace) -> int:
    """Run the study; a SIGTERM stops it like Ctrl-C (finished samples stay for --resume)."""
    from mp3_analysis.robustness.runner import run
    opts = options(args)
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _terminate) if main_thread else None
    try:
        run(opts)
    except KeyboardInterrupt:
        print(f'robustness: interrupted; finished samples are in {opts.out}/samples.csv '
              '(continue with --resume)', flush=True, file=sys.stderr)
        return 130
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)
    return 0
