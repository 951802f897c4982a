# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Companion to Fig. 5: the steady steering torque at R = 13 m, split into its parts.

One panel per vehicle: the parts of :func:`mp3_sim.steering_torque.steering_torque_parts`
(Cossalter, Lot, Massaro & Peretto 2010) against speed, stacked as lines, with their sum (the
Fig. 5 curve) in black. The study calls :func:`steering_torque_parts_figure` with the trims it
already has; the function writes ``<stem>.png`` and ``<stem>.csv`` (one row per vehicle and
speed, the ``trim --decompose`` columns) and returns the caption.
"""

import csv
import os
from collections.abc import Mapping, Sequence
from typing import Any

from matplotlib.figure import Figure

from mp3_sim.steering_torque import PARTS, decomposition_rows
from mp3_sim.trim import TrimResult

#: Parts drawn (the rest are zero in a steady turn or below the line width, still in the CSV).
DRAWN = ('tyre_lateral', 'tyre_normal', 'tyre_longitudinal', 'tyre_aligning', 'tyre_twisting',
         'tyre_rolling', 'front_gravity', 'front_inertia', 'gyroscopic')
FIELDS = ['vehicle', 'model', 'radius_m', 'speed_mps', 'steering_torque_nm'] + [
    f'{name}_nm' for name in PARTS]


def steering_torque_parts_figure(trims_by_vehicle: Mapping[str, Sequence[TrimResult]],
                                 out_dir: str, *, stem: str = 'fig05b_steering_torque_parts',
                                 radius: float = 13.0) -> str:
    """Draw and save the decomposition of the steady steering torque against speed.

    Parameters
    ----------
    trims_by_vehicle : dict
        Label -> list of :class:`mp3_sim.trim.TrimResult` on one circle (non-converged ones
        are left out).
    out_dir : str
        Folder for ``<stem>.png`` and ``<stem>.csv``.
    stem : str
        File name without extension.
    radius : float
        Path radius of the trims (m), for the title and the CSV.

    Returns
    -------
    str
        The caption.
    """
    rows: list[dict[str, Any]] = []
    # a Figure without pyplot: no GUI backend, nothing left open
    fig = Figure(figsize=(5.2 * len(trims_by_vehicle), 4))
    axes = fig.subplots(1, len(trims_by_vehicle), sharey=True, squeeze=False)
    for ax, (label, trims) in zip(axes[0], trims_by_vehicle.items()):
        good = [t for t in trims if t.converged]
        parts = decomposition_rows(good)
        speeds = [t.speed for t in good]
        for name in DRAWN:
            ax.plot(speeds, [p[f'{name}_nm'] for p in parts], label=name.replace('_', ' '))
        ax.plot(speeds, [float(t.u[0]) for t in good], 'k', lw=2, label='total (Fig. 5)')
        ax.axhline(0.0, color='grey', lw=0.5)
        ax.set(xlabel='speed (m/s)', title=f'{label}, R = {radius:g} m')
        ax.grid(True, alpha=0.3)
        for trim, part in zip(good, parts):
            rows.append(dict(vehicle=trim.model.vehicle.name, model=trim.model.variant,
                             radius_m=radius, speed_mps=trim.speed,
                             steering_torque_nm=float(trim.u[0]), **part))
    axes[0][0].set_ylabel('steering torque part (N m, + = to the left)')
    axes[0][-1].legend(fontsize=7, loc='best')
    fig.suptitle('Steady steering torque decomposition (Cossalter et al. 2010)')
    fig.savefig(os.path.join(out_dir, f'{stem}.png'), dpi=110, bbox_inches='tight')
    with open(os.path.join(out_dir, f'{stem}.csv'), 'w', newline='', encoding='utf-8') as fh:
        writer = csv.DictWriter(fh, FIELDS, lineterminator='\n')
        writer.writeheader()
        writer.writerows(rows)
    return (f'Fig. 5b: the steering torque of Fig. 5 (R = {radius:g} m) split into the tyre '
            'forces and moments about the steering axis, gravity and inertia of the front '
            'assembly and the gyroscopic moments; the parts sum to the total')
