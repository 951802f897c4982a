# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `calibrate`: the most plausible pair for which the chosen conclusions hold.

``mp3-stability calibrate --vehicles mp3,scooter_2w --claims C1,...,C9 [--parameters a,b]
[--starts K] [--workers K | --scheduler ADDRESS] [--max-iter N] --out DIR`` (docs/contracts.md).
"""

import argparse
import json
import os
import sys
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.cli.common import SubParsers
from mp3_analysis.calibration.margins import ALL_CLAIMS, CONSTRAINED
from mp3_analysis.calibration.problem import VEHICLES, Problem
from mp3_analysis.calibration.report import (margin_text, weave_drivers, write_feasibility,
                                             write_report)
from mp3_analysis.calibration.solve import binding, solve_from, starts, study_verdict
from mp3_analysis.calibration.files import write_files
from mp3_analysis.robustness import metrics
from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.errors import InputError

FRAMING = (
    'The weave is a lateral-yaw-roll oscillation of the whole vehicle on its tyres, whose '
    'damping at speed comes mostly from the rear tyre\'s side force lagging the motion. '
    'In the paper\'s simplified model the compliances (frame twist, rider lean) are locked, '
    'so their derivatives are zero there; drag, the tyres\' relaxation coefficients (c1-c3) '
    'and steering damping enter as listed in the table, with their measured sizes.')


def explanation(drivers: Sequence[tuple[str, float]]) -> str:
    """Return the physical reading of the weave drivers, from their measured signs and sizes."""
    if not drivers:
        return FRAMING
    stab = [f'`{n}` ({v:+.2f})' for n, v in drivers if v < 0]
    destab = [f'`{n}` ({v:+.2f})' for n, v in drivers if v > 0]
    total = sum(abs(v) for _n, v in drivers)
    return (FRAMING + ' Raising these stabilises the scooter_2w weave at 50 m/s (d Re < 0, '
            '1/s over the range): ' + (', '.join(stab) or 'none') + '; raising these '
            'destabilises it: ' + (', '.join(destab) or 'none') + f'. The ten together move '
            f'Re lambda by at most {total:.2f} 1/s to first order.')


def add_parser(sub: SubParsers) -> None:
    """Add the `calibrate` parser."""
    p = sub.add_parser('calibrate', help="the most plausible pair for which the paper's "
                                         'conclusions hold (exact gradients, SLSQP)')
    p.add_argument('--vehicles', default='mp3,scooter_2w',
                   help='the pair (only mp3,scooter_2w: the claims compare them)')
    p.add_argument('--claims', default=','.join(ALL_CLAIMS), help='comma list, e.g. C2,C4')
    p.add_argument('--parameters', default='',
                   help='columns or keys to move (default every ranged one)')
    p.add_argument('--starts', type=int, default=1, help='optimiser starts (nominal first)')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--start', default=None, metavar='JSON',
                   help="continue from the point of an earlier run's calibration.json")
    p.add_argument('--max-iter', type=int, default=30)
    p.add_argument('--each', action='store_true',
                   help='also calibrate each constrained claim alone: per claim, feasible '
                        'within the ranges or not, the nearest pair, the binding bounds '
                        '(DIR/feasibility.csv and a report section)')
    p.add_argument('--vm', action='store_true',
                   help='CasADi virtual machine (default: compiled when a compiler exists)')
    where = p.add_mutually_exclusive_group()
    where.add_argument('--workers', type=int, default=None)
    where.add_argument('--scheduler', default=None, metavar='ADDRESS')
    p.add_argument('--out', required=True)
    p.set_defaults(func=run)


register = add_parser


def _claims(text: str) -> list[str]:
    claims = [c.strip() for c in text.split(',') if c.strip()]
    bad = [c for c in claims if c not in ALL_CLAIMS]
    if bad or not claims:
        raise InputError(f"--claims: unknown claim '{bad[0] if bad else text}' (known: "
                         f"{', '.join(ALL_CLAIMS)})")
    return claims


def _first_point(problem: Problem, path: str) -> NDArray[np.float64]:
    """Return the point ``u`` of an earlier calibration.json (InputError if it misfits)."""
    try:
        with open(path, encoding='utf-8') as fh:
            u = np.asarray(json.load(fh)['u'], float)
    except (OSError, ValueError, KeyError) as exc:
        raise InputError(f'--start {path}: not a calibration.json ({exc})') from None
    if u.shape != problem.u0.shape:
        raise InputError(f'--start {path}: {u.size} variables, this run has {problem.u0.size}')
    return u


def _solve_all(problem: Problem, count: int, seed: int, max_iter: int,
               args: argparse.Namespace) -> dict[str, Any]:
    points = starts(problem, count, seed)
    before = problem.evaluations
    if getattr(args, 'start', None):
        points[0] = _first_point(problem, args.start)
    if count > 1 and (args.workers or args.scheduler):
        from mp3_analysis.robustness import cluster
        client, local = cluster.open_client(args.workers, args.scheduler, timeout=10.0,
                                            dashboard=':0')
        try:
            futures = client.map(lambda s: solve_from(problem, s, max_iter=max_iter), points)
            results = client.gather(futures)
        finally:
            client.close()
            if local is not None:
                local.close()
    else:
        results = [solve_from(problem, s, max_iter=max_iter) for s in points]
    # a worker's evaluations happen in its copy of the problem: count them from the results
    problem.evaluations = before + sum(r['evaluations'] for r in results)

    def badness(r: Mapping[str, Any]) -> tuple[bool, float, float]:
        worst = min(min(r['margins'].values()), 0.0)
        return (worst < 0, -worst, r['distance'])
    return min(results, key=badness)


def run(args: argparse.Namespace) -> int:
    """Calibrate, verify with the study's checks, write files and report; exit code."""
    if tuple(v.strip() for v in args.vehicles.split(',')) != VEHICLES:
        raise InputError('--vehicles: calibrate compares the pair mp3,scooter_2w')
    if args.starts < 1:
        raise InputError(f'--starts {args.starts}: need at least 1')
    claims = _claims(args.claims)
    names = [n.strip() for n in args.parameters.split(',') if n.strip()] or None
    constrained = [c for c in claims if c in CONSTRAINED]
    compiled: bool | Literal['auto'] = False if getattr(args, 'vm', False) else 'auto'
    problem = Problem(constrained, names=names, compiled=compiled)
    nominal, grads0 = problem.evaluate(problem.u0)
    best = _solve_all(problem, args.starts, args.seed, args.max_iter, args)
    verdict, _found = study_verdict(problem, best['u'])
    nominal_verdict, _f0 = study_verdict(problem, problem.u0)
    summary = _summary(problem, claims, constrained, nominal, best, verdict, nominal_verdict,
                       args.starts)
    os.makedirs(args.out, exist_ok=True)
    reason = f"moved to meet {', '.join(constrained)} (nearest pair to the nominal)"
    changes, paths = write_files(problem, best['u'], args.out, reason)
    drivers = weave_drivers(problem, grads0)
    summary['explanation'] = explanation(drivers)
    write_report(args.out, summary | {'files': paths}, changes, drivers)
    if getattr(args, 'each', False):
        write_feasibility(args.out, _each(constrained, names, compiled, args, nominal_verdict))
    print(f'calibrate: {sum(c["feasible"].startswith("yes") for c in summary["claims"])} of '
          f'{len(claims)} claims met; {len(changes)} numbers changed; report in '
          f'{args.out}/report.md', file=sys.stderr)
    return 0


def _each(constrained: Sequence[str], names: Sequence[str] | None,
          compiled: bool | Literal['auto'],
          args: argparse.Namespace, nominal_verdict: Any) -> list[dict[str, Any]]:
    """Per constrained claim: the calibration of that claim alone (nominal start), its row."""
    rows = []
    for cid in constrained:
        problem = Problem([cid], names, compiled=compiled)
        nominal, _g = problem.evaluate(problem.u0)
        best = _solve_all(problem, 1, args.seed, args.max_iter, args)
        verdict, _found = study_verdict(problem, best['u'])
        summary = _summary(problem, [cid], [cid], nominal, best, verdict, nominal_verdict, 1)
        order = np.argsort(-np.abs(best['u'] - problem.u0))
        moved = [(problem.params[j].name, float(best['u'][j] - problem.u0[j]))
                 for j in order[:5] if best['u'][j] != problem.u0[j]]
        rows.append(summary['claims'][0] | {
            'distance': best['distance'], 'changed': summary['changed'],
            'evaluations': problem.evaluations, 'moved': moved})
        print(f"calibrate {cid} alone: {rows[-1]['feasible']} (distance "
              f"{best['distance']:.3f}, {summary['changed']} numbers)", file=sys.stderr)
    return rows


def weave_crossing(problem: Problem, u: NDArray[np.float64]) -> tuple[float, float] | None:
    """First destabilising crossing (speed m/s, frequency Hz) of scooter_2w's 'weave' branch.

    On the study's grid, as the study's C2 check sees it; None without one. A frequency of 0
    means the branch the naming calls weave loses stability as a real root there.
    """
    model = Model(problem.vehicle('scooter_2w', u), 'simplified', compiled=False)
    crossings = EigenSweep(model, metrics.Grid().straight).crossings()
    first = next((c for c in crossings if c['mode'] == 'weave'
                  and c['direction'] == 'destabilising'), None)
    return None if first is None else (first['speed_mps'], first['freq_hz'])


def _feasible(cid: str, constrained: Sequence[str], holds: bool | None,
              bind: Mapping[str, Mapping[str, Any]], result: Mapping[str, Any],
              crossing: tuple[float, float] | None = None) -> str:
    if cid == 'C2' and holds and crossing is not None and crossing[1] < 0.1:
        return (f'no: the study check holds only by naming (the branch named weave '
                f'destabilises at {crossing[0]:.2f} m/s as a real root, {crossing[1]:.2f} Hz); '
                'the oscillatory weave margin is negative')
    if cid not in constrained:
        return 'yes (checked, not constrained)' if holds else 'not constrained'
    if holds:
        return 'yes'
    mine = {n: b for n, b in bind.items() if n.split('.')[0] == cid}
    if any(b['free'] for b in mine.values()) or not mine:
        return f"not shown: the optimiser stopped ({result['message']}) with free directions"
    return 'no: the bounds bind'


def _summary(problem: Problem, claims: Sequence[str], constrained: Sequence[str],
             nominal: Mapping[str, float], best: Mapping[str, Any],
             verdict: Mapping[str, bool | None], nominal_verdict: Mapping[str, bool | None],
             count: int) -> dict[str, Any]:
    bind = binding(problem, best)
    crossing = weave_crossing(problem, best['u']) if verdict.get('C2') else None
    rows = []
    for cid in claims:
        holds = verdict.get(cid)
        rows.append({
            'claim': cid,
            'nominal': margin_text(nominal, cid) if cid in constrained else
            f'study: {nominal_verdict.get(cid)}',
            'result': margin_text(best['margins'], cid) if cid in constrained else '-',
            'study': {True: 'holds', False: 'does not hold', None: 'not evaluable'}[holds],
            'feasible': _feasible(cid, constrained, holds, bind, best, crossing),
            'binding': {n: b for n, b in bind.items() if n.split('.')[0] == cid}})
    return {'constrained': constrained, 'claims': rows, 'variables': len(problem.params),
            'distance': best['distance'], 'starts': count,
            'evaluations': problem.evaluations, 'message': best['message'],
            'u': list(map(float, best['u'])),
            'margins': best['margins'], 'success': best['success'],
            'changed': int(np.sum(best['u'] != problem.u0)), 'c2_crossing': crossing}
