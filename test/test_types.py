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


def _core_modules():
    """Every module and subpackage of mp3_sim and mp3_driver, their ROS nodes (ros/) too."""
    out = []
    for package in ('mp3_sim', 'mp3_driver'):
        for name in sorted(os.listdir(os.path.join(REPO, package))):
            path = os.path.join(package, name)
            if name.endswith('.py') or os.path.isfile(os.path.join(REPO, path, '__init__.py')):
                out.append(path)
    return tuple(out)


TYPED_MODULES = (
    *_core_modules(),
    'mp3_analysis/modes', 'mp3_analysis/recording', 'mp3_analysis/validation',
    'mp3_analysis/driver_method.py',
    'mp3_analysis/__init__.py', 'mp3_analysis/__main__.py', 'mp3_analysis/cli',
    'mp3_analysis/study', 'mp3_analysis/sensitivity',
    'mp3_analysis/nonlinear',
    'mp3_analysis/robustness',
    'mp3_analysis/calibration',
    'mp3_analysis/ros',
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
        "McapLogger('run.mcap', 1024)\n"
        'from mp3_sim.vehicle_params import load_vehicle\n'
        'from mp3_sim.model import Model\n'
        'model = Model(load_vehicle(3))\n'
        'model.f(model.straight_state(10.0), None, (0.0, 0.0), 0.0)\n'
        'from mp3_analysis.cli.common import parse_radius\n'
        'parse_radius(13.0)\n'
        'from mp3_analysis.study import run_study\n'
        "run_study('results', True)\n"
        'from mp3_sim.ros.simulator_diagnostics import diagnostic_array\n'
        "diagnostic_array('sim', 'mp3', '2', 'stopped', {}, None)\n", encoding='utf-8')
    env = dict(os.environ, MYPYPATH=REPO)
    res = subprocess.run([sys.executable, '-m', 'mypy', '--cache-dir', CACHE, '--config-file',
                          os.path.join(REPO, 'pyproject.toml'), str(scratch)],
                         check=False, capture_output=True, text=True, cwd=REPO, env=env)
    assert res.returncode == 1, res.stdout + res.stderr
    assert 'wrong_call.py:4: error: Argument 2 to "lookup"' in res.stdout, res.stdout
    assert 'wrong_call.py:5: error: Argument 1 to "from_file"' in res.stdout, res.stdout
    # an option past the first argument is keyword-only
    assert 'wrong_call.py:7: error: Too many positional arguments' in res.stdout, res.stdout
    # the cores mp3_sim and mp3_driver are typed whole: a model from a number, and the
    # dissipation switch past (x, z, u) given by position
    assert 'wrong_call.py:10: error: Argument 1 to "load_vehicle"' in res.stdout, res.stdout
    assert 'wrong_call.py:11: error: Too many positional arguments for "f"' in res.stdout, \
        res.stdout
    # the analysis core: a radius given as a float where the CLI's string is expected, and the
    # study's options past the output folder given by position
    assert 'wrong_call.py:13: error: Argument 1 to "parse_radius"' in res.stdout, res.stdout
    assert 'wrong_call.py:15: error: Too many positional arguments' in res.stdout, res.stdout
    # the ROS nodes (ros/): a diagnostic level given as a string
    assert 'wrong_call.py:17: error: Argument 3 to "diagnostic_array"' in res.stdout, res.stdout
