# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The node executables, found as `ros2 run` finds them, start and stop cleanly."""

import os
import signal
import subprocess

import pytest

from conftest import REPO
from conftest import ros2_run_executable as _exe, wait_for_line as _wait_for_line

pytestmark = pytest.mark.ros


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
