# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Validation against Sharp (1971): the standard machine's model-1 eigenvalues, Tables 1-3.

Our simplified two-wheeler (``config/vehicles/sharp_1971.yaml``, linear relaxed tyres) is
linearized in straight running; by mirror symmetry its state matrix splits into an in-plane
block (speed, wheel spins, longitudinal slips) and the out-of-plane block of the states
``v, r, phi, phi_dot, delta, delta_dot`` and the two lateral slips - Sharp's 8th-order
model. Each published eigenvalue is matched to the nearest eigenvalue of that block *of the
same kind* (real for capsize, complex with im > 0 for weave and wobble); no mode labels are
used. The margin of a match is the distance to the second-nearest candidate divided by the
distance to the nearest.

``write_page(out_dir)`` writes the figures (real parts and frequencies against speed, root
locus; published points over our branches) and ``sharp1971.md`` with the table of
differences and the critical speeds. Command line: ``mp3-stability validate-sharp1971 --out
DIR``. Reference numbers: ``config/reference/sharp1971.yaml``.
"""

import csv
import math
import os
from collections.abc import Mapping, Sequence
from typing import Any, cast

import numpy as np
import yaml
from scipy.optimize import brentq
from numpy.typing import ArrayLike, NDArray

from mp3_sim.model import Model
from mp3_sim.trim import straight, sweep as trim_sweep
from mp3_sim.vehicle_params import config_dir, load_vehicle
from mp3_sim.trim import TrimResult

FT = 0.3048
MODES = ('capsize', 'weave', 'wobble')
LATERAL_STATES = ('v', 'r', 'phi', 'phi_dot', 'delta', 'delta_dot', 'rear.slip_y',
                  'front.slip_y')
REAL_TOL = 1e-9


#: the published table: ``'speeds'`` (m/s) and one complex array per mode, all of shape (8,)
Reference = dict[str, NDArray[Any]]
#: speeds (m/s), a list or a 1-D array
Speeds = Sequence[float] | NDArray[np.float64]


def load_reference(path: str | None = None) -> Reference:
    """Return ``{'speeds': (8,) m/s, mode: (8,) complex}`` from the Sharp 1971 tables.

    Examples
    --------
    Sharp's first row (10 ft/s): capsize -3.56 1/s, weave 2.01 +- 1.63j 1/s (unstable):

    >>> ref = load_reference()
    >>> sorted(ref), float(ref['speeds'][0])
    (['capsize', 'speeds', 'weave', 'wobble'], 3.048)
    >>> complex(ref['capsize'][0]), complex(ref['weave'][0])
    ((-3.56+0j), (2.01+1.63j))
    """
    path = path or os.path.join(config_dir(), 'reference', 'sharp1971.yaml')
    with open(path, encoding='utf-8') as fh:
        doc = yaml.safe_load(fh)
    rows = np.array(doc['eigenvalues_model1']['rows'], float)
    return {'speeds': rows[:, 0] * FT, 'capsize': rows[:, 1] + 0j,
            'weave': rows[:, 2] + 1j * rows[:, 3], 'wobble': rows[:, 4] + 1j * rows[:, 5]}


def sharp_model() -> Model:
    """Return the simplified model of ``sharp_1971`` (CasADi virtual machine)."""
    return Model(load_vehicle('sharp_1971'), 'simplified', compiled=False)


def lateral_eigenvalues(model: Model, trim: TrimResult) -> tuple[NDArray[np.complex128], float]:
    """Return ``(eigenvalues, coupling)`` of the out-of-plane block at a straight-running trim.

    ``coupling`` is the largest in-plane/out-of-plane entry of A relative to max|A|: zero by
    mirror symmetry (the split is exact, not an approximation).
    """
    a, _ = model.linearize(trim.x, trim.z, trim.u)
    lat = [model.index(n) for n in LATERAL_STATES]
    lon = [i for i in range(model.nx) if i not in lat]
    coupling = max(np.abs(a[np.ix_(lat, lon)]).max(), np.abs(a[np.ix_(lon, lat)]).max())
    # numpy returns a real array when every eigenvalue is real; the callers read .real, .imag
    # and abs, the same on either dtype
    eigs = cast(NDArray[np.complex128], np.linalg.eigvals(a[np.ix_(lat, lat)]))
    return eigs, float(coupling / np.abs(a).max())


def candidates(eigs: ArrayLike, mode: str) -> NDArray[np.complex128]:
    """Eigenvalues of the kind of ``mode``: real for capsize, complex (im > 0) otherwise."""
    eigs = np.asarray(eigs)
    if mode == 'capsize':
        return eigs[np.abs(eigs.imag) <= REAL_TOL].real + 0j
    return eigs[eigs.imag > REAL_TOL]


def match(eigs: ArrayLike, target: complex, mode: str) -> tuple[complex, float]:
    """Return ``(nearest, margin)``: our eigenvalue of the right kind nearest to ``target``.

    ``margin`` is the distance to the second nearest candidate over that to the nearest.

    Examples
    --------
    A weave is matched among the oscillatory roots only (im > 0), never a real one:

    >>> eigs = [-1.0, -2.0 + 3.0j, -2.0 - 3.0j, -9.0 + 40.0j]
    >>> nearest, margin = match(eigs, -2.5 + 3.2j, 'weave')
    >>> nearest, round(margin, 1)
    ((-2+3j), 69.4)
    >>> match(eigs, -0.5, 'capsize')
    ((-1+0j), inf)
    """
    c = candidates(eigs, mode)
    d = np.abs(c - target)
    order = np.argsort(d)
    margin = d[order[1]] / max(d[order[0]], 1e-12) if c.size > 1 else math.inf
    return complex(c[order[0]]), float(margin)


def compare(model: Model | None = None, ref: Reference | None = None) -> list[dict[str, Any]]:
    """Match every published eigenvalue; return a list of row dicts (one per speed and mode)."""
    model = model or sharp_model()
    ref = ref or load_reference()
    rows = []
    for i, trim in enumerate(trim_sweep(model, ref['speeds'])):
        v = ref['speeds'][i]
        eigs, coupling = lateral_eigenvalues(model, trim)
        for mode in MODES:
            pub = ref[mode][i]
            ours, margin = match(eigs, pub, mode)
            rows.append({'speed_mps': float(v), 'speed_ftps': float(v / FT), 'mode': mode,
                         'published': complex(pub), 'ours': ours, 'margin': margin,
                         'd_re': ours.real - pub.real,
                         'd_freq_rel': (ours.imag / pub.imag - 1) if pub.imag else 0.0,
                         'coupling': coupling, 'converged': bool(trim.converged)})
    return rows


def matched_real_part(model: Model, ref: Reference, mode: str, v: float) -> float:
    """Real part at speed ``v`` of our root matched to the published one interpolated at v."""
    target = np.interp(v, ref['speeds'], ref[mode].real) \
        + 1j * np.interp(v, ref['speeds'], ref[mode].imag)
    eigs, _ = lateral_eigenvalues(model, straight(model, v))
    return match(eigs, target, mode)[0].real


def critical_speeds(model: Model | None = None,
                    ref: Reference | None = None) -> list[tuple[str, float, str]]:
    """Speeds where the matched capsize, weave, wobble roots cross re = 0: [(mode, v, dir)].

    A sign change of the published real part between two table speeds brackets the root of
    our matched root's real part (Brent's method).
    """
    model = model or sharp_model()
    ref = ref or load_reference()
    out = []
    for mode in MODES:
        re = ref[mode].real
        for i in range(len(re) - 1):
            if np.sign(re[i]) == np.sign(re[i + 1]):
                continue
            v = brentq(lambda s: matched_real_part(model, ref, mode, s), ref['speeds'][i],
                       ref['speeds'][i + 1], xtol=1e-8)
            out.append((mode, float(v), 'destabilising' if re[i + 1] > re[i]
                        else 'stabilising'))
    return out


def branches(model: Model, ref: Reference, speeds: Speeds
             ) -> tuple[NDArray[np.float64], dict[str, NDArray[np.complex128]],
                        list[NDArray[np.complex128]]]:
    """Our capsize, weave, wobble branches over ``speeds``: continuation from 10 ft/s.

    Returns ``(speeds, {mode: complex array}, all_eigs)``; each branch starts at the root
    matched to the first published point and follows the nearest root of its kind.
    """
    trims = trim_sweep(model, speeds)
    eigs = [lateral_eigenvalues(model, t)[0] for t in trims]
    out = {}
    for mode in MODES:
        start = np.argmin(np.abs(np.asarray(speeds) - ref['speeds'][0]))
        series: list[Any] = [None] * len(speeds)   # every entry is set below
        series[start] = match(eigs[start], ref[mode][0], mode)[0]
        for rng in (range(start + 1, len(speeds)), range(start - 1, -1, -1)):
            prev = series[start]
            for i in rng:
                series[i] = prev = match(eigs[i], prev, mode)[0]
        out[mode] = np.array(series)
    return np.asarray(speeds), out, eigs


def _figures(out_dir: str, speeds: Speeds, series: Mapping[str, NDArray[np.complex128]],
             eigs: Sequence[NDArray[np.complex128]], ref: Reference) -> list[str]:
    import matplotlib.pyplot as plt
    colours = {'capsize': 'tab:green', 'weave': 'tab:blue', 'wobble': 'tab:red'}
    files = []
    for what, fn, ylabel in (('re', lambda z: z.real, 'real part (1/s)'),
                             ('freq', lambda z: z.imag / (2 * math.pi), 'frequency (Hz)')):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for mode in MODES:
            if what == 'freq' and mode == 'capsize':
                continue
            ax.plot(speeds, fn(series[mode]), color=colours[mode], label=f'{mode} (ours)')
            ax.plot(ref['speeds'], fn(ref[mode]), 'o', mfc='none', color=colours[mode],
                    label=f'{mode} (Sharp 1971)')
        ax.axhline(0.0, color='k', lw=0.5)
        ax.set_xlabel('speed (m/s)')
        ax.set_ylabel(ylabel)
        ax.legend(fontsize=8)
        ax.set_title(f'Sharp 1971 standard machine: {ylabel} against speed')
        files.append(_save(fig, out_dir, f'sharp1971_{what}'))
    fig, ax = plt.subplots(figsize=(7, 5))
    allv = np.concatenate(eigs)
    ax.plot(allv.real, np.abs(allv.imag), '.', color='0.75', ms=3, label='all lateral roots')
    for mode in MODES:
        ax.plot(series[mode].real, np.abs(series[mode].imag), color=colours[mode], label=mode)
        ax.plot(ref[mode].real, np.abs(ref[mode].imag), 'o', mfc='none', color=colours[mode])
    ax.axvline(0.0, color='k', lw=0.5)
    ax.set_xlim(-15, 5)
    ax.set_xlabel('real part (1/s)')
    ax.set_ylabel('imaginary part (rad/s)')
    ax.legend(fontsize=8)
    ax.set_title('root locus 1-50 m/s; circles: Sharp 1971 Tables 1-3, 10-160 ft/s')
    files.append(_save(fig, out_dir, 'sharp1971_root_locus'))
    return files


def _save(fig: Any, out_dir: str, stem: str) -> str:
    import matplotlib.pyplot as plt
    path = os.path.join(out_dir, f'{stem}.png')
    fig.savefig(path, dpi=110, bbox_inches='tight')
    plt.close(fig)
    return os.path.basename(path)


def markdown(rows: Sequence[Mapping[str, Any]], crit: Sequence[tuple[str, float, str]],
             figures: Sequence[str]) -> str:
    """Return the Markdown section: table of differences, worst per mode, critical speeds."""
    lines = ['## Validation: Sharp (1971) standard machine', '',
             'Simplified two-wheeler with linear relaxed tyres (`sharp_1971`) against Sharp, '
             'J. Mech. Eng. Sci. 13(5) 1971, Tables 1-3 (model 1). Matching: nearest root of '
             'the right kind in the out-of-plane block; margin = 2nd-nearest / nearest '
             'distance.', '',
             '| u (ft/s) | mode | Sharp 1971 | ours | d re (1/s) | d freq (%) | margin |',
             '|---|---|---|---|---|---|---|']
    for r in rows:
        lines.append(f"| {r['speed_ftps']:.0f} | {r['mode']} | {_fmt(r['published'])} | "
                     f"{_fmt(r['ours'])} | {r['d_re']:+.3f} | {100 * r['d_freq_rel']:+.2f} | "
                     f"{r['margin']:.0f} |")
    lines += ['', '| mode | worst d re (1/s) | worst d freq (%) |', '|---|---|---|']
    for mode in MODES:
        sel = [r for r in rows if r['mode'] == mode]
        lines.append(f"| {mode} | {max(abs(r['d_re']) for r in sel):.3f} | "
                     f"{100 * max(abs(r['d_freq_rel']) for r in sel):.2f} |")
    lines += ['', 'Critical speeds (matched roots, Brent): '
              + '; '.join(f'{m} {d} at {v:.3f} m/s ({v / FT:.1f} ft/s)' for m, v, d in crit),
              ''] + [f'![{f}]({f})' for f in figures]
    return '\n'.join(lines) + '\n'


def _fmt(z: complex) -> str:
    return f'{z.real:+.3f}' if abs(z.imag) < REAL_TOL else f'{z.real:+.3f} {z.imag:+.3f}j'


def _write_csv(out_dir: str, rows: Sequence[Mapping[str, Any]], speeds: Speeds,
               series: Mapping[str, NDArray[np.complex128]], ref: Reference) -> None:
    """CSV files behind the table (matched pairs) and the figures (our branches)."""
    with open(os.path.join(out_dir, 'sharp1971_table.csv'), 'w', newline='') as fh:
        w = csv.writer(fh)
        w.writerow(['speed_ftps', 'speed_mps', 'mode', 're_published', 'im_published',
                    're_ours', 'im_ours', 'd_re', 'd_freq_rel', 'margin'])
        for r in rows:
            w.writerow([r['speed_ftps'], r['speed_mps'], r['mode'], r['published'].real,
                        r['published'].imag, r['ours'].real, r['ours'].imag, r['d_re'],
                        r['d_freq_rel'], r['margin']])
    _write_figure_csvs(out_dir, speeds, series, ref)


def _write_figure_csvs(out_dir: str, speeds: Speeds,
                       series: Mapping[str, NDArray[np.complex128]], ref: Reference) -> None:
    """One CSV behind each figure: our branches and the published points, long format."""
    columns = {'sharp1971_re': ('re_per_s', lambda z: z.real),
               'sharp1971_freq': ('freq_hz', lambda z: z.imag / (2 * math.pi)),
               'sharp1971_root_locus': ('re_per_s,im_rad_per_s',
                                        lambda z: f'{z.real!r},{z.imag!r}')}
    for stem, (header, value) in columns.items():
        with open(os.path.join(out_dir, f'{stem}.csv'), 'w', newline='') as fh:
            fh.write(f'source,speed_mps,mode,{header}\n')
            for mode in MODES:
                for source, grid, roots in (('ours', speeds, series[mode]),
                                            ('sharp1971', ref['speeds'], ref[mode])):
                    for v, z in zip(grid, roots):
                        fh.write(f'{source},{v!r},{mode},{value(z)}\n')


def write_page(out_dir: str, speeds: Speeds | None = None) -> str:
    """Compute, write figures, CSV and ``sharp1971.md`` into ``out_dir``; return the Markdown."""
    import matplotlib
    matplotlib.use('Agg')
    os.makedirs(out_dir, exist_ok=True)
    model, ref = sharp_model(), load_reference()
    rows = compare(model, ref)
    crit = critical_speeds(model, ref)
    grid = list(np.arange(1.0, 50.0 + 1e-9, 0.5)) if speeds is None else list(speeds)
    sp, series, eigs = branches(model, ref, grid)
    text = markdown(rows, crit, _figures(out_dir, sp, series, eigs, ref))
    _write_csv(out_dir, rows, sp, series, ref)
    with open(os.path.join(out_dir, 'sharp1971.md'), 'w', encoding='utf-8') as fh:
        fh.write(text)
    return text


def study_page(st: Any) -> tuple[str, str]:
    """Report page of the study: the tyred two-wheeler proven on Sharp (1971) Tables 1-3.

    Writes its figures and CSV files beside the study's (``st.out``); returns
    ``(title, markdown)``. The quick study uses a coarser speed grid.
    """
    speeds = None if not st.quick else [1.0 + 2.0 * i for i in range(25)]
    text = write_page(st.out, speeds)
    body = text.split('\n', 1)[1] if text.startswith('## ') else text
    return 'Validation: Sharp (1971) standard machine', body
