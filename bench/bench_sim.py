# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Full 14-DOF three-wheeler: per-call cost of f and its Jacobian, RK4 and Radau real-time factors.

The first run compiles (cold compile time printed); later runs hit the cache. The Radau lines
run ``simulate(method='radau')`` (the same run loop and stop rules as RK4) for 0.2 s from a
roll-rate kick off the 10 m/s trim, the model compiled, against RK4 on the same run.
"""

import time

import numpy as np

from bench.harness import measure, report
from mp3_sim.trim import straight
from mp3_sim.integrators import Layout, RK4
from mp3_sim.model import Model
from mp3_sim.simulate import simulate
from mp3_sim.vehicle_params import load_vehicle


def run(args):
    _per_call(args)
    _methods(args)


def _methods(args):
    """RK4 against Radau through simulate(): 0.2 s from a kicked trim, compiled model."""
    for name, variant in (('mp3', 'full'), ('scooter_2w', 'simplified')):
        model = Model(load_vehicle(name), variant, compiled=True)
        trim = straight(model, 10.0)
        x0 = trim.x.copy()
        x0[model.index('phi_dot')] += 0.05
        for method in ('rk4', 'radau'):
            def once():
                res = simulate(model, 0.2, x0=x0, inputs=tuple(trim.u), method=method,
                               compiled=True, record_every=10)
                assert res.ok(), res.reason
            once()      # compiles or loads the RK4 loop
            med, spread, _ = measure(once, repeat=max(1, args.repeat // 2), min_time=0.0)
            report(f'{name} {variant}: simulate 0.2 s, {method} (compiled)', med, spread,
                   extra=f'real-time factor {0.2 / med:.2f}')


def _per_call(args):
    vehicle = load_vehicle('mp3')
    for compiled in (False, True):
        label = 'compiled C' if compiled else 'virtual machine'
        model = Model(vehicle, 'full', compiled=compiled)
        t0 = time.perf_counter()
        fun = model.functions()
        report(f'mp3 full: build + compile f/lin/outputs ({label})',
               time.perf_counter() - t0)
        trim = straight(model, 20.0)
        x, z, u = trim.x, trim.z, model.full_input(trim.u)
        med, spread, _ = measure(lambda: fun['f'](x, z, u, model.p, 1.0), repeat=args.repeat)
        report(f'mp3 full: f(x, u) per call ({label})', med, spread)
        med, spread, _ = measure(lambda: fun['lin'](x, z, u, model.p, 1.0), repeat=args.repeat)
        report(f'mp3 full: exact Jacobians per call ({label})', med, spread)
        t0 = time.perf_counter()
        integ = RK4(model, chunk=1000, compiled=compiled)
        report(f'mp3 full: build + compile RK4 loop ({label})', time.perf_counter() - t0)
        lay = Layout(model)
        big = lay.pack(np.zeros(lay.npose), x, z)
        steps = np.tile(u, (integ.chunk, 1))
        med, spread, _ = measure(lambda: integ.run_chunk(big, steps, 1e-3),
                                 repeat=args.repeat, min_time=0.5)
        report(f'mp3 full: RK4 1 ms, 1 s of motion ({label})', med, spread,
               extra=f'real-time factor {1.0 / med:.1f}')
