# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Parameters as inputs: the robustness study's cost per sample, before and after (issue 19).

One sample = :func:`mp3_analysis.robustness.evaluate.run_sample` for mp3 and scooter_2w (7 eigen
sweeps, the conclusion checks) with a new rider mass and steering damping. Three ways, timed
alternately within each repeat so that the shared machine's load hits all alike; the figure is
the median over the repeats:

* ``before``: what every sample paid before issue 19, emulated in this process: a symbolic
  rebuild of every model (the structure was found by hashing the built f), the vehicle and
  tyre files parsed again, the CasADi virtual machine (the study's old default);
* ``after, virtual machine``: a known structure costs no rebuild and no parse;
* ``after, compiled``: the same with the compiled libraries of the cache (the new default when
  a C compiler exists; compiled once per structure, never per sample).
"""

import contextlib
import dataclasses
import hashlib
import statistics
import time

import numpy as np

from bench.harness import report
from mp3_analysis.robustness.evaluate import Task, run_sample
from mp3_sim import model as model_module
from mp3_sim.vehicle_model import build_model
from mp3_sim import yaml_io


def _tasks(n, seed, compiled):
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        mass, damping = 60.0 + 35.0 * rng.random(), 0.5 + 1.5 * rng.random()
        ov = {'rider.mass': mass, 'steering.damping': damping}
        out.append(Task(i, ('rider.mass', 'steering.damping'), (mass, damping),
                        {'mp3': dict(ov), 'scooter_2w': dict(ov)}, compiled=compiled))
    return out


def _rebuilding_definition(vehicle, variant, tyres):
    """Look up the structure as before issue 19: build the model, then hash its f."""
    definition = build_model(vehicle, variant, tyres)
    key = hashlib.sha256(definition.f.serialize().encode()).hexdigest()
    return model_module._DEFINITIONS.setdefault(key, definition)


@contextlib.contextmanager
def _before():
    saved = model_module._definition
    model_module._definition = _rebuilding_definition
    yaml_io._parsed.cache_clear()
    try:
        yield
    finally:
        model_module._definition = saved


def _sample_seconds(task, old):
    with (_before() if old else contextlib.nullcontext()):
        if old:     # every file parse of the sample happens again, as before
            yaml_io._parsed.cache_clear()
        t0 = time.perf_counter()
        row = run_sample(task)
        seconds = time.perf_counter() - t0
    if row['status'] != 'ok':
        raise RuntimeError(f'bench sample failed: {row["error"]}')
    return seconds


def run(args):
    repeat = max(3, min(args.repeat, 7))
    ways = (('before (rebuild, parse, virtual machine)', False, True),
            ('after, virtual machine', False, False),
            ('after, compiled', True, False))
    for _label, compiled, old in ways:             # warm: structures built and compiled
        _sample_seconds(_tasks(1, 97, compiled)[0], old)
    times = {label: [] for label, _c, _o in ways}
    for k in range(repeat):
        for label, compiled, old in ways:
            task = dataclasses.replace(_tasks(1, 1000 + k, compiled)[0], sample=k)
            times[label].append(_sample_seconds(task, old))
    med = {label: statistics.median(t) for label, t in times.items()}
    for label, t in times.items():
        q = statistics.quantiles(t, n=4)
        report(f'robustness sample, {label}', med[label], (q[0], q[2]))
    base = med[ways[0][0]]
    for label, _c, _o in ways[1:]:
        print(f'{"speed-up " + label:<48} {base / med[label]:.2f}x per sample', flush=True)
