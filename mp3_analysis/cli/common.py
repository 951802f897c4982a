# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Options shared by the analysis sub-commands: vehicle, model variant, speeds, radius, --set."""

import argparse
import csv
import json
import math
import sys
from collections.abc import Mapping, Sequence
from typing import IO, Any, TypeAlias

import numpy as np
from tqdm import tqdm

from mp3_sim.errors import InputError
from mp3_sim.model import Compiled, Model, VARIANTS
from mp3_sim.trim import TrimResult
from mp3_sim.vehicle_params import load_vehicle

#: What ``register(sub)`` of a sub-command module receives (``add_subparsers()``).
SubParsers: TypeAlias = 'argparse._SubParsersAction[argparse.ArgumentParser]'


def parse_speeds(spec: object) -> list[float]:
    """Parse SPEC: ``a:b:step`` (inclusive of b) or a comma list; m/s, all > 0."""
    text = str(spec).strip()
    try:
        if ':' in text:
            parts = [float(p) for p in text.split(':')]
            if len(parts) != 3:
                raise ValueError
            a, b, step = parts
        else:
            vals = [float(p) for p in text.split(',') if p.strip()]
    except ValueError:
        raise InputError(f"speed spec {spec!r}: use 'a:b:step' or a comma list of m/s") from None
    if ':' in text:
        # checked outside the try: an InputError is a ValueError and would be swallowed there
        if not all(math.isfinite(x) for x in (a, b, step)):
            raise InputError(f'speed spec {spec!r}: speeds must be finite and > 0 m/s')
        if step <= 0 or b < a:
            raise InputError(f'speed spec {spec!r}: need a <= b and step > 0')
        if (b - a) / step > 100000:
            raise InputError(f'speed spec {spec!r}: more than 100000 speeds')
        vals = list(np.arange(a, b + 0.5 * step, step))
    if not vals or any(not math.isfinite(v) or v <= 0 for v in vals):
        raise InputError(f'speed spec {spec!r}: speeds must be finite and > 0 m/s')
    if len(vals) > 100000:
        raise InputError(f'speed spec {spec!r}: more than 100000 speeds')
    return [float(v) for v in vals]


def parse_radius(text: str | None) -> float:
    """Parse a turn radius in m: inf (or absent) = straight, R > 0 left, R < 0 right."""
    if text is None:
        return math.inf
    try:
        r = float(text)
    except ValueError:
        raise InputError(f"radius {text!r}: a number of metres, or 'inf'") from None
    if math.isnan(r) or (not math.isinf(r) and abs(r) < 1.0):
        raise InputError(f'radius {text!r}: |R| >= 1 m, or inf for straight running')
    return abs(r) if math.isinf(r) else r


def add_vehicle_args(p: argparse.ArgumentParser, *, speeds_default: str = '1:50:1',
                     radius: bool = True) -> None:
    """Add VEHICLE, --model, --speeds, --radius, --set and --format."""
    p.add_argument('vehicle', help='shipped vehicle name (mp3, scooter_2w, ...) or a YAML path')
    add_model_arg(p, 'simplified')
    p.add_argument('--speeds', default=speeds_default, help="'a:b:step' or comma list, m/s")
    if radius:
        p.add_argument('--radius', default=None,
                       help='turn radius in m (R > 0 left, R < 0 right; inf = straight)')
    p.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                   help='override a vehicle parameter, e.g. steering_damping=2x')
    p.add_argument('--format', default='csv', choices=('csv', 'json'))
    add_compile_arg(p)


def add_compile_arg(p: argparse.ArgumentParser) -> None:
    """Add --no-compile (the CasADi virtual machine even where a C compiler exists)."""
    p.add_argument('--no-compile', action='store_true',
                   help='use the CasADi virtual machine (same numbers, slower) instead of the '
                        'compiled cache; default: compiled where a C compiler exists (the '
                        'first compile of a model takes a while and says so on stderr)')


def add_model_arg(p: argparse.ArgumentParser, default: str) -> None:
    """Add --model (the variants of :data:`mp3_sim.model.VARIANTS`) with ``default``."""
    p.add_argument('--model', default=default, choices=VARIANTS,
                   help=f'model variant (default {default}): full = the paper\'s 14-DOF model '
                        '(rigid frame, rider fixed), simplified = locked suspensions and '
                        'rigid tyres, compliant = full plus the compliance joints the vehicle '
                        'file declares')


def load_model(args: argparse.Namespace) -> Model:
    """Load the vehicle (with overrides) and build its model."""
    # the loader checks each 'key=value' / 'key=2x' item and names a bad one
    vehicle = load_vehicle(args.vehicle, overrides=list(args.set))
    return Model(vehicle, args.model, compiled=compile_mode(args))


def compile_mode(args: argparse.Namespace) -> Compiled:
    """``Model(compiled=...)`` of a command: 'auto' (C where a compiler exists), or False.

    The compiled functions give the numbers of the virtual machine (the same operations in the
    same order); ``--no-compile`` or ``MP3_STABILITY_NO_COMPILE=1`` forces the machine.
    """
    return False if getattr(args, 'no_compile', False) else 'auto'


class Progress:
    """Progress callback of a trim sweep: a tqdm bar on stderr (when it is a terminal).

    Called with each TrimResult; warns on stderr about one that did not converge. ``close()``
    ends the bar.
    """

    def __init__(self, label: str, total: int) -> None:
        """Open the bar (``total`` steps)."""
        self._bar = tqdm(total=total, desc=label, file=sys.stderr, leave=False,
                         disable=not sys.stderr.isatty())

    def __call__(self, res: TrimResult) -> None:
        """Advance one step."""
        self._bar.update(1)
        if not res.converged:
            tqdm.write(f'warning: trim did not converge at {res.speed:g} m/s '
                       f'(residual {res.residual:.3g})', file=sys.stderr)

    def close(self) -> None:
        """End the bar."""
        self._bar.close()


def progress_printer(label: str, total: int) -> Progress:
    """Return a progress callback writing to stderr (tqdm when it is a terminal)."""
    return Progress(label, total)


def write_rows(rows: Sequence[Mapping[str, Any]], fields: Sequence[str], fmt: str, *,
               stream: IO[str] | None = None) -> None:
    """Write dict rows as CSV (header first) or a JSON list to ``stream`` (stdout)."""
    stream = stream or sys.stdout
    if fmt == 'json':
        json.dump([{k: r[k] for k in fields} for r in rows], stream, indent=1)
        stream.write('\n')
        return
    w = csv.writer(stream, lineterminator='\n')
    w.writerow(fields)
    for r in rows:
        w.writerow([_fmt(r[k]) for k in fields])


def _fmt(v: object) -> object:
    if isinstance(v, (float, np.floating)):
        v = float(v)
        return repr(v) if math.isfinite(v) else str(v)
    return v
