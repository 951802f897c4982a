# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Tornado figures: the ten largest range-scaled effects on each critical speed."""

import os
from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)

TOP = 10


def tornado(rows: Sequence[Mapping[str, Any]], path: str, *, top: int = TOP) -> str:
    """Draw the ``top`` largest |dv*/dp x (high - low)| of one critical speed into ``path``.

    ``rows`` are the critical rows of one crossing (:func:`.analysis.critical_rows`); a bar is
    the change of the critical speed (m/s) across the parameter's whole range, to first order.
    """
    rows = sorted(rows, key=lambda r: abs(r['dv_scaled']), reverse=True)[:top][::-1]
    head = rows[-1]
    fig, ax = plt.subplots(figsize=(7.0, 0.45 * len(rows) + 1.4))
    values = [r['dv_scaled'] for r in rows]
    ax.barh(range(len(rows)), values,
            color=['tab:red' if v > 0 else 'tab:blue' for v in values])
    ax.set_yticks(range(len(rows)), [r['parameter'] for r in rows], fontsize=8)
    ax.axvline(0.0, color='k', lw=0.8)
    ax.set_xlabel('change of the critical speed over the parameter range, dv*/dp (high - low)'
                  ' (m/s)', fontsize=8)
    where = 'straight' if head['radius_m'] == float('inf') else f"R = {head['radius_m']:g} m"
    ax.set_title(f"{head['vehicle']} {head['model']}, {where}: {head['mode']} "
                 f"{head['direction']} at {head['speed_mps']:.2f} m/s", fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path) or '.', exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def tornado_figures(critical: Sequence[Mapping[str, Any]], folder: str) -> list[str]:
    """One tornado per critical speed of ``critical`` rows; return the file paths."""
    groups: dict[tuple[Any, ...], list[Mapping[str, Any]]] = {}
    for r in critical:
        groups.setdefault((r['vehicle'], r['model'], r['radius_m'], r['mode'], r['direction'],
                           r['speed_mps']), []).append(r)
    paths = []
    for (veh, model, radius, mode, direction, speed), rows in groups.items():
        tag = 'straight' if radius == float('inf') else f'R{radius:g}'
        name = f'tornado_{veh}_{model}_{tag}_{mode}_{direction}_{speed:.2f}.png'
        paths.append(tornado(rows, os.path.join(folder, name)))
    return paths
