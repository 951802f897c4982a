# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The typed public API (issue 22): mypy passes on the typed modules and catches a wrong call.

The mypy options live in pyproject.toml ([tool.mypy]); the modules listed here are the ones
whose every function carries annotations (disallow_untyped_defs there). A scratch file with a
deliberately wrong argument type must fail the same check, so the mode is strict enough to matter.
"""

import os
import subprocess
import sys

from conftest import REPO

TYPED_MODULES = (
    'mp3_sim/errors.py', 'mp3_sim/dotted.py', 'mp3_sim/buffered.py', 'mp3_sim/codegen.py',
    'mp3_sim/spring.py', 'mp3_sim/symbolic.py', 'mp3_sim/multibody.py', 'mp3_sim/visual.py',
    'mp3_sim/urdf.py', 'mp3_sim/steering_torque.py', 'mp3_sim/modes.py', 'mp3_sim/tyre',
    'mp3_sim/vehicle_params/__init__.py', 'mp3_sim/vehicle_params/collapse.py',
    'mp3_sim/vehicle_params/meijaard.py', 'mp3_sim/vehicle_params/schema.py',
    'mp3_sim/vehicle_params/vehicle.py',
    'mp3_driver/controller.py', 'mp3_driver/manoeuvre.py', 'mp3_driver/replay.py',
    'mp3_driver/rider_input.py',
    'mp3_analysis/modes', 'mp3_analysis/recording', 'mp3_analysis/validation',
    'mp3_analysis/driver_method.py',
    'mp3_analysis/robustness',
    'mp3_analysis/calibration',
)


#: mypy's incremental cache, kept between runs beside the CasADi one (.cache is ignored by git)
CACHE = os.path.join(REPO, '.cache', 'mypy')


def _mypy(*paths):
    return subprocess.run([sys.executable, '-m', 'mypy', '--cache-dir', CACHE,
                           '--no-error-summary', *paths],
                          check=False, capture_output=True, text=True, cwd=REPO)


def test_typed_modules_pass_mypy():
    res = _mypy(*TYPED_MODULES)
    assert res.returncode == 0, res.stdout + res.stderr


def test_a_wrong_argument_type_fails_mypy(tmp_path):
    scratch = tmp_path / 'wrong_call.py'
    scratch.write_text(
        '"""A call that must not type-check."""\n'
        'from mp3_sim.dotted import lookup\n'
        'from mp3_sim.tyre.linear import LinearTyre\n'
        "lookup({'a': 1}, 3.0)\n"
        'LinearTyre.from_file(42)\n'
        'from mp3_analysis.recording.mcap_log import McapLogger\n'
        "McapLogger('run.mcap', 1024)\n", encoding='utf-8')
    env = dict(os.environ, MYPYPATH=REPO)
    res = subprocess.run([sys.executable, '-m', 'mypy', '--cache-dir', CACHE, '--config-file',
                          os.path.join(REPO, 'pyproject.toml'), str(scratch)],
                         check=False, capture_output=True, text=True, cwd=REPO, env=env)
    assert res.returncode == 1, res.stdout + res.stderr
    assert 'wrong_call.py:4: error: Argument 2 to "lookup"' in res.stdout, res.stdout
    assert 'wrong_call.py:5: error: Argument 1 to "from_file"' in res.stdout, res.stdout
    # an option past the first argument is keyword-only
    assert 'wrong_call.py:7: error: Too many positional arguments' in res.stdout, res.stdout
