# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Outputs of a finished study: summary.csv, sobol.csv, figures, report.md and report.html.

The HTML is the Markdown rendered by markdown-it-py (CommonMark with tables), the figures
linked beside it in the study folder.
"""

import csv
import math
import os
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from markdown_it import MarkdownIt

from mp3_analysis.robustness import figures, metrics
from mp3_analysis.robustness.space import Parameter
from mp3_analysis.robustness.summary import (
    DECIDING_FIELDS,
    SOBOL_FIELDS,
    deciding_parameters,
    SUMMARY_FIELDS,
    conclusion_summary,
    sensitivity_outputs,
    sobol_indices,
)

HTML_HEAD = ('<!doctype html><html><head><meta charset="utf-8"><title>{title}</title><style>'
             'body{{font-family:sans-serif;max-width:1000px;margin:auto;padding:0 1em}}'
             'table{{border-collapse:collapse}}td,th{{border:1px solid #999;padding:3px 6px}}'
             'img{{max-width:100%}}</style></head><body>\n')


def write_csv(path: str, rows: Iterable[Mapping[str, Any]], fields: Sequence[str]) -> None:
    """Write dict rows (floats with repr) to ``path``."""
    with open(path, 'w', newline='') as fh:
        w = csv.writer(fh, lineterminator='\n')
        w.writerow(fields)
        for r in rows:
            w.writerow(['' if r.get(k) is None else repr(r[k]) if isinstance(r[k], float)
                        else r[k] for k in fields])


def write_outputs(out_dir: str, rows: Sequence[Mapping[str, Any]], params: Sequence[Parameter],
                  manifest: Mapping[str, Any], columns: Sequence[str]) -> str:
    """Write every output of the study from its rows; return the report's path."""
    summary = conclusion_summary(rows)
    write_csv(os.path.join(out_dir, 'summary.csv'), summary, SUMMARY_FIELDS)
    table: list[dict[str, Any]] = []
    skipped: dict[str, str] = {}
    if manifest['method'] == 'sobol':
        table, skipped = sobol_indices(rows, params, sensitivity_outputs(columns),
                                       seed=manifest['seed'], groups=manifest.get('groups'))
        write_csv(os.path.join(out_dir, 'sobol.csv'), table, SOBOL_FIELDS)
    deciding = deciding_parameters(rows, params, [c for c in columns
                                                  if c.startswith('value_')])
    write_csv(os.path.join(out_dir, 'deciding.csv'), deciding, DECIDING_FIELDS)
    figs: list[figures.Figure] = []
    vehicles = manifest['vehicles']
    for veh in vehicles:
        figs.append(figures.critical_histograms(rows, veh, out_dir))
    if table:
        crit = [c for c in columns if c.startswith('v_')]
        claims = [c for c in columns if c.startswith(('value_', 'holds_'))]
        figs.append(figures.sobol_bars(table, crit, out_dir, 'sobol_critical',
                                       'Sobol indices of the critical speeds'))
        figs.append(figures.sobol_bars(table, claims, out_dir, 'sobol_conclusions',
                                       'Sobol indices of the conclusion checks'))
    for veh in vehicles:
        figs.append(figures.influence_scatter(rows, params, veh, out_dir, table))
    md = render_markdown(rows, params, manifest, summary, table, skipped,
                         [f for f in figs if f], deciding)
    with open(os.path.join(out_dir, 'report.md'), 'w') as fh:
        fh.write(md)
    html = MarkdownIt('commonmark').enable('table').render(md)
    with open(os.path.join(out_dir, 'report.html'), 'w') as fh:
        fh.write(HTML_HEAD.format(title='mp3_stability robustness study') + html
                 + '</body></html>\n')
    return os.path.join(out_dir, 'report.md')


def _num(x: float | None, fmt: str = '.3g') -> str:
    return '-' if x is None or (isinstance(x, float) and not math.isfinite(x)) \
        else format(x, fmt)


def _settings(rows: Sequence[Mapping[str, Any]], params: Sequence[Parameter],
              manifest: Mapping[str, Any]) -> list[str]:
    g = manifest['grid']
    lines = ['# Robustness of the paper\'s conclusions (SAE 2008-32-0062)', '',
             (f"Vehicles: {', '.join(f'`{v}`' for v in manifest['vehicles'])}; "
             f"{manifest['model']} model; {manifest['method']} sampling, seed "
             f"{manifest['seed']}, {manifest['rows']} samples over {len(params)} parameters. "
             f"Speed grid: straight {len(g['straight'])} speeds "
             f"{min(g['straight']):g}-{max(g['straight']):g} m/s, turns {g['turn_points']} "
             'speeds up to the 40 deg lean limit.'), '',
             ('A parameter that every vehicle has with the same nominal value and range (the '
             'rider, the shared rear unit) is *shared*: one column, the same value in every '
             'vehicle of a sample, so the comparison stays paired.'), '',
             '| parameter | low | nominal | high | unit | shared | source |',
             '|---|---|---|---|---|---|---|']
    for p in params:
        lines.append(f'| `{p.name}` | {p.low:g} | {p.nominal:g} | {p.high:g} | {p.unit} | '
                     f"{'yes' if p.shared else 'no'} | {p.source} |")
    failed = [r for r in rows if r['status'] != 'ok']
    lines += ['', f'{len(rows) - len(failed)} samples succeeded, {len(failed)} failed.']
    if failed:
        lines += ['', '| failure reason | samples |', '|---|---|']
        for why, n in Counter(r['error'] for r in failed).most_common(10):
            lines.append(f"| {why.replace('|', '/')} | {n} |")
    return lines


def _conclusions(summary: Sequence[Mapping[str, Any]], manifest: Mapping[str, Any]) -> list[str]:
    lines = ['', '## Conclusions of the paper over the samples', '']
    if not summary:
        return lines + [('The conclusion checks compare `mp3` with `scooter_2w`: run with both '
                        'vehicles to evaluate them.')]
    lines += [('Share of the successful samples where each check of the study holds, with its '
              '95 % Wilson interval, and the number behind the check (median, 5-95 %).'), '',
              '| conclusion | holds in | 95 % interval | underlying number | median | 5-95 % |',
              '|---|---|---|---|---|---|']
    for s in summary:
        if not s['samples']:
            lines.append(f"| {s['conclusion']} | not evaluable in any sample | - | "
                         f"{s['value']} | - | - |")
            continue
        skipped = f", {s['not_evaluable']} not evaluable" if s['not_evaluable'] else ''
        lines.append(f"| {s['conclusion']} | {s['holds']}/{s['samples']} "
                     f"({100 * s['share']:.0f} %{skipped}) | {100 * s['ci95_low']:.0f}-"
                     f"{100 * s['ci95_high']:.0f} % | {s['value']} | "
                     f"{_num(s['value_median'])} | {_num(s['value_p05'])} to "
                     f"{_num(s['value_p95'])} |")
    return lines


def _sobol(table: Sequence[Mapping[str, Any]], skipped: Mapping[str, str],
           manifest: Mapping[str, Any]) -> list[str]:
    lines = ['', '## Which unknown decides', '']
    if manifest['method'] != 'sobol':
        return lines + [('Sobol indices need `--method sobol` (Saltelli sampling); the '
                        'scatters below use the largest rank correlation instead.')]
    lines += [('First-order (S1) and total (ST) Sobol indices (SALib, 95 % bootstrap '
              'intervals) of each output; the three largest ST are shown, all in `sobol.csv`.'),
              '', '| output | largest total indices ST (S1) |', '|---|---|']
    for out in dict.fromkeys(r['output'] for r in table):
        rs = sorted((r for r in table if r['output'] == out), key=lambda r: -r['ST'])[:3]
        lines.append(f'| `{out}` | ' + ', '.join(
            f"`{r['parameter']}` {r['ST']:.2f}±{r['ST_conf']:.2f} ({r['S1']:.2f})" for r in rs)
            + ' |')
    groups = manifest.get('groups')
    factors = len(set(groups)) if groups else len(manifest['parameters'])
    if groups:
        lines += ['', f'The {len(manifest["parameters"])} parameters are sampled as {factors} '
                  'families (Sobol groups: each index is a family\'s, e.g. `rider`, '
                  '`mp3:front_wheel.tyre`); the parameters within are ranked below.']
    base = manifest['rows'] // (factors + 2)
    if base < 128:
        lines += ['', f'With N = {base} base samples the estimates are indicative only (they '
                  'can leave [0, 1]); Sobol indices settle with N of several hundred.']
    never = [k for k, v in skipped.items() if v.startswith('absent in') and
             v.split()[2] == v.split()[4]]
    dropped = {k: v for k, v in skipped.items() if 'blocks dropped' in v}
    if dropped:
        lines += ['', 'Estimated on the complete Saltelli blocks only: ' + '; '.join(
            f'`{k}` {v}' for k, v in dropped.items()) + '.']
    skipped = {k: v for k, v in skipped.items() if k not in dropped}
    other = {k: v for k, v in skipped.items() if k not in never}
    if other:
        lines += ['', 'Not estimated (an index needs the output, varying, in every sample): '
                  + '; '.join(f'`{k}` {v}' for k, v in other.items()) + '.']
    if never:
        lines += ['', f'{len(never)} outputs never cross zero on the grid in any sample.']
    return lines


def _deciding(deciding: Sequence[Mapping[str, Any]]) -> list[str]:
    if not deciding:
        return []
    lines = ['', '## The ten parameters that decide each conclusion', '',
             ('Largest |Spearman rank correlation| of each parameter with the conclusion\'s '
              'number (its margin) over the successful samples (all in `deciding.csv`).'),
             '', '| conclusion number | parameters (rank correlation) |', '|---|---|']
    for out in dict.fromkeys(r['output'] for r in deciding):
        rs = [r for r in deciding if r['output'] == out]
        lines.append(f'| `{out}` | ' + ', '.join(
            f"`{r['parameter']}` {r['spearman']:+.2f}" for r in rs) + ' |')
    return lines


def render_markdown(rows: Sequence[Mapping[str, Any]], params: Sequence[Parameter],
                    manifest: Mapping[str, Any], summary: Sequence[Mapping[str, Any]],
                    table: Sequence[Mapping[str, Any]], skipped: Mapping[str, str],
                    figs: Sequence[tuple[str, str]],
                    deciding: Sequence[Mapping[str, Any]] = ()) -> str:
    """Return the report as Markdown."""
    lines = _settings(rows, params, manifest) + _conclusions(summary, manifest) \
        + _sobol(table, skipped, manifest) + _deciding(list(deciding))
    lines += ['', '## Figures', '']
    for png, caption in figs:
        lines += [f'### {caption}', '', f'![{caption}]({png})', '']
    lines += ['## Files', '', '`samples.parquet` (one row per sample, sorted; also streamed '
              'as `samples.csv`), `summary.csv`, '
              + ('`sobol.csv`, ' if manifest['method'] == 'sobol' else '')
              + '`run.json` (what defines the samples; `--resume` checks it).', '',
              'Critical speeds: `v_unstable_<mode>_<where>_<vehicle>` is the first speed '
              'where the mode turns unstable as speed rises, `v_stable_...` where it turns '
              'stable; empty when it does not cross on the grid. Conclusion columns: '
              '`holds_<id>` and `value_<id>` (' + ', '.join(
                  f'`{cid}`: {unit}' for cid, _c, unit in metrics.CLAIMS) + '); '
              + '; '.join(f'`{col}`: {text}' for col, text in metrics.EXTRA_VALUES.items())
              + '.']
    return '\n'.join(lines) + '\n'


