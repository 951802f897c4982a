# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's figures: steady turns, eigenvalues per mode, root loci, mode shapes.

Figs. 4-5 (steady turns), Figs. 6-13 (eigenvalues against speed, one curve per mode over the
grey branches), root loci and mode-shape phasors. Each figure is a PNG with the CSV of its
data beside it.

Figures stay under 3000 px on a side (at most 10 x 8 in at 110 dpi, labels inside the axes).
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.modes import MAIN
from mp3_analysis.study.sweeps import VEHICLES, Overrides, Study

if TYPE_CHECKING:      # matplotlib loads when a figure is drawn
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

COLORS = {'capsize': 'tab:green', 'weave': 'tab:blue', 'wobble': 'tab:red'}
DPI = 110
EIGEN_FIELDS = ['vehicle', 'model', 'radius_m', 'overrides', 'speed_mps', 'mode', 'branch',
                're', 'im', 'freq_hz', 'damping_ratio', 'converged', 'residual']


def save(st: Study, fig: Figure, stem: str, caption: str, rows: Sequence[Mapping[str, Any]],
         fields: Sequence[str]) -> None:
    """Write ``stem``.png and ``stem``.csv into the study folder and list the figure."""
    import matplotlib.pyplot as plt
    fig.savefig(os.path.join(st.out, f'{stem}.png'), dpi=DPI, bbox_inches='tight')
    plt.close(fig)
    with open(os.path.join(st.out, f'{stem}.csv'), 'w', newline='') as fh:
        w = csv.writer(fh, lineterminator='\n')
        w.writerow(fields)
        for r in rows:
            w.writerow([r.get(k, '') for k in fields])
    st.figures.append((f'{stem}.png', caption))


def _where(radius: float) -> str:
    return 'straight running' if math.isinf(radius) else f'R = {radius:g} m'


def _radius_field(radius: float) -> float | str:
    return 'inf' if math.isinf(radius) else radius


def turn_states(st: Study, variant: str = 'simplified') -> None:
    """Figs. 4-5: roll and steer, and steering torque, against speed at R = 13 m."""
    import matplotlib.pyplot as plt
    rows = []
    speeds: list[float] = []
    fig4, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    fig5, b1 = plt.subplots(figsize=(5.5, 3.8))
    for (name, label), style in zip(VEHICLES, ('-', '--')):
        trims = st.trims(name, variant, 13.0)
        v = [t.speed for t in trims if t.converged]
        r = [t.row() for t in trims if t.converged]
        a1.plot(v, [-math.degrees(x['roll_rad']) for x in r], style, label=label)
        a2.plot(v, [math.degrees(x['steer_rad']) for x in r], style, label=label)
        b1.plot(v, [x['steering_torque_nm'] for x in r], style, label=label)
        if variant == 'simplified':
            _driver_points(st, name, label, a1, a2, b1)
        for t in trims:
            speeds.append(t.speed)
            rows.append(dict(vehicle=name, model=variant, radius_m=13.0,
                             speed_mps=t.speed, converged=t.converged, **t.row()))
    vv = np.linspace(min(speeds), max(speeds))
    g = st.gravity('mp3')
    a1.plot(vv, np.degrees(np.arctan(vv ** 2 / (g * 13.0))), ':', color='grey',
            label='atan(v²/gR)')
    a1.set(xlabel='speed (m/s)', ylabel='lean into the turn (deg)', title='roll')
    a2.set(xlabel='speed (m/s)', ylabel='steer (deg)', title='steer')
    b1.set(xlabel='speed (m/s)', ylabel='steering torque (N m)',
           title=f'steering torque, R = 13 m ({st.label(variant)})')
    for ax in (a1, a2, b1):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig4.suptitle(f'Fig. 4 - steady left turn R = 13 m, {st.label(variant)}')
    fields = ['vehicle', 'model', 'radius_m', 'speed_mps', 'converged', 'roll_rad',
              'steer_rad', 'steering_torque_nm', 'drive_force_n', 'pitch_rad',
              'yaw_rate_rps', 'residual']
    sfx = '' if variant == 'simplified' else '_full'
    save(st, fig4, f'fig04_roll_steer_R13{sfx}',
         f'Fig. 4{sfx}: roll and steer vs speed, R = 13 m', rows, fields)
    save(st, fig5, f'fig05_steering_torque_R13{sfx}',
         f'Fig. 5{sfx}: steering torque vs speed, R = 13 m', rows, fields)


def _driver_points(st: Study, name: str, label: str, a1: Axes, a2: Axes, b1: Axes) -> None:
    """Mark the virtual driver's samples on Figs. 4-5."""
    drv = st.driver_method(name)
    if not drv:
        return
    dv = [d['speed_mps'] for d in drv]
    mk: dict[str, Any] = dict(marker='o', ls='none', ms=4, mfc='none')
    a1.plot(dv, [-math.degrees(d['roll_rad_driver']) for d in drv], **mk,
            label=f'{label}, virtual driver')
    a2.plot(dv, [math.degrees(d['steer_rad_driver']) for d in drv], **mk,
            label=f'{label}, virtual driver')
    b1.plot(dv, [d['steering_torque_nm_driver'] for d in drv], **mk,
            label=f'{label}, virtual driver')


def eigen_rows(st: Study, name: str, variant: str, radius: float, overrides: Overrides
               ) -> list[dict[str, Any]]:
    """CSV rows of one sweep (every real root and pair, with its branch)."""
    sw = st.eigen(name, variant, radius, overrides)
    return [dict(vehicle=name, model=variant, radius_m=_radius_field(radius),
                 overrides=';'.join(overrides or []), **r) for r in sw.rows()]


def eigen_pair(st: Study, numbers: tuple[str, str], radius: float, variant: str,
               title: tuple[str, str], *, overrides_3w: Overrides = None) -> None:
    """Real parts and frequencies against speed, one curve per *mode* (docs/numerics.md).

    Each of capsize, weave and wobble is drawn on the root that is that mode at each speed,
    so a curve labelled weave is the weave wherever it spans; every branch (eigenvalue
    continuity) is drawn thin and grey underneath. Where a mode changes branch (x), appears
    or vanishes (|) or its root merges or splits (o), the curve is marked.
    """
    import matplotlib.pyplot as plt
    rows = []
    fig_re, ax_re = plt.subplots(figsize=(6.5, 4.2))
    fig_im, ax_im = plt.subplots(figsize=(6.5, 4.2))
    for (name, label), style in zip(VEHICLES, ('-', '--')):
        ov = overrides_3w if name == 'mp3' else None
        sw = st.eigen(name, variant, radius, ov)
        rows += eigen_rows(st, name, variant, radius, ov)
        _branches_grey(sw, ax_re, ax_im, style)
        for mode in MAIN:
            z = sw.mode_series(mode)
            kw: dict[str, Any] = dict(color=COLORS[mode], label=f'{mode}, {label}', lw=1.6)
            ax_re.plot(sw.speeds, z.real, style, **kw)
            ax_im.plot(sw.speeds, z.imag / (2 * math.pi), style, **kw)
        _mark_events(sw, ax_re, ax_im)
    ax_re.axhline(0, color='k', lw=0.8)
    where = _where(radius)
    ax_re.set(xlabel='speed (m/s)', ylabel='real part (1/s)',
              title=f'{title[0]}: real parts, {where}, {st.label(variant)}')
    ax_im.set(xlabel='speed (m/s)', ylabel='frequency (Hz)',
              title=f'{title[1]}: frequencies, {where}, {st.label(variant)}')
    main = [r for r in rows if r['mode'] in MAIN]
    ax_re.set_ylim(max(min(min(r['re'] for r in main), -1) - 1, -25),
                   max(max(r['re'] for r in main), 1) + 1)
    ax_im.set_ylim(0, 1.15 * max(max(r['freq_hz'] for r in main), 1))
    for ax in (ax_re, ax_im):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    ref = f'{where}, {st.label(variant)}'
    save(st, fig_re, f'fig{numbers[0]}_real', f'{title[0]}: real parts, {ref}', rows,
         EIGEN_FIELDS)
    save(st, fig_im, f'fig{numbers[1]}_imag', f'{title[1]}: frequencies, {ref}', rows,
         EIGEN_FIELDS)


def _branches_grey(sw: EigenSweep, ax_re: Axes, ax_im: Axes, style: str) -> None:
    """Every branch but the stiff constraints, thin and grey (eigenvalue continuity)."""
    lam = sw.branches.grid(sw.branches.lam)
    for i in range(lam.shape[0]):
        if np.all(sw.labels[i] == 'constraint') or np.all(lam[i].imag < 0):
            continue
        z = np.where(lam[i].imag < 0, np.conj(lam[i]), lam[i])
        kw: dict[str, Any] = dict(color='0.8', lw=0.5, zorder=0)
        ax_re.plot(sw.speeds, z.real, style, **kw)
        ax_im.plot(sw.speeds, z.imag / (2 * math.pi), style, **kw)


def _mark_events(sw: EigenSweep, ax_re: Axes, ax_im: Axes) -> None:
    """Mark where a main mode changes branch (x), appears or vanishes (|), merges/splits (o)."""
    markers = {'exchange': 'x', 'appear': '|', 'vanish': '|', 'merge': 'o', 'split': 'o'}
    for ev in sw.events:
        modes = [m for m in ev['modes'].split(';') if m in MAIN]
        if ev['kind'] not in markers or not modes:
            continue
        hz = ev['im'] / (2 * math.pi)
        mk: dict[str, Any] = dict(marker=markers[ev['kind']], ms=6, mfc='none',
                                  color=COLORS[modes[0]], ls='none')
        ax_re.plot([ev['speed_mps']], [ev['re']], **mk)
        ax_im.plot([ev['speed_mps']], [hz], **mk)


def root_locus(st: Study, stem: str, radius: float, variant: str, *,
               overrides_3w: Overrides = None) -> None:
    """Root loci of both vehicles: real against imaginary part, speed as a colour scale."""
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), sharey=True)
    rows = []
    sc = None
    for ax, (name, label) in zip(axes, VEHICLES):
        ov = overrides_3w if name == 'mp3' else None
        sw = st.eigen(name, variant, radius, ov)
        rows += eigen_rows(st, name, variant, radius, ov)
        lam = sw.branches.grid(sw.branches.lam)
        for i in range(lam.shape[0]):          # every root, speed as colour
            if np.all(sw.labels[i] == 'constraint'):
                continue
            sc = ax.scatter(lam[i].real, lam[i].imag, c=sw.speeds, s=1.5, cmap='viridis',
                            vmin=sw.speeds[0], vmax=sw.speeds[-1])
        for mode in MAIN:                      # the modes, on whichever root carries them
            z = sw.mode_series(mode)
            ax.plot(z.real, z.imag, color=COLORS[mode], lw=1.0, label=mode)
        ax.axvline(0, color='k', lw=0.8)
        ax.set(xlim=(-30, 10), xlabel='real part (1/s)', title=f'{label}')
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc='upper left')
    wob = [r['im'] for r in rows if r['mode'] == 'wobble']
    axes[0].set(ylim=(0, 1.2 * max(wob + [10.0])), ylabel='imaginary part (rad/s)')
    if sc is not None:          # None only when every root is a stiff constraint
        fig.colorbar(sc, ax=list(axes), label='speed (m/s)')
    ref = f'{_where(radius)}, {st.label(variant)}' + (
        ' (mp3 steering damping 2x)' if overrides_3w else '')
    fig.suptitle(f'Root loci, {ref}', fontsize=10)
    save(st, fig, stem, f'Root loci: {ref}', rows, EIGEN_FIELDS)


SHAPE_COMPONENTS = (('roll', 'phi', False), ('steer', 'delta', False), ('yaw', 'r', True),
                    ('lateral / wheelbase', 'v', True), ('four-link tilt', 'beta', False))


def shape_components(model: Model, lam: complex, vec: NDArray[np.complex128]
                     ) -> dict[str, complex]:
    """Complex displacement amplitudes of roll, steer, yaw, lateral/wb and four-link tilt."""
    names = model.state_names
    out = {}
    for label, state, is_rate in SHAPE_COMPONENTS:
        if state in names:
            z = complex(vec[names.index(state)])
            if is_rate:
                z = z / lam
            if state == 'v':
                z = z / float(model.vehicle.get('wheelbase'))
            out[label] = z
    return out


def mode_shapes(st: Study, speed: float = 20.0, *, variant: str = 'simplified') -> None:
    """Phasor diagrams of weave and wobble (relative to the largest component)."""
    import matplotlib.pyplot as plt
    rows = []
    fig, axes = plt.subplots(2, 2, figsize=(8.5, 8), subplot_kw={'projection': 'polar'})
    colors = dict(zip([c[0] for c in SHAPE_COMPONENTS],
                      ('tab:blue', 'tab:red', 'tab:green', 'tab:orange', 'tab:purple')))
    for i, (name, label) in enumerate(VEHICLES):
        sw = st.eigen(name, variant, math.inf)
        k = int(np.argmin(np.abs(sw.speeds - speed)))
        m = st.model(name, variant)
        for j, mode in enumerate(('weave', 'wobble')):
            ax = axes[i][j]
            b = int(sw.carrier(mode)[k])
            if b < 0:
                ax.set_title(f'{mode}: none, {label}', fontsize=9)
                continue
            snap = sw.branches.snapshots[sw.branches.on_grid[k]]
            r = sw.branches.root[b, sw.branches.on_grid[k]]
            lam, vec = snap.lam[r], snap.vec[:, r]
            if lam.imag < 0:
                lam, vec = np.conj(lam), np.conj(vec)
            comp = shape_components(m, lam, vec)
            ref = max(comp.values(), key=abs)
            for cname, c in comp.items():
                z = c / ref if abs(ref) > 0 else 0j
                ax.annotate('', xy=(np.angle(z), abs(z)), xytext=(0, 0),
                            arrowprops=dict(arrowstyle='->', color=colors[cname], lw=1.5))
                ax.plot([], [], color=colors[cname], label=cname)
                rows.append(dict(vehicle=name, model=variant, speed_mps=float(sw.speeds[k]),
                                 mode=mode, branch=b, component=cname, magnitude=abs(z),
                                 phase_deg=math.degrees(np.angle(z))))
            ax.set_ylim(0, 1.05)
            ax.set_title(f'{mode}, {label}\n{sw.speeds[k]:g} m/s, '
                         f'{lam.imag / 2 / math.pi:.2f} Hz, re {lam.real:.2f} 1/s', fontsize=9)
            ax.legend(fontsize=7, loc='upper left', bbox_to_anchor=(0.95, 1.05))
    fig.suptitle(f'Mode shapes (phasors of displacement amplitudes, relative to the largest), '
                 f'{st.label(variant)}', fontsize=10)
    fig.tight_layout()
    save(st, fig, f'mode_shapes_{variant}_{int(speed)}mps',
         f'Mode shapes (phasors) at {speed:g} m/s, {st.label(variant)}', rows,
         ['vehicle', 'model', 'speed_mps', 'mode', 'branch', 'component', 'magnitude',
          'phase_deg'])
