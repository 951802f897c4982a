# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The CLI compiles by default where a C compiler exists, says so, and matches `--no-compile`."""

import csv
import io
import os
import subprocess
import sys

import casadi as ca
import pytest

from conftest import REPO
from mp3_sim.codegen import compile_functions, compiler


def _eigen(env, *extra):
    res = subprocess.run([sys.executable, '-m', 'mp3_analysis', 'eigen', 'benchmark_bicycle',
                          '--speeds', '2,5,8', *extra], capture_output=True, text=True,
                         cwd=REPO, timeout=900, env=env)
    assert res.returncode == 0, res.stderr
    return list(csv.DictReader(io.StringIO(res.stdout))), res.stderr


@pytest.mark.compile
def test_compiled_default_matches_the_virtual_machine():
    # the suite's cache (conftest): the Whipple model is compiled once per run
    compiled, _err = _eigen(dict(os.environ))
    vm, err_vm = _eigen(dict(os.environ), '--no-compile')
    assert 'compiling' not in err_vm
    assert [r['mode'] for r in compiled] == [r['mode'] for r in vm]
    for a, b in zip(compiled, vm):
        for key in ('re', 'im'):
            assert float(a[key]) == pytest.approx(float(b[key]), rel=1e-12, abs=1e-12)


@pytest.mark.compile
def test_a_first_compile_says_so_on_stderr(tmp_path, monkeypatch, capsys):
    if compiler() is None:
        pytest.fail('no C compiler: the compiled path cannot be checked here')
    monkeypatch.setenv('MP3_STABILITY_CACHE', str(tmp_path))     # a cold cache
    x = ca.SX.sym('x', 2)
    compile_functions('first_compile', [ca.Function('twice', [x], [2 * x])])
    err = capsys.readouterr().err
    assert '[mp3_stability] compiling first_compile' in err and 'compiled first_compile' in err
    compile_functions('first_compile', [ca.Function('twice', [x], [2 * x])])
    assert 'compiling' not in capsys.readouterr().err      # a cache hit is silent
