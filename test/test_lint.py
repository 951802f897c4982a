# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Lint in the ament_python style: flake8 rules at 99 columns, pep257 docstrings, copyright.

The pip-installed ament linters need ament_lint's Python packages, which PyPI does not carry
for Jazzy, so ruff is configured to the same rule sets (E/W/F, D with the pep257 convention,
and a copyright header check) in pyproject.toml.
"""

import os
import subprocess
import sys

from conftest import REPO

CODE_DIRS = ('mp3_sim', 'mp3_driver', 'mp3_analysis', 'test', 'bench', 'setup.py')


def _sources():
    for top in CODE_DIRS:
        path = os.path.join(REPO, top)
        if os.path.isfile(path):
            yield path
        for root, _dirs, files in os.walk(path):
            for name in files:
                if name.endswith('.py'):
                    yield os.path.join(root, name)


def _ruff(*args):
    return subprocess.run([sys.executable, '-m', 'ruff', 'check', '--no-cache', *args,
                           *[os.path.join(REPO, d) for d in CODE_DIRS
                             if os.path.exists(os.path.join(REPO, d))]],
                          capture_output=True, text=True, cwd=REPO)


def test_flake8_rules():
    res = _ruff('--select', 'E,W,F', '--line-length', '99')
    assert res.returncode == 0, res.stdout + res.stderr


def test_pep257_docstrings():
    # ament_pep257's default ignore list (missing docstrings, and rules contradicting pep257)
    res = _ruff('--select', 'D', '--ignore',
                'D100,D101,D102,D103,D104,D105,D106,D107,D203,D212,D404')
    assert res.returncode == 0, res.stdout + res.stderr


def test_copyright_headers():
    missing = []
    for path in _sources():
        with open(path, encoding='utf-8') as fh:
            head = fh.read(400)
        if 'Copyright' not in head or 'SPDX-License-Identifier' not in head:
            missing.append(os.path.relpath(path, REPO))
    assert not missing, f'files without a copyright header: {missing}'
