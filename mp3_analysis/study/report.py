# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's outputs: Markdown report, HTML (markdown-it-py, figures inline), JSON, MCAP."""

import base64
import json
import math
import os
import re
from collections.abc import Mapping, Sequence
from typing import Any

from markdown_it import MarkdownIt

from mp3_analysis.recording.mcap_log import McapLogger
from mp3_analysis.study.claims import ClaimRow
from mp3_analysis.study.sweeps import VEHICLES, Overrides, Study
from mp3_sim import operating_point
from mp3_sim.trim import TrimResult

CLAIM_COLUMNS = (('id', 'check'), ('claim', 'the paper says'), ('quantity', 'quantity'),
                 ('speed_range', 'speed range'), ('threshold', 'test'), ('ours', 'our value'),
                 ('verdict', 'verdict'))
INTRO = ('Vehicles: `mp3` (MP3-like three-wheeler from public data and estimates, not Piaggio '
         'data) and `scooter_2w` (the two-wheeler with the same rear, main body and rider). '
         'Models: simplified (locked suspensions, rigid thin tyres, as the paper) and full '
         '14-DOF. Tyres: Magic Formula (Sharp 2004 motorcycle formula, scaled estimates) with '
         'relaxation. Modes are branches followed in speed and named once (capsize, weave, '
         'wobble); where a branch changes character, the events table says so.')


def _cell(text: object) -> str:
    return str(text).replace('|', '\\|').replace('\n', ' ')


def table(rows: Sequence[Mapping[str, Any]], columns: Sequence[tuple[str, str]]) -> list[str]:
    """Markdown table of ``rows`` (dicts) with ``columns`` [(key, header)]."""
    out = ['| ' + ' | '.join(h for _k, h in columns) + ' |',
           '|' + '---|' * len(columns)]
    out += ['| ' + ' | '.join(_cell(r.get(k, '')) for k, _h in columns) + ' |' for r in rows]
    return out


def markdown(st: Study, claims: Sequence[ClaimRow], elapsed: float, *,
             pages: Sequence[tuple[str, str]] = ()) -> str:
    """Return the report as Markdown: claims table, notes, events, driver check, figures."""
    lines = ['# Stability of a tilting three-wheeler: the study of SAE 2008-32-0062', '',
             INTRO, '', f'Computed in {elapsed:.0f} s.', '',
             '## Conclusions of the paper, checked', '']
    lines += table(claims, CLAIM_COLUMNS)
    notes = [f"- {c['id']}: {c['note']}" for c in claims if c.get('note')]
    lines += [''] + notes if notes else []
    lines += ['', 'The parameter sets are estimates (see config/vehicles/*.yaml): where a '
              'conclusion does not hold, it does not hold *for these numbers*; the paper used '
              'Piaggio data that are not public.', '']
    lines += _events_section(st) + _driver_section(st)
    for title, text in pages:
        lines += ['', f'## {title}', '', text]
    lines += ['', '## Figures', '']
    for png, caption in st.figures:
        lines += [f'### {caption}', '', f'![{caption}]({png})', '', f'Data: `{png[:-4]}.csv`',
                  '']
    return '\n'.join(lines) + '\n'


def _events_section(st: Study) -> list[str]:
    """Return the short events table: the main modes changing branch, appearing, leaving.

    Merges and splits of a root carrying one of them are listed too (the weave's birth);
    the full list of every branch's events is what `mp3-stability events` prints.
    """
    rows = []
    for key, sw in st.sweeps():
        _, name, variant, radius, ov = key
        for ev in sw.events:
            main = [m for m in ev['modes'].split(';') if m in ('capsize', 'weave', 'wobble')]
            if ev['kind'] == 'near_crossing' or not main:
                continue
            what = ev['detail'] or f"{ev['re']:+.2f} {ev['im']:+.2f}j 1/s"
            rows.append(dict(sweep=f"{name} {variant} "
                             f"{'straight' if math.isinf(radius) else f'R={radius:g} m'}"
                             + (f" ({';'.join(ov)})" if ov else ''),
                             kind=ev['kind'], speed=f"{ev['speed_mps']:.2f}",
                             modes=main[0], what=what))
    head = ['## Events of capsize, weave and wobble', '',
            'A mode is what a root *is* at its speed (its eigenvector content and eigenvalue '
            'against the vehicle\'s own scales); a branch is a root followed in speed. An '
            'exchange is a mode moving from one branch to another (a veering or a '
            'coalescence), appear and vanish a mode given to, or given up by, a root (e.g. '
            'one that becomes mainly in-plane in a turn); a merge is two real roots becoming '
            'a pair, a split the reverse. `mp3-stability events` lists every branch\'s '
            'events.', '']
    return head + table(rows, (('sweep', 'sweep'), ('kind', 'event'),
                               ('speed', 'speed (m/s)'), ('modes', 'mode'),
                               ('what', 'what happens'))) + ['']


def _driver_section(st: Study) -> list[str]:
    """Trim solver against the paper's virtual driver (R = 13 m)."""
    lines = ['## Steady states two ways: trim solver and virtual driver', '',
             "R = 13 m, simplified models. The virtual driver (the paper's method) settles on "
             'the circle at 4 m/s and accelerates at 0.2 m/s^2; the trim solver solves the '
             'steady-state equations directly (Newton, exact Jacobian). Differences are '
             'driver minus trim.', '']
    rows = []
    for name, _label in VEHICLES:
        for d in st.results.get(('driver', name, 13.0), []):
            rows.append(dict(
                vehicle=name, speed=f"{d['speed_mps']:g}",
                roll=f"{math.degrees(d['roll_rad_diff']):+.2f}",
                steer=f"{math.degrees(d['steer_rad_driver']):.2f} / "
                      f"{math.degrees(d['steer_rad_trim']):.2f}",
                torque=f"{d['steering_torque_nm_driver']:.1f} / "
                       f"{d['steering_torque_nm_trim']:.1f}"))
    lines += table(rows, (('vehicle', 'vehicle'), ('speed', 'speed (m/s)'),
                          ('roll', 'roll diff (deg)'), ('steer', 'steer driver / trim (deg)'),
                          ('torque', 'steering torque driver / trim (N m)')))
    return lines + ['', 'The virtual driver samples a slow ramp, so it trails the steady state '
                    'slightly: the differences grow with speed and with the ramp rate.']


def html(md_text: str, folder: str) -> str:
    """HTML of the Markdown report (CommonMark + tables), PNGs inlined as data URIs."""
    body = MarkdownIt('commonmark').enable('table').render(md_text)

    def inline(match: re.Match[str]) -> str:
        with open(os.path.join(folder, match.group(1)), 'rb') as fh:
            return 'src="data:image/png;base64,' + base64.b64encode(fh.read()).decode() + '"'
    body = re.sub(r'src="([^"/]+\.png)"', inline, body)
    return ('<!doctype html><html><head><meta charset="utf-8"><title>mp3_stability study'
            '</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto}'
            'table{border-collapse:collapse}td,th{border:1px solid #999;padding:4px}'
            'img{max-width:100%}</style></head><body>\n' + body + '</body></html>\n')


def write(st: Study, claims: Sequence[ClaimRow], elapsed: float, *,
          pages: Sequence[tuple[str, str]] = ()) -> None:
    """Write report.md, report.html, conclusions.json and study.mcap into the study folder."""
    md = markdown(st, claims, elapsed, pages=pages)
    with open(os.path.join(st.out, 'report.md'), 'w') as fh:
        fh.write(md)
    with open(os.path.join(st.out, 'report.html'), 'w') as fh:
        fh.write(html(md, st.out))
    with open(os.path.join(st.out, 'conclusions.json'), 'w') as fh:
        json.dump(claims, fh, indent=1)
    write_mcap(st, claims)


def _study_point(trim: TrimResult, rows: Sequence[Mapping[str, Any]], name: str, variant: str,
                 overrides: Overrides) -> dict[str, Any]:
    """ModalAnalysis fields of one sweep point: both roots of each pair, with their branch."""
    lams, modes, branches = [], [], []
    for r in rows:
        roots = [complex(r['re'], r['im'])]
        if r['im'] > 0:
            roots.append(complex(r['re'], -r['im']))
        for lam in roots:
            lams.append(lam)
            modes.append(r['mode'])
            branches.append(r['branch'])
    note = 'steady state of the study sweep' + (
        f' (overrides: {", ".join(overrides)})' if overrides else '')
    res = operating_point.from_trim(trim, lams, modes, note=note)
    return operating_point.modal_analysis_fields(res, vehicle=name, variant=variant,
                                                 branches=branches)


def write_mcap(st: Study, claims: Sequence[ClaimRow]) -> None:
    """Typed results (ModalAnalysis, one per sweep point) and the claims as JSON, for Foxglove.

    ``/mp3/study/eigen`` carries mp3_stability_interfaces/msg/ModalAnalysis (log times 1 ms
    apart, in sweep order); ``/mp3/study/conclusions`` the claims table as JSON text (its
    rows have no fixed shape).
    """
    with McapLogger(os.path.join(st.out, 'study.mcap')) as log:
        t = 0
        for (_, name, variant, _radius, ov), sw in st.sweeps():
            rows = sw.rows()
            for trim in sw.trims:
                log.write_ros_fields('/mp3/study/eigen', operating_point.MODAL_ANALYSIS_TYPE,
                                     _study_point(trim, [r for r in rows
                                                         if r['speed_mps'] == trim.speed],
                                                  name, variant, list(ov)), t)
                t += 1_000_000
        log.write_json('/mp3/study/conclusions', {'conclusions': claims}, t)
