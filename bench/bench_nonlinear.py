# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Nonlinear tools: l1 at the mp3 wobble crossing, a 30-point limit-cycle branch (issue 20).

Issue 20 asks for a 30-point limit-cycle branch of the simplified three-wheeler in under a
minute on this machine. The branch (collocation, 40 elements of degree 4, pseudo-arclength
from the Hopf point) evaluates the collocation points with the compiled model functions (the
Model's own library, compiled once per cache and not timed); the VM line is for comparison.
Medians of a few repeats on a shared machine.
"""

import math

from bench.harness import measure, report
from mp3_analysis.nonlinear.cycles import cycle_branch
from mp3_analysis.nonlinear.throttle import throttle_point
from mp3_analysis.nonlinear.vehicle import hopf_point
from mp3_sim.codegen import compiler
from mp3_sim.model import Model
from mp3_sim.trim import sweep
from mp3_sim.vehicle_params import load_vehicle

WOBBLE = 44.6385     # m/s, simplified mp3 (EigenSweep crossing)


def run(args):
    vehicle = load_vehicle('mp3')
    model = Model(vehicle, 'simplified', compiled=False)
    trim = sweep(model, [WOBBLE])[0]
    repeat = max(3, args.repeat // 2)
    last = []

    def keep(value):
        last[:] = [value]
        return value
    med, spread, _ = measure(lambda: keep(hopf_point(model, trim,
                                                     omega_guess=2 * math.pi * 7.76)),
                             repeat=repeat, min_time=0.0)
    hp = last[0]
    report('mp3 simplified wobble: Hopf point, l1 (forms built each time)', med, spread,
           extra=f'l1 = {hp.hopf.l1:.6g}, {hp.hopf.verdict}')
    fast = Model(vehicle, 'simplified', compiled=True) if compiler() else None
    if fast is not None:
        fast.functions()                     # a compile is not part of the branch time
    for label, fm, points in (('compiled model functions', fast, 30), ('VM', None, 5)):
        if label != 'VM' and fast is None:
            continue
        med, spread, _ = measure(lambda fm=fm, n=points: keep(cycle_branch(
            hp, (WOBBLE - 25, WOBBLE + 10), n_points=n, fast_model=fm, ds_max=1.0)),
            repeat=repeat if points == 30 else 1, min_time=0.0)
        br = last[0]
        report(f'mp3 simplified wobble branch, {points} cycles ({label})', med, spread,
               extra=f'{len(br.points)} cycles down to {br.points[-1].a:.1f} m/s')
    # the same wobble at a constant drive force (speed free, the simulator's system): one
    # more state and the drive force as the parameter; its forms are built outside the timing
    tp = throttle_point(hp)
    med, spread, _ = measure(lambda: keep(cycle_branch(
        tp, (WOBBLE - 25, WOBBLE + 10), n_points=5, fast_model=fast, ds_max=1.0)),
        repeat=1, min_time=0.0)
    br = last[0]
    report('mp3 simplified wobble branch at a throttle, 5 cycles '
           f"({'compiled model functions' if fast is not None else 'VM'})", med, spread,
           extra=f'{len(br.points)} cycles, mean speed down to {br.speed(br.points[-1]):.2f} m/s')
