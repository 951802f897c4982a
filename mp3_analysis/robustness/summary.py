# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""What the samples say: share of samples where each conclusion holds, Sobol indices (no Dask).

* :func:`conclusion_summary`: per conclusion, the share of the successful samples where it
  holds, with the 95 % Wilson score interval (:meth:`scipy.stats.binomtest` ``proportion_ci``),
  and the median and 5-95 % range of its underlying number.
* :func:`sobol_indices`: per output (critical speed, conclusion number, conclusion as a 0/1
  indicator: which unknown decides it), first-order S1 and total ST Sobol indices with their
  95 % bootstrap intervals, from :func:`SALib.analyze.sobol.analyze` on the Saltelli rows.
  An output that is absent (no crossing on the grid, a failed sample) in any row has no
  estimate; it is listed with the reason instead of being computed on a biased subset.
"""

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray
from SALib.analyze import sobol as sobol_analyze
from scipy.stats import binomtest, spearmanr

from mp3_analysis.robustness import metrics
from mp3_analysis.robustness.space import Parameter

Row = Mapping[str, Any]

SUMMARY_FIELDS = ['claim', 'conclusion', 'samples', 'not_evaluable', 'holds', 'share',
                  'ci95_low', 'ci95_high', 'value', 'value_median', 'value_p05', 'value_p95']
SOBOL_FIELDS = ['output', 'parameter', 'S1', 'S1_conf', 'ST', 'ST_conf']


def ok_rows(rows: Sequence[Row]) -> list[Row]:
    """Return the rows of successful samples, sorted by sample."""
    return sorted((r for r in rows if r['status'] == 'ok'), key=lambda r: r['sample'])


def conclusion_summary(rows: Sequence[Row]) -> list[dict[str, Any]]:
    """One dict per conclusion check (see SUMMARY_FIELDS); empty without the checks.

    The share counts the successful samples where the check could be evaluated (a sample in
    which a branch it needs is absent counts under ``not_evaluable``).
    """
    good = ok_rows(rows)
    if not good or f'holds_{metrics.CLAIMS[0][0]}' not in good[0]:
        return []
    out = []
    for cid, claim, number in metrics.CLAIMS:
        flags = [r.get(f'holds_{cid}') for r in good]
        known = [f for f in flags if f is not None]
        n, k = len(known), int(sum(known))
        low: float | None = None
        high: float | None = None
        share: float | None = None
        if n:
            ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method='wilson')
            low, high, share = float(ci.low), float(ci.high), k / n
        vals = np.array([r[f'value_{cid}'] for r in good
                         if r.get(f'value_{cid}') is not None], dtype=float)
        q: list[float | None] = [float(x) for x in np.percentile(vals, [50, 5, 95])] \
            if vals.size else [None] * 3
        out.append({'claim': cid, 'conclusion': claim, 'samples': n,
                    'not_evaluable': len(flags) - n, 'holds': k, 'share': share,
                    'ci95_low': low, 'ci95_high': high, 'value': number,
                    'value_median': q[0], 'value_p05': q[1], 'value_p95': q[2]})
    return out


def sensitivity_outputs(columns: Sequence[str]) -> list[str]:
    """Return the outputs to estimate: critical speeds, conclusion numbers and flags."""
    return [c for c in columns if c.startswith(('v_', 'value_', 'holds_'))]


def output_matrix(rows: Sequence[Row], output: str,
                  block: int | None = None) -> tuple[NDArray[np.float64] | None, str]:
    """(values in sample order, reason) for one output; values None when not estimable.

    ``block`` (the Saltelli block, factors + 2 rows per base sample): a block with a failed
    sample or an absent value is dropped whole, which leaves the estimator unbiased with a
    smaller N (the reason then says how many); without it any gap refuses the output.
    """
    if not rows:
        return None, 'no sample'
    bad = [r['status'] != 'ok' or r.get(output) is None for r in rows]
    note = ''
    if block and any(bad) and not all(bad) and len(rows) % block == 0:
        keep = [i for i in range(0, len(rows), block) if not any(bad[i:i + block])]
        if len(keep) < 2:
            return None, f'fewer than 2 complete Saltelli blocks of {len(rows) // block}'
        note = f'{len(rows) // block - len(keep)} of {len(rows) // block} blocks dropped'
        rows = [r for i in keep for r in rows[i:i + block]]
        bad = [False] * len(rows)
    vals = [r.get(output) for r in rows]
    failed = sum(r['status'] != 'ok' for r in rows)
    if failed:
        return None, f'{failed} failed sample(s)'
    missing = sum(v is None for v in vals)
    if missing:
        return None, f'absent in {missing} of {len(vals)} samples'
    y = np.array(vals, dtype=float)
    if np.ptp(y) == 0:
        return None, f'constant ({y[0]:g}) over the samples'
    return y, note


def sobol_indices(rows: Sequence[Row], params: Sequence[Parameter], outputs: Sequence[str],
                  seed: int = 0, groups: Sequence[str] | None = None,
                  ) -> tuple[list[dict[str, Any]], dict[str, str]]:
    """Sobol indices of every estimable output.

    Parameters
    ----------
    rows : list of dict
        every row of a ``--method sobol`` study (Saltelli order by ``sample``).
    params : list of Parameter
    outputs : list of str
    seed : int
        the study's seed (>= 0); SALib's bootstrap uses seed + 1, so the intervals repeat.
    groups : list of str, optional
        the family of each parameter when the design is grouped (run.json ``groups``): the
        indices are then per family, ``parameter`` holding the family's name.

    Returns
    -------
    (list of dict, dict)
        rows of SOBOL_FIELDS, and {output: reason} for the outputs not estimated (or
        estimated on fewer blocks: the reason says so).
    """
    rows = sorted(rows, key=lambda r: r['sample'])
    problem: dict[str, Any] = {'num_vars': len(params), 'names': [p.name for p in params],
               'bounds': [[p.low, p.high] for p in params]}
    names = [p.name for p in params]
    if groups:
        problem['groups'] = list(groups)
        names = list(dict.fromkeys(groups))
    block = len(names) + 2
    table: list[dict[str, Any]] = []
    skipped: dict[str, str] = {}
    for out in outputs:
        y, why = output_matrix(rows, out, block)
        if why:
            skipped[out] = why
        if y is None:
            continue
        with np.errstate(all='ignore'):
            # SALib seeds its bootstrap only for a truthy seed: seed 0 would be random
            si = sobol_analyze.analyze(problem, y, calc_second_order=False, conf_level=0.95,
                                       seed=seed + 1)
        for j, name in enumerate(names):
            table.append({'output': out, 'parameter': name, 'S1': float(si['S1'][j]),
                              'S1_conf': float(si['S1_conf'][j]), 'ST': float(si['ST'][j]),
                              'ST_conf': float(si['ST_conf'][j])})
    return table, skipped


DECIDING_FIELDS = ['output', 'rank', 'parameter', 'family', 'spearman', 'samples']


def deciding_parameters(rows: Sequence[Row], params: Sequence[Parameter], outputs: Sequence[str],
                        top: int = 10) -> list[dict[str, Any]]:
    """Return the ``top`` parameters deciding each output: largest |Spearman rank correlation|.

    Over the successful samples where the output exists (every row of any design: each
    parameter column is spread over its range). Rows of :data:`DECIDING_FIELDS`.
    """
    from mp3_analysis.robustness.space import family
    table = []
    for out in outputs:
        pairs = [r for r in rows if r['status'] == 'ok' and r.get(out) is not None]
        if len(pairs) < 8:
            continue
        y = np.array([float(r[out]) for r in pairs])
        if np.ptp(y) == 0:
            continue
        scores = []
        for p in params:
            x = np.array([float(r[p.name]) for r in pairs])
            rho = spearmanr(x, y).statistic if np.ptp(x) > 0 else 0.0
            scores.append((abs(rho) if math.isfinite(rho) else 0.0, rho, p))
        scores.sort(key=lambda s: -s[0])
        for k, (_a, rho, p) in enumerate(scores[:top], 1):
            table.append({'output': out, 'rank': k, 'parameter': p.name, 'family': family(p),
                          'spearman': float(rho), 'samples': len(pairs)})
    return table


def most_influential(rows: Sequence[Row], params: Sequence[Parameter], output: str,
                     sobol_table: Sequence[Row] | None = None) -> str | None:
    """Return the parameter that matters most for ``output``.

    The largest total Sobol index ST, else (no indices) the largest |Spearman rank
    correlation| over the successful samples.
    """
    names = {p.name for p in params}      # (a grouped design's indices are per family)
    ranked = [r for r in (sobol_table or []) if r['output'] == output
              and math.isfinite(r['ST']) and r['parameter'] in names]
    if ranked:
        return max(ranked, key=lambda r: r['ST'])['parameter']
    pairs = [(r, r.get(output)) for r in rows if r['status'] == 'ok'
             and r.get(output) is not None]
    if len(pairs) < 3:
        return None
    y = np.array([v for _r, v in pairs], dtype=float)
    if np.ptp(y) == 0:
        return None
    best, score = None, -1.0
    for p in params:
        x = np.array([r[p.name] for r, _v in pairs], dtype=float)
        rho = spearmanr(x, y).statistic if np.ptp(x) > 0 else 0.0
        if math.isfinite(rho) and abs(rho) > score:
            best, score = p.name, abs(rho)
    return best
