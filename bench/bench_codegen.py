# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Call overhead of a compiled CasADi function: plain call against the virtual machine."""

import casadi as ca
import numpy as np

from bench.harness import measure, report
from mp3_sim.codegen import compile_functions


def run(args):
    x = ca.SX.sym('x', 8)
    p = ca.SX.sym('p', 4)
    f = ca.Function('bench_f', [x, p], [ca.sin(x) * p[0] + ca.cos(x * p[1]) * p[2] + p[3]])
    lib = compile_functions('bench_codegen', [f])['bench_f']
    xv, pv = np.linspace(0, 1, 8), np.ones(4)
    for label, fn in (('virtual machine', f), ('compiled C', lib)):
        med, spread, _ = measure(lambda: fn(xv, pv), repeat=args.repeat)
        report(f'8-state toy f(x, p), {label}', med, spread)
