# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The layer rule of .importlinter holds: cores mp3_sim -> mp3_driver -> mp3_analysis, ROS outside.

import-linter (pinned in requirements.txt) reads the contracts from ``.importlinter`` at the
repository root and checks the static import graph (module-level and function-level imports).
"""

import shutil
import subprocess
import sys

from conftest import REPO

LINT_IMPORTS = ('from importlinter.cli import lint_imports_command; '
                'lint_imports_command()')


def _lint_imports(root=REPO):
    # The packages are found from the working directory (first on sys.path with -c).
    return subprocess.run([sys.executable, '-c', LINT_IMPORTS, '--no-cache'], cwd=root,
                          capture_output=True, text=True)


def test_import_contracts_are_kept():
    res = _lint_imports()
    assert res.returncode == 0, res.stdout + res.stderr
    assert 'Contracts: 2 kept, 0 broken.' in res.stdout, res.stdout


def test_contracts_catch_a_core_importing_rclpy(tmp_path):
    # The check is live: a copy of the tree with one core module importing rclpy and a higher
    # core breaks both contracts.
    for name in ('mp3_sim', 'mp3_driver', 'mp3_analysis'):
        shutil.copytree(f'{REPO}/{name}', tmp_path / name,
                        ignore=shutil.ignore_patterns('__pycache__'))
    shutil.copy(f'{REPO}/.importlinter', tmp_path / '.importlinter')
    (tmp_path / 'mp3_driver' / 'probe.py').write_text(
        '"""Probe."""\nimport rclpy\nimport mp3_analysis.stability\n')
    res = _lint_imports(tmp_path)
    assert res.returncode != 0
    assert 'mp3_driver is not allowed to import rclpy' in res.stdout, res.stdout
    assert 'mp3_driver.probe -> mp3_analysis.stability' in res.stdout, res.stdout
