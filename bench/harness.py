# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Timing harness: median and spread over repeated runs, for noisy 2-core machines."""

import statistics
import time

#: Smoke mode (``python -m bench --quick``, test/test_bench.py): every measurement runs its
#: function once; the figures are then meaningless, the point is that every benchmark runs.
QUICK = False


def measure(fn, repeat=7, min_time=0.2):
    """Time ``fn()``; return (median seconds per call, (q1, q3), calls per run).

    Each run calls ``fn`` enough times to last at least ``min_time`` seconds, so that the timer
    resolution never dominates; the median over ``repeat`` runs resists the other core's load.
    """
    if QUICK:
        t0 = time.perf_counter()
        fn()
        seconds = time.perf_counter() - t0
        return seconds, (seconds, seconds), 1
    number = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        if time.perf_counter() - t0 >= min_time or number >= 1 << 20:
            break
        number *= 2
    runs = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        runs.append((time.perf_counter() - t0) / number)
    q = statistics.quantiles(runs, n=4) if len(runs) >= 2 else [runs[0]] * 3
    return statistics.median(runs), (q[0], q[2]), number


def report(name, seconds, spread=None, unit='s', extra=''):
    """Print one benchmark line: name, median (with quartiles) and any derived figure."""
    def fmt(x):
        for scale, suffix in ((1e-6, 'us'), (1e-3, 'ms'), (1.0, 's')):
            if x < scale * 1000:
                return f'{x / scale:.3g} {suffix}'
        return f'{x:.3g} s'
    q = f'  [q1 {fmt(spread[0])}, q3 {fmt(spread[1])}]' if spread else ''
    print(f'{name:<48} median {fmt(seconds)}{q}  {extra}'.rstrip(), flush=True)
