# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The node executables, found as `ros2 run` finds them, start and stop cleanly."""

import os
import select
import signal
import subprocess
import time

import pytest

from conftest import REPO

pytestmark = pytest.mark.ros


def _exe(name):
    from ament_index_python.packages import get_package_prefix, PackageNotFoundError

    try:
        prefix = get_package_prefix('mp3_stability')
    except PackageNotFoundError:
        pytest.fail('mp3_stability is not in the ament index: run `make build` first')
    path = os.path.join(prefix, 'lib', 'mp3_stability', name)
    if not os.access(path, os.X_OK):
        pytest.fail(f'{path} missing: run `make build` after adding the entry point')
    return path


def _wait_for_line(proc, needle, limit=60.0):
    """Read stderr until a line contains ``needle``; return everything read (bounded wait)."""
    seen, end = '', time.monotonic() + limit
    while needle not in seen and time.monotonic() < end and proc.poll() is None:
        ready, _w, _x = select.select([proc.stderr], [], [], 0.5)
        if ready:
            seen += os.read(proc.stderr.fileno(), 65536).decode(errors='replace')
    return seen


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_rider_input_starts_and_exits_cleanly_on_signal(sig):
    manoeuvre = os.path.join(REPO, 'config', 'manoeuvres', 'lane_change.yaml')
    params = os.path.join(REPO, 'config', 'ros', 'rider_input.yaml')
    proc = subprocess.Popen(
        [_exe('rider_input'), '--ros-args', '--params-file', params,
         '-p', 'source:=file', '-p', f'file:={manoeuvre}', '-p', 'publish_rate:=50.0',
         '-p', 'use_sim_time:=false'],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        seen = _wait_for_line(proc, 'rider input: source file')
        assert 'rider input: source file' in seen, seen
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    err = seen + err.decode(errors='replace')
    assert proc.returncode == 0, err
    assert 'Traceback' not in err


def test_bad_parameter_is_one_line_and_exit_2(tmp_path):
    res = subprocess.run([_exe('rider_input'), '--ros-args', '-p', 'timeout:=-1.0'],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    assert 'Traceback' not in res.stderr
    lines = [ln for ln in res.stderr.strip().splitlines() if 'error' in ln]
    assert lines == ["rider_input: error: parameter 'timeout': -1.0 is out of range "
                     "(accepted: > 0 s)"]
    res = subprocess.run([_exe('replay'), '--ros-args', '-p',
                          f'file:={tmp_path / "none.mcap"}'],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and 'Traceback' not in res.stderr
    assert "parameter file" in res.stderr and 'none.mcap' in res.stderr
