# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""3D outputs per state: the frame tree (Model.body_poses, VM) and the MCAP 3D channels."""

import os
import tempfile

from bench.harness import measure, report


def run(args):
    from mp3_analysis.recording.mcap_log import McapLogger
    from mp3_analysis.recording.visual import VisualRecorder
    from mp3_sim.model import Model
    from mp3_sim.vehicle_params import load_vehicle
    from mp3_sim.visual import body_transforms, reference_state

    for variant in ('full', 'simplified'):
        model = Model(load_vehicle('mp3'), variant, compiled=False)
        state = reference_state(model)
        body_transforms(model, state)
        med, spread, _n = measure(lambda: body_transforms(model, state), repeat=args.repeat,
                                  min_time=0.3)
        report(f'frame tree mp3 {variant} (15 bodies)', med, spread,
               extra=f'{1 / med:,.0f} states/s')
    tmp = tempfile.mkdtemp(prefix='mp3_bench_visual_')
    path = os.path.join(tmp, 'bench.mcap')
    batch = 200

    def write():
        with McapLogger(path) as log:
            rec = VisualRecorder(log, model)
            for i in range(batch):
                rec.write(state, 1_000_000 * i)

    med, spread, _n = measure(write, repeat=args.repeat, min_time=0.5)
    report(f'MCAP 3D channels, {batch} states (mp3 simplified)', med / batch,
           (spread[0] / batch, spread[1] / batch), extra='/tf, plots, scene at 1 Hz')
    os.remove(path)
    os.rmdir(tmp)
