# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The ``Examples`` of the public API's docstrings run and pass (issue 22).

The same command a developer types, ``python -m pytest --doctest-modules mp3_sim mp3_driver
mp3_analysis``, in a subprocess: every module of the three packages (ros/ included) is imported
and every ``>>>`` example runs. The option flags (ELLIPSIS, NORMALIZE_WHITESPACE) are in
pytest.ini.
"""

import re
import subprocess
import sys

from conftest import REPO

PACKAGES = ('mp3_sim', 'mp3_driver', 'mp3_analysis')
#: docstrings with examples when this test was written; fewer means examples were lost
MIN_EXAMPLES = 20


def test_docstring_examples_pass(tmp_path):
    res = subprocess.run([sys.executable, '-m', 'pytest', '--doctest-modules', '-q',
                          '-p', 'no:cacheprovider', '--basetemp', str(tmp_path / 'doctest'),
                          *PACKAGES],
                         check=False, capture_output=True, text=True, cwd=REPO)
    assert res.returncode == 0, res.stdout[-4000:] + res.stderr[-2000:]
    passed = re.search(r'(\d+) passed', res.stdout)
    assert passed and int(passed.group(1)) >= MIN_EXAMPLES, res.stdout[-2000:]
