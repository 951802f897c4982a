# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""`mp3-stability tyre FILE ...`: steady-state tyre forces as CSV/JSON, and tyre plots.

One row per combination of the specs (``pressure`` outermost, then ``fz``, ``vx``
innermost); columns ``fz, alpha, gamma, kappa, vx, fx, fy, mz, mx, my, sigma_alpha,
sigma_kappa`` in SI units and radians, ISO-W axes (a positive slip angle gives a negative fy;
positive gamma = top of the wheel leaning right, camber thrust to the lean side). SPEC is
``a:b:step`` (b included), a comma list, or one number. The forces are the formulas' values at
the given load (no smoothing; loads below 1e-3 FNOMIN are raised to it).

``--pure``: the pure-slip functions instead, columns ``fz, alpha, gamma, kappa, vx, fx0, fy0,
mz0`` (Fx0 from kappa alone; Fy0 and Mz0 from alpha and gamma alone; Pacejka 2012 eqs.
4.E9-4.E49 for MF 6.x). ``--pressure SPEC`` (Pa, MF 6.x only) replaces the file's INFLPRES and
adds a ``pressure`` column after ``vx``. ``--plot DIR`` writes PNGs (Fy-alpha, Fx-kappa,
Mz-alpha at several loads and cambers, and the friction ellipse).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import re
import sys
from collections.abc import Iterator, Sequence
from types import ModuleType
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.cli.common import SubParsers
from mp3_sim.errors import InputError
from mp3_sim.tyre import TyreModel, load_tyre
from mp3_sim.tyre.fit import fit_tir
from mp3_sim.tyre.tir import write_tir

INPUTS = ('fz', 'alpha', 'gamma', 'kappa', 'vx')
COLUMNS = INPUTS + ('fx', 'fy', 'mz', 'mx', 'my', 'sigma_alpha', 'sigma_kappa')
PURE_COLUMNS = INPUTS + ('fx0', 'fy0', 'mz0')
_MAX_ROWS = 2_000_000

if TYPE_CHECKING:      # matplotlib loads only for --plot
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

#: Column name -> values (one per combination of the specs).
Columns = dict[str, NDArray[np.float64]]


def parse_spec(text: object, option: str) -> list[float]:
    """Parse ``a:b:step`` (inclusive), ``x,y,z`` or ``x`` into a list of floats."""
    text = str(text).strip()
    bad = InputError(f'bad SPEC {text!r} (expected a:b:step, a comma list or a number)', option)
    if ':' in text:
        parts = text.split(':')
        try:
            a, b, step = (float(p) for p in parts)
        except ValueError:
            raise bad from None
        if not all(math.isfinite(v) for v in (a, b, step)) or step == 0 or (b - a) * step < 0:
            raise InputError(f'bad range {text!r}: need a:b:step with step != 0 pointing '
                             'from a to b', option)
        n = int(math.floor((b - a) / step + 1e-9)) + 1
        if n > _MAX_ROWS:
            raise InputError(f'range {text!r} has {n} points (at most {_MAX_ROWS})', option)
        return [a + i * step for i in range(n)]
    try:
        values = [float(p) for p in text.split(',') if p.strip()]
    except ValueError:
        raise bad from None
    if not values or not all(math.isfinite(v) for v in values):
        raise InputError(f'bad SPEC {text!r} (expected finite numbers)', option)
    return values


def register(subparsers: SubParsers) -> None:
    """Add the ``tyre`` sub-command."""
    p = subparsers.add_parser(
        'tyre', help='tyre forces from a tyre file (CSV/JSON) and tyre plots',
        description=__doc__.split('\n\n')[0])
    p.add_argument('file', metavar='FILE',
                   help='tyre file: a path, or a bare name in config/tyres/')
    p.add_argument('--fz', metavar='SPEC', help='normal load (N); default: the nominal load')
    p.add_argument('--alpha', metavar='SPEC', default='0', help='slip angle (rad, ISO)')
    p.add_argument('--gamma', metavar='SPEC', default='0', help='inclination angle (rad)')
    p.add_argument('--kappa', metavar='SPEC', default='0', help='longitudinal slip (-)')
    p.add_argument('--vx', metavar='SPEC', default='10', help='forward speed (m/s)')
    p.add_argument('--pressure', metavar='SPEC',
                   help='inflation pressure (Pa, MF 6.x); default: the file\'s INFLPRES')
    p.add_argument('--pure', action='store_true',
                   help='pure-slip Fx0(kappa), Fy0(alpha, gamma), Mz0(alpha, gamma) instead of '
                        'the combined-slip forces')
    p.add_argument('--side', choices=('left', 'right'),
                   help='mounting side (mirrors a file measured on the other side)')
    p.add_argument('--format', choices=('csv', 'json'), default='csv')
    p.add_argument('--plot', metavar='DIR', help='write PNG plots to DIR instead of a table')
    p.add_argument('--fit-tir', metavar='OUT.tir',
                   help='fit an MF 6.1 .tir to FILE (scipy least squares), write it to OUT.tir '
                        'and print the fit error (JSON) instead of a table')
    p.add_argument('--fittyp', type=int, choices=(61, 62), default=61,
                   help='FITTYP of the fitted file (default 61)')
    # SPECs may start with a minus sign ('-0.4:0.4:0.1'); let argparse take them as values.
    p._negative_number_matcher = re.compile(r'^-[0-9.][0-9.,:eE+-]*$')
    p.set_defaults(func=run)


def _grid(*specs: Sequence[float]) -> NDArray[np.float64]:
    grid = np.array(list(itertools.product(*specs)), dtype=float)
    if len(grid) > _MAX_ROWS:
        raise InputError(f'{len(grid)} combinations (at most {_MAX_ROWS})', '--fz/--alpha/...')
    return grid.T


def _arrays(values: Sequence[object], shape: tuple[int, ...]) -> list[NDArray[np.float64]]:
    return [np.broadcast_to(np.asarray(x, dtype=float), shape) for x in values]


def evaluate(tyre: TyreModel, fz: Sequence[float], alpha: Sequence[float],
             gamma: Sequence[float], kappa: Sequence[float], vx: Sequence[float], *,
             pure: bool = False) -> Columns:
    """Return a dict column -> NumPy array for every combination of the given value lists.

    ``pure``: the pure-slip functions (``PURE_COLUMNS``) instead of the combined-slip forces
    and relaxation lengths (``COLUMNS``). Loads are used as given (``exact_load``).
    """
    f, a, g, k, v = _grid(fz, alpha, gamma, kappa, vx)
    if pure:
        out = _arrays(tyre.pure_slip_forces(f, k, a, g, v, exact_load=True), f.shape)
        return dict(zip(PURE_COLUMNS, [f, a, g, k, v] + out))
    forces = _arrays(tyre.forces(f, k, a, g, v, exact_load=True), f.shape)
    sk, sa = _arrays(tyre.relaxation_lengths(f, v, g), f.shape)
    return dict(zip(COLUMNS, [f, a, g, k, v] + forces + [sa, sk]))


def _table(tyre: TyreModel, args: argparse.Namespace) -> Columns:
    """Evaluate the grid of the command line, over the pressures if ``--pressure`` is given."""
    fz = parse_spec(args.fz, '--fz') if args.fz is not None else [tyre.fz_nominal]
    if any(v < 0 for v in fz):
        raise InputError('normal load must be >= 0 N', '--fz')
    specs = (fz, parse_spec(args.alpha, '--alpha'), parse_spec(args.gamma, '--gamma'),
             parse_spec(args.kappa, '--kappa'), parse_spec(args.vx, '--vx'))
    if args.pressure is None:
        return evaluate(tyre, *specs, pure=args.pure)
    blocks = []
    for pressure in parse_spec(args.pressure, '--pressure'):
        cols = evaluate(tyre.at_pressure(pressure), *specs, pure=args.pure)
        cols['pressure'] = np.full(cols['fz'].shape, pressure)
        blocks.append(cols)
    names = list(INPUTS) + ['pressure'] + [c for c in blocks[0] if c not in INPUTS
                                           and c != 'pressure']
    return {c: np.concatenate([b[c] for b in blocks]) for c in names}


def run(args: argparse.Namespace) -> int:
    """Run the sub-command; return the exit code."""
    tyre = load_tyre(args.file, side=args.side)
    if args.fit_tir:
        tir, report = fit_tir(tyre, fittyp=args.fittyp)
        try:
            write_tir(tir, args.fit_tir)
        except OSError as exc:
            raise InputError(f'cannot write: {exc.strerror}', args.fit_tir) from None
        json.dump({'source': tyre.name, 'out': args.fit_tir, 'fit_error': report}, sys.stdout,
                  indent=1)
        sys.stdout.write('\n')
        return 0
    if args.plot:
        paths = plot(tyre, args.plot)
        for path in paths:
            print(path, file=sys.stderr)
        return 0
    cols = _table(tyre, args)
    names = list(cols)
    out = sys.stdout
    if args.format == 'json':
        rows = [dict(zip(names, (float(cols[c][i]) for c in names)))
                for i in range(len(cols['fz']))]
        json.dump({'tyre': tyre.name, 'model': tyre.model, 'axes': 'ISO-W',
                   'units': 'SI, rad', 'rows': rows}, out, indent=1)
        out.write('\n')
    else:
        out.write(','.join(names) + '\n')
        table = np.column_stack([cols[c] for c in names]) + 0.0   # no '-0'
        for row in table:
            out.write(','.join(f'{x:.10g}' for x in row) + '\n')
    return 0


def plot(tyre: TyreModel, out_dir: str) -> list[str]:
    """Write the tyre's characteristic plots to ``out_dir``; return the PNG paths."""
    # Deferred: matplotlib costs ~0.3 s to import and every mp3-stability command loads this.
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for name, fig in [*_lateral_figures(plt, tyre), ('fx_kappa', _longitudinal_figure(plt, tyre)),
                      ('friction_ellipse', _ellipse_figure(plt, tyre))]:
        path = os.path.join(out_dir, f'{tyre.name}_{name}.png')
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths


def _style(ax: Axes, xlabel: str, ylabel: str, title: str | None = None, legend: bool = True
           ) -> None:
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if legend:
        ax.legend(fontsize=8)


def _lateral_figures(plt: ModuleType, tyre: TyreModel) -> Iterator[tuple[str, Figure]]:
    """Yield (name, figure) of Fy and Mz against slip angle, over load and over camber."""
    fz0 = tyre.fz_nominal
    alpha = np.linspace(-0.25, 0.25, 201)
    for name, ylabel, idx in (('fy_alpha', 'Fy (N)', 1), ('mz_alpha', 'Mz (N m)', 2)):
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for fz in (0.5 * fz0, fz0, 1.5 * fz0):
            axes[0].plot(alpha, tyre.forces(fz + 0 * alpha, 0.0, alpha, 0.0, 10.0)[idx],
                         label=f'Fz = {fz:.0f} N')
        for g in (0.0, 0.2, 0.4, 0.6):
            axes[1].plot(alpha, tyre.forces(fz0 + 0 * alpha, 0.0, alpha, g, 10.0)[idx],
                         label=f'gamma = {g:.1f} rad')
        _style(axes[0], 'alpha (rad, ISO)', ylabel, f'{tyre.name}: gamma = 0')
        _style(axes[1], 'alpha (rad, ISO)', ylabel, f'Fz = {fz0:.0f} N')
        yield name, fig


def _longitudinal_figure(plt: ModuleType, tyre: TyreModel) -> Figure:
    """Plot Fx against longitudinal slip at three loads."""
    fz0 = tyre.fz_nominal
    kappa = np.linspace(-0.3, 0.3, 201)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for fz in (0.5 * fz0, fz0, 1.5 * fz0):
        ax.plot(kappa, tyre.forces(fz + 0 * kappa, kappa, 0.0, 0.0, 10.0)[0],
                label=f'Fz = {fz:.0f} N')
    _style(ax, 'kappa (-)', 'Fx (N)', f'{tyre.name}: pure longitudinal slip')
    return fig


def _ellipse_figure(plt: ModuleType, tyre: TyreModel) -> Figure:
    """Plot combined slip: Fx against Fy along lines of constant slip angle and of kappa."""
    fz0 = tyre.fz_nominal
    alpha = np.linspace(-0.25, 0.25, 201)
    kappa = np.linspace(-0.3, 0.3, 201)
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    for a in (0.0, 0.02, 0.05, 0.1, 0.2):
        for sgn in (1, -1):
            fx, fy = tyre.forces(fz0 + 0 * kappa, kappa, sgn * a, 0.0, 10.0)[:2]
            ax.plot(fy, fx, color='C0' if sgn > 0 else 'C1', lw=1)
    for k in (0.02, 0.05, 0.1):
        for sgn in (1, -1):
            fx, fy = tyre.forces(fz0 + 0 * alpha, sgn * k, alpha, 0.0, 10.0)[:2]
            ax.plot(fy, fx, color='C2', lw=0.8, ls='--')
    _style(ax, 'Fy (N)', 'Fx (N)', f'friction ellipse, Fz = {fz0:.0f} N', legend=False)
    ax.set_aspect('equal')
    return fig
