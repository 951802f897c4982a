# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's sensitivity page: tornado figures for the paper's critical speeds.

For mp3 and scooter_2w (simplified model, straight running: the study's own sweeps, reused),
every critical speed of a named branch gets dv*/dp x (high - low) for every ranged key and a
tornado figure of the ten largest, written to ``<study folder>/sensitivity/``.
"""

import math
import os
from typing import Any

from mp3_analysis.cli.common import write_rows
from mp3_analysis.sensitivity.analysis import CRITICAL_FIELDS, critical_rows
from mp3_analysis.sensitivity.figures import tornado_figures
from mp3_analysis.sensitivity.keys import data_jacobian, select_ranges
from mp3_analysis.study import Study

VEHICLES = ('mp3', 'scooter_2w')


def study_page(st: Study) -> tuple[str, str]:
    """Return ``(title, markdown)`` of the sensitivity page of the study ``st``."""
    folder = os.path.join(st.out, 'sensitivity')
    os.makedirs(folder, exist_ok=True)
    rows: list[dict[str, Any]] = []
    for name in VEHICLES:
        sweep = st.eigen(name, 'simplified', math.inf)
        keys = data_jacobian(sweep.model, select_ranges(sweep.model.vehicle))
        rows += critical_rows(sweep, keys)
    with open(os.path.join(folder, 'critical.csv'), 'w', encoding='utf-8') as fh:
        write_rows(rows, CRITICAL_FIELDS, 'csv', stream=fh)
    paths = tornado_figures(rows, folder)
    lines = ['Exact first derivatives of each critical speed of the simplified models (straight '
             'running) with respect to every ranged parameter of the vehicle files, from the '
             "left and right eigenvectors and the steady state's implicit-function derivative "
             '(`mp3-stability sensitivity`). A bar is dv*/dp x (high - low): the change of the '
             'critical speed across the parameter\'s whole range, to first order. All rows: '
             '[sensitivity/critical.csv](sensitivity/critical.csv).', '',
             '| vehicle | critical speed | three largest effects (m/s over the range) |',
             '|---|---|---|']
    groups: dict[tuple[Any, ...], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r['vehicle'], r['mode'], r['direction'], r['speed_mps']),
                          []).append(r)
    for (veh, mode, direction, speed), rs in groups.items():
        top = sorted(rs, key=lambda r: -abs(r['dv_scaled']))[:3]
        lines.append(f'| {veh} | {mode} {direction} at {speed:.2f} m/s | ' + ', '.join(
            f"`{r['parameter']}` {r['dv_scaled']:+.2f}" for r in top) + ' |')
    lines.append('')
    for path in paths:
        rel = os.path.relpath(path, st.out)
        lines += [f'![{os.path.basename(path)}]({rel})', '']
    return 'Which numbers decide the critical speeds (exact sensitivities)', '\n'.join(lines)
