# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Localhost by default: the project's servers listen on loopback TCP addresses only.

The robustness CLI (its LocalCluster: scheduler, nannies, workers, dashboard) and the
foxglove bridge run as a user starts them; every listening TCP socket of theirs and of their
children is read from the operating system (psutil) while they run. DDS (UDP) is not a TCP
listener and is left out, as the issue says.
"""

import ipaddress
import os
import subprocess
import sys
import time

import psutil
import pytest

from conftest import REPO, ros2_run_executable as _exe
from conftest import wait_for_line as _wait_for_line
from mp3_sim.net import is_loopback, split_host, wide_bind_warning

ROBUSTNESS = ['robustness', '--vehicles', 'mp3', '--samples', '6', '--method', 'lhs',
              '--parameters', 'rider.mass', '--speeds', '4:44:4', '--turn-points', '3',
              '--no-progress', '--workers', '2']


def _listening(pids):
    """{(pid, name, ip, port)} of the TCP listeners of ``pids`` and all their children."""
    found = set()
    for pid in pids:
        try:
            root = psutil.Process(pid)
            procs = [root] + root.children(recursive=True)
        except psutil.NoSuchProcess:
            continue
        for proc in procs:
            try:
                conns = proc.net_connections(kind='tcp')
                name = proc.name()
            except (psutil.NoSuchProcess, psutil.AccessDenied):
                continue
            for c in conns:
                if c.status == psutil.CONN_LISTEN:
                    found.add((proc.pid, name, c.laddr.ip, c.laddr.port))
    return found


def _stop(proc):
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=60)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@pytest.mark.ros
def test_robustness_and_foxglove_listen_on_loopback_only(tmp_path):
    env = dict(os.environ, PYTHONUNBUFFERED='1')
    rob = subprocess.Popen([sys.executable, '-m', 'mp3_analysis', *ROBUSTNESS, '--out',
                            str(tmp_path / 'rob')], cwd=REPO, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    fox = subprocess.Popen([_exe('foxglove'), '--ros-args', '-p', 'model:=simplified',
                            '-p', 'port:=0'], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    seen = set()
    try:
        _wait_for_line(fox, 'foxglove: ws://')
        end = time.monotonic() + 240
        while rob.poll() is None and time.monotonic() < end:
            seen |= _listening([rob.pid, fox.pid])
            time.sleep(0.2)
        seen |= _listening([fox.pid])
    finally:
        _stop(rob)
        _stop(fox)
    err = rob.stderr.read().decode(errors='replace')
    assert rob.returncode == 0, err
    by_pid = {}
    for pid, _name, _ip, _port in seen:
        by_pid[pid] = by_pid.get(pid, 0) + 1
    # the scheduler, its dashboard, two workers with their nannies, and the bridge were seen
    assert len(seen) >= 6 and len(by_pid) >= 4, sorted(seen)
    wide = [s for s in seen if not ipaddress.ip_address(s[2]).is_loopback]
    assert not wide, f'listening beyond loopback: {wide}'
    assert 'warning' not in err.lower(), err


def test_address_helpers():
    assert split_host(':8787') == '' and not is_loopback(split_host(':8787'))
    assert split_host('tcp://127.0.0.1:8786') == '127.0.0.1'
    assert is_loopback('::1') and is_loopback('localhost') and not is_loopback('10.1.2.3')
    assert wide_bind_warning('x', '127.0.0.1:0') is None
    assert '0.0.0.0' in wide_bind_warning('the foxglove bridge', '0.0.0.0')
    assert 'the address 192.168.1.5' in wide_bind_warning('the Dask dashboard',
                                                          '192.168.1.5:8787')


def test_a_wide_dashboard_is_warned_about_before_anything_listens(monkeypatch):
    """open_client names a wide dashboard or scheduler address in a warning (no bind here)."""
    from mp3_analysis.robustness import cluster

    started = []

    class FakeCluster:
        def __init__(self, **kwargs):
            started.append(kwargs)

    monkeypatch.setattr(cluster, 'LocalCluster', FakeCluster)
    monkeypatch.setattr(cluster, 'Client', lambda c: 'client')
    warned = []
    cluster.open_client(1, dashboard='0.0.0.0:8787', host='127.0.0.1', warn=warned.append)
    assert len(warned) == 1 and '0.0.0.0:8787' in warned[0] and 'dashboard' in warned[0]
    cluster.open_client(1, dashboard=':8787', warn=warned.append)
    assert len(warned) == 1 and started[-1]['dashboard_address'] == '127.0.0.1:8787'
    assert started[-1]['host'] == '127.0.0.1'
