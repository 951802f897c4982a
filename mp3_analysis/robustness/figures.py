# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Figures of a robustness study (matplotlib, Agg): histograms, Sobol bars, scatters.

Each function writes one PNG into the study folder and returns (file name, caption), or None
when there is nothing to draw (every value absent).
"""

import math
import os
from collections.abc import Mapping, Sequence
from typing import Any

import matplotlib
import numpy as np
from numpy.typing import NDArray

from mp3_analysis.robustness import metrics
from mp3_analysis.robustness.space import Parameter
from mp3_analysis.robustness.summary import most_influential

matplotlib.use('Agg')
import matplotlib.pyplot as plt

MAX_PANELS = 12
#: What a figure function returns: (file name, caption), or None when nothing was drawn.
Figure = tuple[str, str] | None
Rows = Sequence[Mapping[str, Any]]


def _values(rows: Rows, column: str) -> NDArray[np.float64]:
    return np.array([r[column] for r in rows if r['status'] == 'ok' and r.get(column) is not None],
                    dtype=float)


def _save(fig: Any, out_dir: str, name: str) -> None:
    fig.savefig(os.path.join(out_dir, name), dpi=100, bbox_inches='tight')
    plt.close(fig)


def critical_histograms(rows: Rows, vehicle: str, out_dir: str) -> Figure:
    """Histograms of the critical speeds of one vehicle: conditions x modes."""
    n_ok = sum(r['status'] == 'ok' for r in rows)
    if not n_ok:
        return None
    fig, axes = plt.subplots(len(metrics.CONDITIONS), len(metrics.MODES), figsize=(11, 8),
                             squeeze=False)
    for i, (where, _radius) in enumerate(metrics.CONDITIONS):
        for j, mode in enumerate(metrics.MODES):
            ax = axes[i][j]
            notes = []
            for (kind, _d), style in zip(metrics.DIRECTIONS, ('bar', 'step')):
                v = _values(rows, f'v_{kind}_{mode}_{where}_{vehicle}')
                notes.append(f'{kind}: {v.size}/{n_ok}')
                if v.size:
                    ax.hist(v, bins=min(20, max(5, int(math.sqrt(v.size)))), histtype=style,
                            alpha=0.7 if style == 'bar' else 1.0, lw=1.5,
                            label=f'turns {kind}')
            ax.set_title(f'{mode}, {where}', fontsize=9)
            ax.text(0.02, 0.95, '\n'.join(notes), transform=ax.transAxes, va='top', fontsize=7)
            if not ax.get_legend_handles_labels()[0]:
                ax.text(0.5, 0.5, 'no crossing on the grid', transform=ax.transAxes,
                        ha='center', va='center', fontsize=8, color='grey')
                ax.set_xticks([])
                ax.set_yticks([])
            ax.set_xlabel('speed (m/s)', fontsize=8)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=7, loc='upper right')
    fig.suptitle(f'{vehicle}: critical speeds over {n_ok} samples (count = samples with a '
                 'crossing on the grid)', fontsize=10)
    fig.tight_layout()
    name = f'critical_{vehicle}.png'
    _save(fig, out_dir, name)
    return name, f'{vehicle}: histograms of the critical speeds'


def sobol_bars(sobol_table: Rows, outputs: Sequence[str], out_dir: str, stem: str,
               title: str) -> Figure:
    """S1 and ST (95 % intervals) per parameter, one panel per output (at most 12)."""
    outputs = [o for o in outputs if any(r['output'] == o for r in sobol_table)][:MAX_PANELS]
    if not outputs:
        return None
    ncol = min(3, len(outputs))
    nrow = math.ceil(len(outputs) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 0.6 + 2.6 * nrow), squeeze=False)
    for k, out in enumerate(outputs):
        ax = axes[k // ncol][k % ncol]
        rs = [r for r in sobol_table if r['output'] == out]
        y = np.arange(len(rs))
        ax.barh(y - 0.2, [r['S1'] for r in rs], 0.4, xerr=[r['S1_conf'] for r in rs],
                label='S1')
        ax.barh(y + 0.2, [r['ST'] for r in rs], 0.4, xerr=[r['ST_conf'] for r in rs],
                label='ST')
        ax.set_yticks(y, [r['parameter'] for r in rs], fontsize=7)
        ax.set_title(out, fontsize=8)
        ax.axvline(0, color='k', lw=0.6)
        ax.legend(fontsize=7)
    for k in range(len(outputs), nrow * ncol):
        axes[k // ncol][k % ncol].axis('off')
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    name = f'{stem}.png'
    _save(fig, out_dir, name)
    return name, title


def influence_scatter(rows: Rows, params: Sequence[Parameter], vehicle: str, out_dir: str,
                      sobol_table: Rows | None = None) -> Figure:
    """Each critical speed of a vehicle against its most influential parameter."""
    cols = [c for c in metrics.critical_columns([vehicle]) if _values(rows, c).size >= 3]
    if not cols:
        return None
    cols = cols[:MAX_PANELS]
    ncol = min(3, len(cols))
    nrow = math.ceil(len(cols) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 0.6 + 3.0 * nrow), squeeze=False)
    for k, col in enumerate(cols):
        ax = axes[k // ncol][k % ncol]
        name = most_influential(rows, params, col, sobol_table)
        ok = [r for r in rows if r['status'] == 'ok' and r.get(col) is not None]
        if name is not None:
            ax.plot([r[name] for r in ok], [r[col] for r in ok], 'o', ms=3, alpha=0.6)
        unit = next((p.unit for p in params if p.name == name), '')
        ax.set(xlabel=f'{name} ({unit})' if unit else str(name), ylabel='m/s')
        ax.set_title(col, fontsize=8)
    for k in range(len(cols), nrow * ncol):
        axes[k // ncol][k % ncol].axis('off')
    fig.suptitle(f'{vehicle}: critical speeds against their most influential parameter',
                 fontsize=10)
    fig.tight_layout()
    fname = f'scatter_{vehicle}.png'
    _save(fig, out_dir, fname)
    return fname, f'{vehicle}: critical speeds against the most influential parameter'
