# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-commands `eigen`, `events`, `critical` and `trim` (docs/contracts.md).

`eigen` prints one row per real root or complex pair and speed, with the mode name and the
``branch`` id (one root followed in speed); `events` the branches' merges, splits and
near-crossings and the modes' changes of branch (exchange, appear, vanish); `critical` where
each mode changes stability.
"""

import argparse
import math
import sys

from mp3_sim.errors import InputError
from mp3_sim.steering_torque import PARTS, decomposition_rows
from mp3_analysis.cli.common import (SubParsers, add_vehicle_args, load_model, parse_radius,
                                     parse_speeds, progress_printer, write_rows)
from mp3_analysis.driver_method import quasi_steady_sweep
from mp3_sim.modes import MAIN as MAIN_MODES
from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.trim import sweep as trim_sweep

EIGEN_FIELDS = ['vehicle', 'model', 'radius_m', 'speed_mps', 'mode', 'branch', 're', 'im',
                'freq_hz', 'damping_ratio', 'out_of_plane', 'content']
EVENT_FIELDS = ['vehicle', 'model', 'radius_m', 'kind', 'speed_mps', 'branches', 'modes', 're',
                'im', 'detail']
CRITICAL_FIELDS = ['mode', 'branch', 'speed_mps', 'direction', 'freq_hz']
TRIM_FIELDS = ['vehicle', 'model', 'radius_m', 'speed_mps', 'roll_rad', 'steer_rad',
               'steering_torque_nm', 'drive_force_n', 'pitch_rad', 'yaw_rate_rps', 'residual']


def register(sub: SubParsers) -> None:
    """Add the `eigen`, `events`, `critical` and `trim` parsers."""
    p = sub.add_parser('eigen', help='eigenvalues against speed, labelled modes')
    add_vehicle_args(p)
    p.add_argument('--internal', action='store_true',
                   help='also print the speeds the branch tracker inserted between grid '
                        'speeds (column on_grid)')
    p.set_defaults(func=run_eigen)
    p = sub.add_parser('events', help='branch merges, splits and near-crossings, and where '
                                      'capsize, weave or wobble changes branch')
    add_vehicle_args(p)
    p.set_defaults(func=run_events)
    p = sub.add_parser('critical', help='speeds where capsize, weave or wobble change stability')
    add_vehicle_args(p, speeds_default='0.5:50:0.5')
    p.add_argument('--all-branches', action='store_true',
                   help='report the crossings of every branch, not only capsize/weave/wobble')
    p.set_defaults(func=run_critical)
    p = sub.add_parser('trim', help='steady states against speed (straight or turning)')
    add_vehicle_args(p)
    p.add_argument('--method', default='direct', choices=('direct', 'driver'),
                   help='direct: Newton trim; driver: the paper\'s virtual driver, a '
                        'quasi-steady closed-loop speed ramp (0.2 m/s^2)')
    p.add_argument('--decompose', action='store_true',
                   help='add the steering-torque parts (N m; they sum to steering_torque_nm): '
                        'tyre forces and moments about the steering axis, gravity and inertia '
                        'of the front assembly, gyroscopic, steering damping (direct only)')
    p.set_defaults(func=run_trim)


def _setup(args: argparse.Namespace) -> tuple[list[float], float, Model]:
    """Parse speeds and radius (one-line errors first), then load the model."""
    speeds = parse_speeds(args.speeds)
    radius = parse_radius(args.radius)
    return speeds, radius, load_model(args)


def _sweep(args: argparse.Namespace) -> tuple[Model, EigenSweep, float]:
    speeds, radius, model = _setup(args)
    bar = progress_printer(f'{args.vehicle} {args.model}', len(speeds))
    try:
        sweep = EigenSweep(model, speeds, radius, progress=bar)
    finally:
        bar.close()
    return model, sweep, radius


def _radius_field(radius: float) -> float | str:
    return 'inf' if math.isinf(radius) else radius


def run_eigen(args: argparse.Namespace) -> int:
    """Print one row per real root or complex pair and speed."""
    model, sweep, radius = _sweep(args)
    internal = getattr(args, 'internal', False)
    rows = [dict(r, vehicle=model.vehicle.name, model=model.variant,
                 radius_m=_radius_field(radius)) for r in sweep.rows(internal=internal)]
    write_rows(rows, EIGEN_FIELDS + (['on_grid'] if internal else []), args.format)
    return 0


def run_events(args: argparse.Namespace) -> int:
    """Print one row per branch event (merge, split, near_crossing, exchange)."""
    model, sweep, radius = _sweep(args)
    rows = [dict(r, vehicle=model.vehicle.name, model=model.variant,
                 radius_m=_radius_field(radius)) for r in sweep.events]
    write_rows(rows, EVENT_FIELDS, args.format)
    return 0


def run_critical(args: argparse.Namespace) -> int:
    """Print mode,branch,speed_mps,direction,freq_hz for each change of stability."""
    _model, sweep, _radius = _sweep(args)
    labels = set(sweep.tracks.label.ravel()) - {'constraint'}
    names = tuple(sorted(labels)) if args.all_branches else MAIN_MODES
    write_rows(sweep.crossings(names), CRITICAL_FIELDS, args.format)
    return 0


def run_trim(args: argparse.Namespace) -> int:
    """Print the steady states (roll, steer, inputs, pitch, yaw rate, residual)."""
    speeds, radius, model = _setup(args)
    decompose = getattr(args, 'decompose', False)
    if decompose and getattr(args, 'method', 'direct') == 'driver':
        raise InputError('--decompose needs --method direct (the driver method has no trim '
                         'state)')
    bar = progress_printer(f'{args.vehicle} trim', len(speeds))
    driven = None       # the driver method's run (with its status), if that method is used
    try:
        if getattr(args, 'method', 'direct') == 'driver':
            speeds = sorted(speeds)
            driven = quasi_steady_sweep(model, radius, speeds[0], speeds[-1], speeds=speeds)
            pairs = [(r['speed_mps'], r) for r in driven]
        else:
            found = trim_sweep(model, speeds, radius, progress=bar)
            pairs = [(t.speed, t.row()) for t in found]
            if decompose:
                for (_speed, row), parts in zip(pairs, decomposition_rows(found)):
                    row.update(parts)
    finally:
        bar.close()
    rows = []
    for speed, r in pairs:
        r.update(vehicle=model.vehicle.name, model=model.variant,
                 radius_m=_radius_field(radius), speed_mps=speed)
        rows.append(r)
    fields = TRIM_FIELDS + ([f'{name}_nm' for name in PARTS] if decompose else [])
    write_rows(rows, fields, args.format)
    if driven is not None and driven.status != 'completed':
        print(f'trim --method driver: {driven.status}: {driven.reason}', file=sys.stderr)
        return 1
    return 0
