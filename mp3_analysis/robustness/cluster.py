# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Dask distributed: a client on a local or an existing cluster, and the sample tasks on it.

The default is a :class:`distributed.LocalCluster` of K single-threaded worker processes (one
sweep is single-threaded Python; processes sidestep the GIL). ``--scheduler tcp://HOST:PORT``
connects to any running scheduler instead: one started by hand (``dask scheduler`` and ``dask
worker``), by dask-jobqueue on an HPC batch system or by dask-kubernetes; the tasks are the
same (see docs/numerics.md). Each sample is one task with a key of its own; Dask re-runs the
task of a worker that dies (up to ``distributed.scheduler.allowed-failures`` deaths per task),
and ``retries`` covers a task that raises (a sample's own failure never raises: it is a row).
"""

import logging
import os
import uuid
from collections.abc import Callable, Sequence
from typing import Any

from distributed import Client, LocalCluster, as_completed

from mp3_analysis.robustness.evaluate import Task, metric_columns, run_sample
from mp3_sim.errors import InputError
from mp3_sim.net import LOOPBACK_HOST, wide_bind_warning

#: The local cluster's dashboard: on this machine only (it has no authentication).
DEFAULT_DASHBOARD = f'{LOOPBACK_HOST}:8787'
log = logging.getLogger(__name__)


def open_client(workers: int | None = None, scheduler: str | None = None, timeout: float = 10.0,
                dashboard: str = DEFAULT_DASHBOARD, host: str = LOOPBACK_HOST,
                warn: Callable[[str], object] | None = None,
                ) -> tuple[Client, LocalCluster | None]:
    """Return (client, cluster or None).

    Parameters
    ----------
    workers : int or None
        local worker processes (default: the cores).
    scheduler : str or None
        address of a running scheduler, e.g. ``tcp://127.0.0.1:8786``.
    timeout : float
        seconds to reach the scheduler.
    dashboard : str
        local cluster's dashboard address (``127.0.0.1:8787``; port 0 picks a free port). A
        bare ``:PORT`` is made loopback too; another host must be named explicitly.
    host : str
        address the local scheduler and workers listen on (``127.0.0.1``).
    warn : callable, optional
        ``warn(text)`` for a non-loopback bind (default: this module's logger).

    Raises
    ------
    InputError
        the scheduler address is malformed or the scheduler cannot be reached.
    """
    if scheduler:
        if '://' not in scheduler or not scheduler.rsplit(':', 1)[-1].isdigit():
            raise InputError(f'--scheduler {scheduler}: use tcp://HOST:PORT')
        try:
            return Client(scheduler, timeout=timeout), None
        except (OSError, TimeoutError, ValueError) as exc:
            why = ' '.join(str(exc).split())[:160]
            raise InputError(f'--scheduler {scheduler}: unreachable ({why})') from None
    n = int(workers or os.cpu_count() or 1)
    if dashboard.strip().startswith(':'):       # ':8787' would mean every interface
        dashboard = LOOPBACK_HOST + dashboard.strip()
    for what, address in (('the Dask dashboard', dashboard), ('the Dask scheduler', host)):
        text = wide_bind_warning(what, address)
        if text:
            (warn or log.warning)(text)
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host=host,
                           dashboard_address=dashboard, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def worker_count(client: Client) -> int:
    """Return the number of workers the scheduler knows now."""
    return len(client.scheduler_info(n_workers=-1).get('workers', {}))


def run_tasks(client: Client, tasks: Sequence[Task],
              on_row: Callable[[dict[str, Any]], object], retries: int = 2) -> None:
    """Submit one task per sample and call ``on_row(row)`` as each completes.

    A task that Dask itself gives up on (it killed ``allowed-failures`` workers) becomes a
    failed row with the reason, like any failure of a sample.
    """
    token = uuid.uuid4().hex[:8]
    by_key = {f'mp3-robustness-{token}-{t.sample}': t for t in tasks}
    futures = client.map(run_sample, list(by_key.values()), key=list(by_key), retries=retries,
                         pure=False)
    pending = as_completed(futures)
    del futures                       # results are released as they are stored
    for fut in pending:
        try:
            row = fut.result()
        except Exception as exc:      # noqa: BLE001 - Dask's verdict becomes the row's reason
            row = _lost_row(by_key[fut.key], exc)
        fut.release()
        on_row(row)


def _lost_row(task: Task, exc: BaseException) -> dict[str, Any]:
    row: dict[str, Any] = {'sample': task.sample, **dict(zip(task.names, task.values))}
    row.update(status='failed', error=f'{exc.__class__.__name__}: '
               + ' '.join(str(exc).split())[:400])
    row.update({c: None for c in metric_columns(list(task.overrides))})
    return row
