# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Every benchmark runs to the end (`python -m bench --quick`: each measurement once).

No timing is checked (bench/ is for speed, never a test); a contract change that breaks a
benchmark fails here instead of silently breaking `make bench`.
"""

import subprocess
import sys

from conftest import REPO

from bench.__main__ import BENCHMARKS


def test_every_benchmark_runs_once_to_the_end():
    res = subprocess.run([sys.executable, '-m', 'bench', '--quick'], capture_output=True,
                         text=True, cwd=REPO, timeout=1800)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    headers = [line.split(':')[0][3:] for line in res.stdout.splitlines()
               if line.startswith('## ')]
    assert headers == BENCHMARKS
    assert 'Traceback' not in res.stderr
