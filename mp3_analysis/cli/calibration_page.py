# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's calibration page: can a plausible pair reproduce all the paper's conclusions.

Two answers. The shipped pair of the full calibration (every ranged parameter, C1-C9;
:data:`CALIBRATED`, made by :data:`FULL_COMMAND`, minutes), checked afresh with the study's own
conclusion checks (seconds). And a quick calibration (`mp3-stability calibrate`) over the
parameters the exact sensitivities rank first for the weave and wobble (:data:`PARAMETERS`),
all claims, into ``<study folder>/calibration/``, showing per claim whether it can be met,
which bounds bind, and the nearest pair's changes.
"""

import argparse
import json
import os
from typing import Any

from mp3_analysis.cli import calibrate as cli
from mp3_analysis.robustness import metrics
from mp3_analysis.study import Study
from mp3_sim.paths import config_dir

#: The full calibration's pair, as ``calibrate`` wrote it (vehicle name -> file).
CALIBRATED = {name: config_dir('vehicles', 'calibrated', f'{name}_calibrated.yaml')
              for name in ('mp3', 'scooter_2w')}
#: The command that wrote :data:`CALIBRATED` (then copied into config/vehicles/calibrated/).
FULL_COMMAND = ('python -m mp3_analysis calibrate --vehicles mp3,scooter_2w '
                '--claims C1,C2,C3,C4,C5,C6,C7,C8,C9 --out DIR')

#: Shared by mp3 and scooter_2w (one column each): rear-tyre cornering stiffness, mass
#: distribution, rider height, steering geometry and damping (the sensitivity page's leaders).
PARAMETERS = ('rear_wheel.tyre.lateral.pKy1', 'wheelbase', 'rear_unit.mass', 'rider.com.z',
              'main_body.com.x', 'steering.damping', 'steering.trail', 'steering.caster')


def study_page(st: Study, *, max_iter: int = 10) -> tuple[str, str]:
    """Return ``(title, markdown)``; runs the quick calibration (left out of a quick study)."""
    title = "Calibration: a plausible pair for the paper's conclusions?"
    if st.quick:
        return title, 'Left out of the quick study; `make study` runs it.\n'
    out = os.path.join(st.out, 'calibration')
    args = argparse.Namespace(vehicles='mp3,scooter_2w', claims='C1,C2,C3,C4,C5,C6,C7,C8,C9',
                              parameters=','.join(PARAMETERS), starts=1, seed=0,
                              max_iter=max_iter, workers=None, scheduler=None, out=out,
                              vm=True)
    cli.run(args)
    with open(os.path.join(out, 'calibration.json'), encoding='utf-8') as fh:
        result = json.load(fh)
    with open(os.path.join(out, 'report.md'), encoding='utf-8') as fh:
        body = fh.read().split('\n', 2)[2]          # without its title
    return title, (shipped_pair_text(st) + '\n\n### Quick calibration over eight shared '
                   'parameters\n\n' + quick_text(result) + '\n\n'
                   + body.replace('\n# ', '\n### ').replace('\n## ', '\n#### '))


def quick_text(result: dict[str, Any]) -> str:
    """Say what the quick calibration (its ``calibration.json``) met, could not, left open."""
    met = [c['claim'] for c in result['claims'] if c['study'] == 'holds']
    bound = [c['claim'] for c in result['claims']
             if c['study'] != 'holds' and c['feasible'].startswith('no:')]
    free = [c['claim'] for c in result['claims']
            if c['study'] != 'holds' and c['feasible'] == 'not constrained']
    open_ = [c['claim'] for c in result['claims'] if c['study'] != 'holds'
             and c['claim'] not in bound + free]
    return (f"Over {', '.join(f'`{p}`' for p in PARAMETERS)} (range-normalised, shared by the "
            f"pair), the nearest pair found ({result['changed']} of {result['variables']} "
            f"columns moved, distance {result['distance']:.2f}) meets {', '.join(met) or 'none'}"
            f". Cannot be met together within these ranges (the bounds bind): "
            f"{', '.join(bound) or 'none'}. Not reached in this quick run (the optimiser "
            f"stopped with free directions: not shown infeasible): {', '.join(open_) or 'none'}."
            f" Not constrained, and not holding: {', '.join(free) or 'none'}."
            ' Full output: [calibration/report.html](calibration/report.html), calibrated '
            'vehicle files in `calibration/`.')


def shipped_pair_text(st: Study) -> str:
    """Check the shipped calibrated pair now: a table of C1-C9 (study checks, simplified)."""
    found = metrics.evaluate({name: {} for name in CALIBRATED}, 'simplified',
                             compiled=st.compiled, files=CALIBRATED)
    rows = ['| claim | holds | number |', '|---|---|---|']
    for cid, claim, number in metrics.CLAIMS:
        value = found.get(f'value_{cid}')
        shown = '-' if value is None else f'{value:.4g}'
        rows.append(f"| {cid}: {claim} | {'yes' if found.get(f'holds_{cid}') else 'no'} | "
                    f'{shown} ({number}) |')
    held = sum(bool(found.get(f'holds_{cid}')) for cid, _c, _n in metrics.CLAIMS)
    files = ', '.join(f'`config/vehicles/calibrated/{os.path.basename(p)}`'
                      for p in CALIBRATED.values())
    return (f'**Does a plausible pair reproduce all the paper\'s conclusions?** The pair of the '
            f'full calibration over every ranged parameter ({files}, written by `{FULL_COMMAND}`'
            f'; each changed number carries its old value, range and reason in its `source`), '
            f'checked now by the study\'s own conclusion checks: {held} of '
            f'{len(metrics.CLAIMS)} hold.\n\n' + '\n'.join(rows))

