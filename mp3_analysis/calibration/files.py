# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Write the calibrated vehicle (and tyre) files, checked to load back to the calibrated numbers.

Each changed number carries its old value, range and why in its own ``source``.

A vehicle key is edited in a copy of the vehicle file's YAML (a point component in its list,
an inertia component in its mapping, a spring table's rate scale on its forces about the
stroke-0 force); a tyre coefficient ``<wheel>.tyre.<section>.<coefficient>`` in a copy of the
tyre file, written beside the vehicle files, which the calibrated vehicle file then names by
path.
"""

import copy
import os
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import yaml
from numpy.typing import ArrayLike

from mp3_analysis.calibration.problem import Problem
from mp3_sim.errors import InputError
from mp3_sim.model import Model
from mp3_sim.tyre import resolve_tyre_path
from mp3_sim.vehicle_params import load_vehicle
from mp3_sim.vehicle_params.loading import resolve_vehicle_path
from mp3_sim.vehicle_params.ranges import split_tyre_key
from mp3_sim.parameter_ranges import POINT_AXES, RATE_SCALE

INERTIA = ('ixx', 'iyy', 'izz', 'ixz')


def _leaf(tree: Any, parts: Sequence[str]) -> Any:
    node = tree
    for part in parts:
        node = node[part]
    return node


def _note(leaf: Any, text: str) -> None:
    if isinstance(leaf, dict) and 'value' in leaf:
        leaf['source'] = f"{leaf.get('source', '')} | {text}".strip(' |')


def _set(raw: dict[str, Any], key: str, value: float, why: Callable[[float], str]) -> float:
    """Write ``value`` for dotted ``key`` into the raw YAML tree; return the old value."""
    parts = key.split('.')
    for cut in range(len(parts), 0, -1):
        try:
            leaf = _leaf(raw, parts[:cut])
        except (KeyError, TypeError):
            continue
        rest = parts[cut:]
        holder = leaf['value'] if isinstance(leaf, dict) and 'value' in leaf else None
        if not rest and holder is not None and not isinstance(holder, (list, dict)):
            old = float(holder)
            leaf['value'] = float(value)
        elif len(rest) == 1 and rest[0] in POINT_AXES and isinstance(holder, list):
            i = POINT_AXES.index(rest[0])
            old, holder[i] = holder[i], float(value)
        elif len(rest) == 1 and rest[0] in INERTIA and isinstance(holder, dict):
            old, holder[rest[0]] = holder.get(rest[0], 0.0), float(value)
        elif rest == [RATE_SCALE] and isinstance(holder, list):
            old = 1.0
            stroke = np.asarray(_leaf(raw, parts[:cut - 1] + ['stroke'])['value'], float)
            force = np.asarray(holder, float)
            f0 = float(np.interp(0.0, stroke, force))
            leaf['value'] = [float(f) for f in f0 + float(value) * (force - f0)]
        else:
            continue
        _note(leaf, why(old))
        return float(old)
    raise InputError(f'calibrate: cannot write key {key} into the vehicle file')


def write_files(problem: Problem, u: ArrayLike, out_dir: str, reason: str,
                ) -> tuple[list[dict[str, Any]], dict[str, str]]:
    """Write ``<vehicle>_calibrated.yaml`` (and tyre copies) into ``out_dir``; return rows.

    Rows: vehicle, parameter, key, old, new, low, high, why (one per changed number).
    """
    os.makedirs(out_dir, exist_ok=True)
    values = problem.values(u)
    changed = np.asarray(u) != problem.u0        # (solve_from resets noise to the nominal)
    raws = {n: yaml.safe_load(open(resolve_vehicle_path(n), encoding='utf-8'))
            for n in problem.base}
    tyres: dict[tuple[str, str], Any] = {}
    rows: list[dict[str, Any]] = []
    for j in np.flatnonzero(changed):
        p = problem.params[j]
        for veh, key, *base in p.targets:
            new = values[j] * base[0] if base else values[j]
            lo, hi = (p.low * base[0], p.high * base[0]) if base else (p.low, p.high)

            def why(old: float, lo: float = lo, hi: float = hi) -> str:
                return (f'calibrated (issue 19, mp3-stability calibrate): was {old:.6g}, '
                        f'range [{lo:.6g}, {hi:.6g}]; {reason}')
            target = raws[veh]
            tyre_key = split_tyre_key(key)
            if tyre_key is not None:
                wheel, file_key = tyre_key
                name = raws[veh][wheel]['tyre']
                name = name['value'] if isinstance(name, dict) else name
                if (veh, wheel) not in tyres:
                    path = resolve_tyre_path(name)
                    tyres[(veh, wheel)] = yaml.safe_load(open(path, encoding='utf-8'))
                target, key = tyres[(veh, wheel)], file_key
            old = _set(target, key, new, why)
            rows.append({'vehicle': veh, 'parameter': p.name, 'key': key, 'old': float(old),
                         'new': float(new), 'low': lo, 'high': hi, 'why': why(old)})
    for (veh, wheel), doc in tyres.items():
        path = os.path.abspath(os.path.join(out_dir, f'{veh}_{wheel}_calibrated.yaml'))
        with open(path, 'w', encoding='utf-8') as fh:
            yaml.safe_dump(doc, fh, sort_keys=False, width=100)
        entry = raws[veh][wheel]['tyre']
        beside = os.path.basename(path)      # beside the vehicle file: the pair moves together
        if isinstance(entry, dict):
            entry['value'] = beside
        else:
            raws[veh][wheel]['tyre'] = beside
    paths: dict[str, str] = {}
    for veh, raw in raws.items():
        raw = copy.deepcopy(raw)
        raw['name'] = f'{veh}_calibrated'
        paths[veh] = os.path.join(out_dir, f'{veh}_calibrated.yaml')
        with open(paths[veh], 'w', encoding='utf-8') as fh:
            yaml.safe_dump(raw, fh, sort_keys=False, width=100)
    _check(problem, u, paths)
    return rows, paths


def _check(problem: Problem, u: ArrayLike, paths: dict[str, str]) -> None:
    """Check that the written files load to the calibrated numbers (p to 1e-12 relative)."""
    for veh, path in paths.items():
        written = Model(load_vehicle(path), 'simplified', compiled=False).p
        wanted = Model(problem.vehicle(veh, u), 'simplified', compiled=False).p
        if not np.allclose(written, wanted, rtol=1e-12, atol=1e-12):
            bad = int(np.argmax(np.abs(written - wanted)))
            raise RuntimeError(f'calibrated file {path} does not load to the calibrated '
                               f'numbers (p[{bad}] {written[bad]!r} vs {wanted[bad]!r})')
