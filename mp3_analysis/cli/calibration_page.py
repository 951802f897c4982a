# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's calibration page: can a plausible pair reproduce all the paper's conclusions.

A quick calibration (`mp3-stability calibrate`) over the parameters the exact sensitivities
rank first for the weave and wobble (:data:`PARAMETERS`), all claims, into
``<study folder>/calibration/``; the page shows per claim whether it can be met, which bounds
bind, and the nearest pair's changes.
"""

import argparse
import json
import os

from mp3_analysis.cli import calibrate as cli
from mp3_analysis.study import Study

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
    met = [c['claim'] for c in result['claims'] if c['study'] == 'holds']
    missed = [c['claim'] for c in result['claims'] if c['study'] != 'holds']
    head = (f"Over {', '.join(f'`{p}`' for p in PARAMETERS)} (range-normalised, shared by the "
            f"pair), the nearest pair found ({result['changed']} of {result['variables']} "
            f"columns moved, distance {result['distance']:.2f}) meets {', '.join(met) or 'none'}"
            f"; not met together: {', '.join(missed) or 'none'}. Full output: "
            '[calibration/report.html](calibration/report.html), calibrated vehicle files in '
            '`calibration/`.')
    return title, head + '\n\n' + body.replace('\n# ', '\n### ').replace('\n## ', '\n#### ')
