# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The calibration's report page (Markdown and HTML) and its JSON summary."""

import json
import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from markdown_it import MarkdownIt

from mp3_analysis.calibration.margins import MARGINS
from mp3_analysis.calibration.problem import Problem


def weave_drivers(problem: Problem, gradients: Mapping[str, np.ndarray],
                  top: int = 10) -> list[tuple[str, float]]:
    """Return the ``top`` range-scaled effects on the scooter_2w weave real part at 50 m/s.

    From the exact gradient of the margin ``C2.unstable_at_50`` (= Re lambda_weave(50 m/s)):
    (parameter, d Re lambda / du = the change over the whole range, 1/s).
    """
    g = gradients.get('C2.unstable_at_50')
    if g is None:
        return []
    order = np.argsort(-np.abs(g))[:top]
    return [(problem.params[j].name, float(g[j])) for j in order]


def _claim_lines(summary: Mapping[str, Any]) -> list[str]:
    lines = ['| claim | margins at nominal | margins at the result | study check at the result '
             '| feasible within the ranges | binding bounds (first-order distance past them, '
             'range units) |', '|---|---|---|---|---|---|']
    for c in summary['claims']:
        bind = '; '.join(
            f"{name}: " + ', '.join(f'`{p}` ({side})' for p, side, _g in info['bounds'][:6])
            + (f" ({info['past_bounds']:.2f})" if info['past_bounds'] is not None else
               ' (free directions remain)' if info.get('free') else '')
            for name, info in c['binding'].items()) or '-'
        lines.append(f"| {c['claim']} | {c['nominal']} | {c['result']} | {c['study']} | "
                     f"{c['feasible']} | {bind} |")
    return lines


def write_report(out_dir: str, summary: dict[str, Any], changes: Sequence[Mapping[str, Any]],
                 drivers: Sequence[tuple[str, float]]) -> str:
    """Write ``calibration.json``, ``report.md`` and ``report.html`` into ``out_dir``."""
    with open(os.path.join(out_dir, 'calibration.json'), 'w', encoding='utf-8') as fh:
        json.dump(summary | {'changes': changes, 'weave_drivers': drivers}, fh, indent=1)
    lines = ['# Calibration to the paper\'s conclusions', '',
             f"Claims constrained: {', '.join(summary['constrained'])}; variables: "
             f"{summary['variables']} parameter columns (shared parts of the pair move "
             'together), range-normalised; plausibility = distance from the nominal pair '
             f"(result: {summary['distance']:.3f}). Optimiser: SLSQP on exact gradients, "
             f"{summary['starts']} start(s), {summary['evaluations']} evaluations, "
             f"message: {summary['message']}.", '']
    lines += _claim_lines(summary)
    lines += ['', '## Changed numbers', '']
    if changes:
        lines += ['| vehicle | key | old | new | range |', '|---|---|---|---|---|']
        lines += [f"| {c['vehicle']} | `{c['key']}` | {c['old']:.6g} | {c['new']:.6g} | "
                  f"{c['low']:.6g}..{c['high']:.6g} |" for c in changes]
    else:
        lines += ['None: the nominal pair already meets the constrained claims.']
    lines += ['', '## What moves the two-wheeler\'s high-speed weave', '',
              'Range-scaled exact derivatives of the scooter_2w weave real part at 50 m/s '
              '(1/s over each parameter\'s whole range; positive = destabilising), at the '
              'nominal pair:', '', '| parameter | d Re / d(range) (1/s) |', '|---|---|']
    lines += [f'| `{name}` | {value:+.3f} |' for name, value in drivers]
    lines += ['', summary.get('explanation', '')]
    md = '\n'.join(lines) + '\n'
    with open(os.path.join(out_dir, 'report.md'), 'w', encoding='utf-8') as fh:
        fh.write(md)
    html = MarkdownIt('commonmark').enable('table').render(md)
    with open(os.path.join(out_dir, 'report.html'), 'w', encoding='utf-8') as fh:
        fh.write('<!doctype html><html><head><meta charset="utf-8"><title>calibration'
                 '</title></head><body>' + html + '</body></html>\n')
    return os.path.join(out_dir, 'report.md')


FEASIBILITY_FIELDS = ('claim', 'feasible', 'study', 'nominal', 'result', 'distance', 'changed',
                      'evaluations', 'moved', 'binding')


def write_feasibility(out_dir: str, rows: Sequence[Mapping[str, Any]]) -> str:
    """Write ``feasibility.csv`` and append the per-claim section to ``report.md``/``.html``.

    One row per claim calibrated alone (``calibrate --each``): feasible within the ranges or
    not, the study's verdict at its nearest pair, margins at nominal and there, the distance
    (range units), the numbers changed, the five largest moves (range units) and, where the
    margin stays negative, the binding bounds with the first-order distance past them.
    """
    import csv

    def text(row: Mapping[str, Any], key: str) -> str:
        value = row.get(key)
        if key == 'moved':
            return '; '.join(f'{n} {d:+.3f}' for n, d in value or [])
        if key == 'binding':
            return '; '.join(
                f"{name}: " + ', '.join(f'{p} ({side})' for p, side, _g in info['bounds'][:6])
                + (f" past by {info['past_bounds']:.3f}" if info['past_bounds'] is not None
                   else ' (free directions remain)' if info.get('free') else '')
                for name, info in (value or {}).items())
        return f'{value:.4g}' if isinstance(value, float) else str(value)
    path = os.path.join(out_dir, 'feasibility.csv')
    with open(path, 'w', newline='', encoding='utf-8') as fh:
        writer = csv.writer(fh, lineterminator='\n')
        writer.writerow(FEASIBILITY_FIELDS)
        for row in rows:
            writer.writerow([text(row, k) for k in FEASIBILITY_FIELDS])
    lines = ['', '## Each claim alone', '',
             'Each constrained claim calibrated by itself from the nominal pair (`--each`): '
             'whether a pair within the ranges meets it, the study check at that nearest pair, '
             'how far it lies (range units), the largest moves, and the bounds that bind where '
             'the margin stays negative (`feasibility.csv`).', '',
             '| claim | feasible within the ranges | study check | margins nominal -> result '
             '| distance | numbers changed | largest moves (range units) | binding bounds |',
             '|---|---|---|---|---|---|---|---|']
    lines += [f"| {r['claim']} | {text(r, 'feasible')} | {text(r, 'study')} | "
              f"{text(r, 'nominal')} -> {text(r, 'result')} | {text(r, 'distance')} | "
              f"{text(r, 'changed')} | {text(r, 'moved') or '-'} | "
              f"{text(r, 'binding') or '-'} |" for r in rows]
    md_path = os.path.join(out_dir, 'report.md')
    with open(md_path, encoding='utf-8') as fh:
        md = fh.read() + '\n'.join(lines) + '\n'
    with open(md_path, 'w', encoding='utf-8') as fh:
        fh.write(md)
    html = MarkdownIt('commonmark').enable('table').render(md)
    with open(os.path.join(out_dir, 'report.html'), 'w', encoding='utf-8') as fh:
        fh.write('<!doctype html><html><head><meta charset="utf-8"><title>calibration'
                 '</title></head><body>' + html + '</body></html>\n')
    return path


def margin_text(values: Mapping[str, float], claim: str) -> str:
    """'name value unit' for the margins of ``claim`` (>= 0 holds)."""
    return ', '.join(f'{name} {values[name]:+.3g} {unit}'
                     for name, _fn, unit, _b in MARGINS[claim] if name in values)
