# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""One sample of a robustness study: a task in, one result row out (no Dask).

A row holds the sample's index, its parameter values, ``status`` ('ok' or 'failed'), ``error``
(the failure reason, '' when ok) and every metric of :mod:`metrics`. A failure of the sample
(a trim that does not converge, a parameter set the loader refuses, a numerical error) is caught
here and becomes the row's reason: a study never has a silent gap. The function is pure, so a
retried or re-run task gives the same row.
"""

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.robustness import metrics
from mp3_analysis.robustness.space import Parameter
from mp3_analysis.robustness.space import overrides as sample_overrides


@dataclass(frozen=True)
class Task:
    """Everything a worker needs for one sample (picklable; parameters by column)."""

    sample: int
    names: tuple[str, ...]                  # parameter column names
    values: tuple[float, ...]               # their values (SI units)
    overrides: dict[str, dict[str, float]]  # vehicle -> {key: value}
    variant: str = 'simplified'
    grid: metrics.Grid = field(default_factory=metrics.Grid)
    compiled: bool = False  # compiled libraries from the cache (see metrics.evaluate)


def make_tasks(params: Sequence[Parameter], matrix: NDArray[np.float64], vehicles: Sequence[str],
               variant: str, grid: metrics.Grid, indices: Iterable[int],
               compiled: bool = False) -> list[Task]:
    """Tasks for the rows ``indices`` of the sample matrix."""
    names = tuple(p.name for p in params)
    return [Task(int(i), names, tuple(float(x) for x in matrix[i]),
                 sample_overrides(params, matrix[i], vehicles), variant, grid, compiled)
            for i in indices]


def metric_columns(vehicles: Sequence[str]) -> list[str]:
    """Metric columns of a row, in order."""
    return metrics.critical_columns(vehicles) + metrics.claim_columns(vehicles)


def run_sample(task: Task) -> dict[str, Any]:
    """Evaluate one sample; never raises for a failure of the sample itself.

    Returns
    -------
    dict
        the row: ``sample``, the parameter columns, ``status``, ``error`` and the metrics
        (None where absent or when the sample failed).
    """
    row: dict[str, Any] = {'sample': task.sample, **dict(zip(task.names, task.values))}
    cols = metric_columns(list(task.overrides))
    try:
        found = metrics.evaluate(task.overrides, task.variant, task.grid, task.compiled)
    except Exception as exc:  # noqa: BLE001 - the reason goes into the row, never a gap
        reason = ' '.join(str(exc).split()) or exc.__class__.__name__
        row.update(status='failed', error=f'{exc.__class__.__name__}: {reason}'[:500])
        row.update({c: None for c in cols})
        return row
    row.update(status='ok', error='')
    row.update({c: found.get(c) for c in cols})
    return row
