# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""`python -m bench [NAME ...]`: run the benchmarks (all by default) and print medians."""

import argparse
import importlib
import sys

from bench import harness

# Benchmark modules, each with ``run(args)``. Listed as they are written.
BENCHMARKS = ['bench.bench_sim', 'bench.bench_sweep', 'bench.bench_cli_sweep',
              'bench.bench_codegen', 'bench.bench_mcap',
              'bench.bench_tyre', 'bench.bench_nodes', 'bench.bench_visual',
              'bench.bench_robustness', 'bench.bench_parameters', 'bench.bench_nonlinear',
              'bench.bench_calibration']


def main(argv=None):
    parser = argparse.ArgumentParser(prog='python -m bench', description=__doc__)
    parser.add_argument('names', nargs='*', help='benchmark modules (default: all)')
    parser.add_argument('--repeat', type=int, default=7, help='runs per median (default 7)')
    parser.add_argument('--quick', action='store_true',
                        help='smoke run: every measurement once, shortest waits (the figures '
                             'mean nothing; it checks that every benchmark runs to the end)')
    args = parser.parse_args(argv)
    harness.QUICK = args.quick
    if args.quick:
        args.repeat = 1
    names = args.names or BENCHMARKS
    for name in names:
        mod = importlib.import_module(name if name.startswith('bench.') else f'bench.{name}')
        print(f'## {mod.__name__}: {(mod.__doc__ or "").strip().splitlines()[0]}', flush=True)
        mod.run(args)
    return 0


if __name__ == '__main__':
    sys.exit(main())
