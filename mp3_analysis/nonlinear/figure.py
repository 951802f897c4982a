# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The bifurcation diagram of cycle branches: amplitude against speed (mean, at a throttle).

Steer and roll amplitude of each cycle (solid: stable, dashed: unstable), folds marked, the
l1 law near the Hopf point (dotted), and the steady state at amplitude 0 (solid where all its
roots are stable, dashed where one is not), from the linear sweep.
"""

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from mp3_analysis.modes.sweep import EigenSweep
    from mp3_analysis.nonlinear.cycles import CycleBranch


def steady_stability(sweep: 'EigenSweep') -> tuple[np.ndarray, np.ndarray]:
    """(speeds (k,), stable (k,) bool): every physical root of the steady state stable."""
    worst: dict[float, float] = {}
    for r in sweep.rows():
        worst[r['speed_mps']] = max(worst.get(r['speed_mps'], -math.inf), r['re'])
    speeds = np.array(sorted(worst))
    return speeds, np.array([worst[v] < 0 for v in speeds])


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Index runs [(start, stop)] of equal values of a bool array, overlapping by one."""
    out: list[tuple[int, int]] = []
    start = 0
    for k in range(1, len(mask) + 1):
        if k == len(mask) or mask[k] != mask[start]:
            out.append((start, min(k + 1, len(mask))))
            start = k
    return out


def bifurcation_figure(branches: Sequence['CycleBranch'],
                       steady: tuple[np.ndarray, np.ndarray], title: str) -> 'Figure':
    """Figure with steer and roll amplitude (deg) against speed; returns the matplotlib Figure.

    ``branches``: [:class:`.cycles.CycleBranch`]; ``steady``: :func:`steady_stability`.
    """
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    speeds, stable = steady
    for ax, name, label in zip(axes, ('delta', 'phi'), ('steer', 'roll')):
        for i, j in _runs(stable):
            ax.plot(speeds[i:j], np.zeros(j - i), '-' if stable[i] else '--', color='k',
                    lw=1.5)
        for b in branches:
            v = np.array([b.speed(p) for p in b.points])
            amp = np.degrees([b.amplitude(p, name) for p in b.points])
            ok = np.array([p.stable for p in b.points])
            for i, j in _runs(ok):
                ax.plot(v[i:j], amp[i:j], '-' if ok[i] else '--', color='tab:red', lw=1.8)
            for f in b.folds:
                ax.axvline(b.fold_speed(f), color='tab:orange', lw=0.8, ls=':')
            if b.hopf.dae.kind != 'cruise':
                continue            # the law is in drive force: no line against speed
            h = b.hopf.hopf
            k = b.hopf.dae.index(name)
            dv = np.linspace(0, max(abs(v - b.hopf.speed).max(), 1e-6), 50)
            law = math.degrees(h.amplitude_coefficients()[k]) * np.sqrt(dv)
            ax.plot(b.hopf.speed + h.cycle_side() * dv, law, ':', color='tab:gray', lw=1)
        ax.set_xlabel('speed (m/s)')
        ax.set_ylabel(f'{label} amplitude (deg)')
        ax.grid(alpha=0.3)
    axes[0].set_title(title, fontsize=9)
    axes[1].set_title('solid: stable, dashed: unstable; dotted: l1 law', fontsize=9)
    fig.tight_layout()
    return fig
