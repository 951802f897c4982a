# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""After `make build`, the package is found the way `ros2 run` finds it."""

import os
import subprocess
import sys

import pytest

from conftest import REPO


def _prefix():
    from ament_index_python.packages import get_package_prefix, PackageNotFoundError

    try:
        return get_package_prefix('mp3_stability')
    except PackageNotFoundError:
        pytest.fail('mp3_stability is not in the ament index: run `make build` first')


def test_ros2_run_lookup_finds_console_script():
    prefix = _prefix()
    libdir = os.path.join(prefix, 'lib', 'mp3_stability')
    exe = os.path.join(libdir, 'mp3-stability')
    assert os.path.isdir(libdir)
    assert os.access(exe, os.X_OK)
    res = subprocess.run([exe, '--help'], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert 'mp3-stability' in res.stdout


def test_share_holds_package_xml_and_config():
    from ament_index_python.packages import get_package_share_directory

    share = get_package_share_directory('mp3_stability')
    assert os.path.isfile(os.path.join(share, 'package.xml'))
    assert os.path.isdir(os.path.join(share, 'config'))


def test_module_entry_point_and_bad_subcommand_exit_code():
    res = subprocess.run([sys.executable, '-m', 'mp3_analysis', 'no-such-command'],
                         capture_output=True, text=True, cwd=REPO, timeout=120)
    assert res.returncode == 2
    assert 'Traceback' not in res.stderr
    assert len(res.stderr.strip().splitlines()) <= 2
