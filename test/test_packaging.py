# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Packaging: package.xml declares what the code imports; the venv's console script works."""

import ast
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import REPO

CORES_AND_NODES = ('mp3_sim', 'mp3_driver', 'mp3_analysis')
OWN = set(CORES_AND_NODES)
# Import name -> rosdep key in package.xml, for the non-ROS libraries. ROS packages (rclpy,
# message packages, ament_index_python) are declared under their own name.
ROSDEP_KEYS = {
    'casadi': 'casadi-pip',
    'numpy': 'python3-numpy',
    'scipy': 'python3-scipy',
    'matplotlib': 'python3-matplotlib',
    'yaml': 'python3-yaml',
    'tqdm': 'python3-tqdm',
    'mcap': 'python3-mcap-pip',
    'mcap_ros2': 'mcap-ros2-support',
    'zstandard': 'python3-zstandard-pip',
    'lz4': 'python3-lz4-pip',
    'markdown_it': 'python3-markdown-it-py-pip',
    'foxglove': 'python3-foxglove-sdk-pip',
    'dask': 'python3-dask',
    'distributed': 'python3-distributed',
    'SALib': 'python3-salib-pip',
    'pandas': 'python3-pandas',
    'pyarrow': 'python3-pyarrow',
}
#: Optional libraries: imported inside the one function that needs them, behind an ImportError
#: that says what to install; never a dependency (package.xml, requirements.txt).
OPTIONAL = {'control': 'mp3_sim/state_space.py (Linearization.to_statespace)'}
ROS_PACKAGES = {'rclpy', 'rcl_interfaces', 'builtin_interfaces', 'std_msgs', 'sensor_msgs',
                'geometry_msgs', 'nav_msgs', 'std_srvs', 'rosgraph_msgs', 'diagnostic_msgs',
                'ament_index_python', 'visualization_msgs', 'tf2_msgs',
                'mp3_stability_interfaces'}


def _declared(*tags):
    root = ET.parse(os.path.join(REPO, 'package.xml')).getroot()
    return {el.text.strip() for tag in tags for el in root.iter(tag)}


def _third_party_imports():
    """Return {top-level module: first file importing it} over every module of the packages."""
    found = {}
    for top in CORES_AND_NODES:
        for folder, _dirs, files in os.walk(os.path.join(REPO, top)):
            for name in sorted(f for f in files if f.endswith('.py')):
                path = os.path.join(folder, name)
                with open(path, encoding='utf-8') as fh:
                    tree = ast.parse(fh.read(), path)
                for node in ast.walk(tree):
                    if isinstance(node, ast.Import):
                        mods = [a.name for a in node.names]
                    elif isinstance(node, ast.ImportFrom) and node.level == 0:
                        mods = [node.module]
                    else:
                        continue
                    for mod in mods:
                        head = mod.split('.')[0]
                        if head not in sys.stdlib_module_names and head not in OWN:
                            found.setdefault(head, os.path.relpath(path, REPO))
    return found


def test_every_third_party_import_is_declared():
    depends = _declared('depend', 'exec_depend')
    imports = _third_party_imports()
    assert {'casadi', 'numpy', 'scipy', 'mcap', 'yaml', 'rclpy'} <= set(imports)
    for mod, where in sorted(imports.items()):
        if mod in OPTIONAL:
            assert where == OPTIONAL[mod].split(' ')[0], (mod, where)
            continue
        assert mod in ROSDEP_KEYS or mod in ROS_PACKAGES, \
            f'{where} imports {mod}: add it to package.xml and to ROSDEP_KEYS / ROS_PACKAGES'
        key = ROSDEP_KEYS.get(mod, mod)
        assert key in depends, f'{where} imports {mod}: package.xml lacks <exec_depend>{key}'


def test_optional_libraries_are_not_dependencies_nor_module_level_imports():
    for mod, where in OPTIONAL.items():
        path = os.path.join(REPO, where.split(' ')[0])
        with open(path, encoding='utf-8') as fh:
            tree = ast.parse(fh.read(), path)
        top = [a.name for node in tree.body if isinstance(node, ast.Import) for a in node.names]
        assert mod not in top, f'{where}: {mod} imported at module level'
        with open(os.path.join(REPO, 'requirements.txt'), encoding='utf-8') as fh:
            assert not any(line.split('=')[0].strip() == mod for line in fh), mod


def test_declared_keys_named_in_the_issue_and_test_depend():
    depends = _declared('depend', 'exec_depend')
    for mod in ('casadi', 'mcap', 'mcap_ros2', 'numpy', 'scipy', 'matplotlib', 'yaml', 'tqdm'):
        assert ROSDEP_KEYS[mod] in depends, mod
    assert 'python3-pytest' in _declared('test_depend', 'depend')


def test_project_rosdep_rules_cover_the_keys_rosdistro_lacks():
    import yaml

    with open(os.path.join(REPO, 'rosdep', 'mp3_stability.yaml'), encoding='utf-8') as fh:
        rules = yaml.safe_load(fh)
    own = {k for k in _declared('depend', 'exec_depend', 'test_depend')
           if k.endswith('-pip')} - {'casadi-pip'}
    assert own <= set(rules), own - set(rules)
    for key in own:
        assert rules[key]['ubuntu']['pip']['packages'], key


def test_venv_console_script_runs_outside_the_checkout(tmp_path):
    # `make venv` installs the package editable into the venv; under `make test` the script
    # must exist. Elsewhere (an interpreter without that install) there is nothing to check.
    exe = os.path.join(os.path.dirname(sys.executable), 'mp3-stability')
    if not os.path.exists(exe):
        if os.environ.get('MP3_STABILITY_MADE_VENV'):
            pytest.fail(f'{exe} missing: `make venv` must install the console script')
        pytest.skip('run outside `make test`: this interpreter has no console script from '
                    '`make venv` to check (under `make test` a missing one fails)')
    env = {k: v for k, v in os.environ.items() if k not in ('PYTHONPATH', 'AMENT_PREFIX_PATH')}
    env['PATH'] = os.path.dirname(exe) + os.pathsep + env.get('PATH', '')
    res = subprocess.run(['mp3-stability', '--help'], capture_output=True, text=True,
                         cwd=tmp_path, env=env, timeout=120, check=False)
    assert res.returncode == 0, res.stderr
    assert 'tyre' in res.stdout and 'eigen' in res.stdout
    res = subprocess.run(['mp3-stability', 'tyre', 'sharp2004_front_120_70_ZR17', '--fz', '1100',
                          '--alpha', '0.05'], capture_output=True, text=True, cwd=tmp_path,
                         env=env, timeout=120, check=False)
    assert res.returncode == 0, res.stderr
    header, row = res.stdout.splitlines()
    fy = float(row.split(',')[header.split(',').index('fy')])
    assert fy < -500.0     # ISO-W: positive slip angle, negative side force of a real tyre


def _tracked_files():
    res = subprocess.run(['git', 'ls-files', '-z'], capture_output=True, cwd=REPO, check=False)
    if res.returncode == 0:
        return [p for p in res.stdout.decode().split('\0') if p]
    skip = {'.git', '.venv', 'build', 'install', 'log', 'results', '.cache', '__pycache__'}
    out = []
    for folder, dirs, files in os.walk(REPO):
        dirs[:] = [d for d in dirs if d not in skip]
        out += [os.path.relpath(os.path.join(folder, f), REPO) for f in files]
    return out


def test_nothing_points_outside_the_repository():
    # The repository carries everything it cites (docs/data_sources.md): no path to a folder
    # beside the checkout, and no design file other than docs/. Patterns split so that this
    # file does not match itself.
    patterns = ('../' + 'shared', 'shared/' + 'reference', 'DESIGN' + '.md')
    hits = []
    for rel in _tracked_files():
        path = os.path.join(REPO, rel)
        if not os.path.isfile(path):
            continue
        with open(path, 'rb') as fh:
            text = fh.read().decode('utf-8', errors='replace')
        hits += [f'{rel}: {p}' for p in patterns if p in text]
    assert not hits, hits
