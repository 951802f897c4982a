# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Calibration optimisers: SLSQP (scipy) against IPOPT (CasADi), same problem, same start.

Two problems of ``mp3-stability calibrate`` (margins and their exact gradients,
:mod:`mp3_analysis.calibration.problem`), from the nominal pair: C4 over four columns, and C2
over the seven columns that move most in the full-space C2 calibration (docs/numerics.md).
Per optimiser: the objective |u - u0|^2 at the end, the worst constraint violation (margin
below its buffer), the model evaluations (three sweeps each) and the wall time (one run each,
after one warm evaluation: an evaluation costs seconds, so the time follows the count).
"""

import time

from mp3_analysis.calibration.margins import MARGINS
from mp3_analysis.calibration.problem import Problem
from mp3_analysis.calibration.solve import solve_from, solve_ipopt

CASES = (
    (['C4'], ['mp3:four_link.tube_offset', 'steering.trail', 'steering.damping', 'rider.com.z']),
    (['C2'], ['rear_wheel.tyre.lateral.pKy2', 'rear_wheel.tyre.lateral.pKy3', 'main_body.com.x',
              'steering.handlebar.com.x', 'steering.damping', 'rider.com.z', 'steering.trail']),
)


def run(args):
    for claims, names in CASES[:1] if args.quick else CASES:
        _compare(claims, names)


def _compare(claims, names):
    problem = Problem(claims, names)
    problem.evaluate(problem.u0)          # warm: models built (and compiled) once
    buffers = {n: b for c in claims for n, _f, _u, b in MARGINS[c]}
    print(f"{','.join(claims)} over {len(names)} columns:", flush=True)
    for label, solver in (('SLSQP (scipy)', solve_from), ('IPOPT (CasADi, L-BFGS)', solve_ipopt)):
        t0 = time.perf_counter()
        res = solver(problem, problem.u0, 30)
        seconds = time.perf_counter() - t0
        violation = max(max(buffers[n] - v, 0.0) for n, v in res['margins'].items())
        print(f'{label:<26} objective {res["distance"] ** 2:.5f}  violation {violation:.1e}  '
              f'evaluations {res["evaluations"]:3d}  {seconds:6.1f} s  ({res["message"]})',
              flush=True)
