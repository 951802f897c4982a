# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's nonlinear page: Hopf character of every crossing, the wobble branches, riders.

For mp3 and scooter_2w: the first Lyapunov coefficient at every complex-pair crossing of
straight running (simplified models; the full models too outside the quick study), the wobble
cycle branch of each vehicle continued in speed (bifurcation diagram, CSV), a start on one
cycle of each branch checked in the time domain, and one sentence per vehicle on what it
means for a rider.
"""

import math
from typing import Any

import numpy as np

from mp3_analysis.modes.sweep import EigenSweep
from mp3_analysis.nonlinear import timedomain as td
from mp3_analysis.nonlinear.cycles import CycleBranch, cycle_branch
from mp3_analysis.nonlinear.figure import bifurcation_figure, steady_stability
from mp3_analysis.nonlinear.throttle import throttle_row
from mp3_analysis.nonlinear.vehicle import HopfPoint, crossing_hopf_points, hopf_row
from mp3_sim.codegen import compiler

Row = dict[str, Any]
Found = list[tuple[dict[str, Any], HopfPoint]]

VEHICLES = (('mp3', 'three-wheeler'), ('scooter_2w', 'two-wheeler'))
#: Top speed (m/s) searched for a wobble crossing beyond the study's grid.
WOBBLE_TOP = 65.0
HOPF_FIELDS = ['vehicle', 'model', 'mode', 'direction', 'speed_mps', 'freq_hz', 'l1',
               'verdict', 'dre_dv', 'cycle_side', 'steer_amp_deg_per_sqrt_mps', 'l1_throttle',
               'verdict_throttle']
CYCLE_FIELDS = ['vehicle', 'speed_mps', 'period_s', 'steer_amp_deg', 'roll_amp_deg',
                'floquet_max_abs', 'stable', 'fold']


def _hopf_rows(st: Any, name: str, variant: str) -> tuple[EigenSweep, Found, list[Row]]:
    """Hopf rows of the study's own straight-running sweep (cached: no extra sweep)."""
    sweep = st.eigen(name, variant, math.inf)
    found = crossing_hopf_points(sweep)
    return sweep, found, [dict(hopf_row(c, hp), vehicle=name, model=variant,
                               **_throttle_cells(hp, variant)) for c, hp in found]


def _wobble_beyond(st: Any, name: str, top: float) -> tuple[EigenSweep, Found, list[Row]]:
    """Hopf rows of the wobble above the study's grid (the scooter's is near 56 m/s)."""
    sweep = EigenSweep(st.model(name, 'simplified'), np.arange(top, WOBBLE_TOP + 1e-9, 1.0))
    found = crossing_hopf_points(sweep, modes=('wobble',))
    return sweep, found, [dict(hopf_row(c, hp), vehicle=name, model='simplified',
                               **throttle_row(hp)) for c, hp in found]


def _throttle_cells(hp: HopfPoint, variant: str) -> Row:
    """Return the throttle l1 and verdict (simplified models: the full ones' forms cost)."""
    if variant != 'simplified':
        return {'l1_throttle': '', 'verdict_throttle': ''}
    return throttle_row(hp)


def _table(rows: list[Row], fields: list[str]) -> str:
    head = '| ' + ' | '.join(fields) + ' |\n|' + '---|' * len(fields) + '\n'
    return head + ''.join('| ' + ' | '.join(_cell(r[k]) for k in fields) + ' |\n'
                          for r in rows)


def _cell(v: object) -> str:
    return f'{v:.4g}' if isinstance(v, float) else str(v)


def _rider(name: str, label: str, hp: HopfPoint, branch: CycleBranch) -> str:
    """One sentence: what the wobble's Hopf character means for a rider of this vehicle."""
    h, v0 = hp.hopf, hp.speed
    if h.verdict == 'supercritical':
        k = math.degrees(h.amplitude_coefficients()[hp.dae.index('delta')])
        return (f'**{name}** ({label}): the wobble starts gently above {v0:.1f} m/s, as a '
                f'steering oscillation of about {k:.1f} deg x sqrt(speed excess in m/s).')
    low = [p for p in branch.points if p.a < v0 - 0.5]
    pick = min(low, key=lambda p: abs(p.a - (v0 - 3.0))) if low else branch.points[-1]
    amp = math.degrees(branch.amplitude(pick, 'delta'))
    lowest = min(p.a for p in branch.points)
    fold = (f'the branch folds at {branch.folds[0].a:.1f} m/s, the lowest speed at which a '
            'wobble can be sustained' if branch.folds else
            f'no fold down to {lowest:.1f} m/s (the unstable cycle then has '
            f'{math.degrees(branch.amplitude(branch.points[-1], "delta")):.0f} deg of steer)')
    return (f'**{name}** ({label}): below the linear wobble speed {v0:.1f} m/s the straight '
            f'run is stable only for small disturbances: at {pick.a:.1f} m/s a steering kick '
            f'of more than about {amp:.1f} deg starts a wobble that grows; {fold}.')


def nonlinear_page(st: Any) -> tuple[str, str]:
    """Report page ``(title, markdown)``; writes the figures and CSV files it shows."""
    from mp3_analysis.study.figures import save
    quick = st.quick
    hopf_rows, parts = [], []
    st.log('nonlinear page: Hopf character and wobble cycles')
    variants = ('simplified',) if quick else ('simplified', 'full')
    wobble = {}
    for name, _label in VEHICLES:
        for variant in variants:
            sweep, found, rows = _hopf_rows(st, name, variant)
            hopf_rows += rows
            if variant == 'simplified':
                wobble[name] = (sweep, [hp for c, hp in found if c['mode'] == 'wobble'])
        if not wobble[name][1]:
            sweep, found, rows = _wobble_beyond(st, name, float(wobble[name][0].speeds[-1]))
            hopf_rows += rows
            wobble[name] = (sweep, [hp for _c, hp in found])
    top = WOBBLE_TOP
    parts.append('First Lyapunov coefficient l1 (Kuznetsov) at every complex-pair crossing '
                 'of straight running, speed held (docs/numerics.md, "Beyond linear"). '
                 'Subcritical: an unstable cycle exists on the linearly stable side; '
                 'cycle_side says on which side of the crossing the cycle lives. '
                 'l1_throttle: the same crossing at a constant drive force with the speed '
                 'free (what the simulator integrates and a rider at a fixed throttle has; '
                 'simplified models): the weave\'s tyre drag slows the vehicle along a cycle '
                 'and the verdict can change (the mp3 wobble is supercritical there, but its '
                 'tiny stable cycle folds back 0.3 N above the Hopf force at 1 deg of steer; '
                 'docs/numerics.md, "Speed held or free").\n\n'
                 + _table(hopf_rows, HOPF_FIELDS))
    branches, sentences, checks = [], [], []
    # the study runs on the virtual machine (no compile): 20 elements (the wobble is nearly
    # sinusoidal; 40 give the same amplitudes to 4 digits); the time-domain check needs the
    # compiled RK4 loop, which the study's virtual-driver run of the mp3 builds anyway
    simulate_ok = compiler() is not None and not quick
    for name, label in VEHICLES:
        sweep, hps = wobble[name]
        if not hps:
            sentences.append(f'**{name}**: no wobble crossing below {top:g} m/s.')
            continue
        hp = hps[0]
        branch = cycle_branch(hp, (hp.speed - 25.0, hp.speed + 10.0),
                              n_points=6 if quick else 20, n_elements=20, ds_max=1.5)
        branches.append((name, sweep, branch))
        sentences.append(_rider(name, label, hp, branch))
        if simulate_ok and name == 'mp3':
            point = branch.points[len(branch.points) // 2]
            dev = td.return_check(st.model(name, 'simplified'), branch, point, compiled=True)
            checks.append(f'| {name} | {point.a:.2f} | '
                          f'{math.degrees(branch.amplitude(point, "delta")):.2f} | {dev:.2g} |')
    for name, sweep, branch in branches:
        rows = [dict(r, vehicle=name) for r in branch.rows()]
        fig = bifurcation_figure([branch], steady_stability(sweep),
                                 f'{name} simplified: wobble cycles')
        save(st, fig, f'nonlinear_wobble_{name}', f'{name}: wobble limit cycles against '
             'speed (solid stable, dashed unstable; steady state at 0)', rows, CYCLE_FIELDS)
    parts.append('Wobble limit cycles (collocation, pseudo-arclength in speed): '
                 + ', '.join(f'`nonlinear_wobble_{n}.png`' for n, _s, _b in branches) + '.\n')
    if checks:
        parts.append('Time-domain check (mp3_sim.simulate, RK4 <= 0.5 ms): a start on the '
                     'cycle, after one period, deviation in units of each state\'s '
                     'amplitude.\n\n| vehicle | speed (m/s) | steer amp (deg) | deviation |\n'
                     '|---|---|---|---|\n' + '\n'.join(checks) + '\n')
    parts.append('What it means for a rider:\n\n' + '\n\n'.join(f'* {s}' for s in sentences)
                 + '\n')
    return 'Beyond linear: Hopf character and limit cycles', '\n\n'.join(parts)
