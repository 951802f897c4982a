# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The layer rule holds, is the documented one, and catches every kind of violation.

import-linter (pinned in requirements.txt) reads the contracts from ``.importlinter`` at the
repository root and checks the static import graph (module-level and function-level imports).
The rule itself is written once, in docs/architecture.md ("Layers", the ``layers`` block); a
test compares it with the contracts, another compares the forbidden ROS packages with every
ROS package that package.xml declares, and grimp (import-linter's graph builder) checks that no
two sibling packages import each other.
"""

import configparser
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import grimp
import pytest

from conftest import REPO

LINT_IMPORTS = ('from importlinter.cli import lint_imports_command; '
                'lint_imports_command()')
PACKAGES = ('mp3_sim', 'mp3_driver', 'mp3_analysis')


def _lint_imports(root=REPO):
    # The packages are found from the working directory (first on sys.path with -c).
    return subprocess.run([sys.executable, '-c', LINT_IMPORTS, '--no-cache'], cwd=root,
                          capture_output=True, text=True)


def _contracts():
    cfg = configparser.ConfigParser()
    cfg.read(f'{REPO}/.importlinter')
    return cfg


def _lines(value):
    return [ln.strip() for ln in value.strip().splitlines() if ln.strip()]


def test_import_contracts_are_kept():
    res = _lint_imports()
    assert res.returncode == 0, res.stdout + res.stderr
    assert 'Contracts: 3 kept, 0 broken.' in res.stdout, res.stdout


def test_the_documented_rule_is_the_contract():
    with open(f'{REPO}/docs/architecture.md', encoding='utf-8') as fh:
        doc = fh.read()
    blocks = dict(re.findall(r'```layers (\S+)\n(.*?)```', doc, re.S))
    cfg = _contracts()
    assert _lines(blocks['packages']) == _lines(cfg['importlinter:contract:core-layers']['layers'])
    rooms = cfg['importlinter:contract:analysis-rooms']
    assert _lines(blocks['mp3_analysis']) == _lines(rooms['layers'])


def _ros_packages_declared():
    """Every ROS package package.xml declares (not a python3-* or *-pip rosdep key)."""
    root = ET.parse(f'{REPO}/package.xml').getroot()
    names = {e.text.strip() for e in root if e.tag.endswith('depend') and e.text}
    return {n for n in names if not n.startswith('python3-') and not n.endswith('-pip')
            and n not in ('casadi-pip', 'mcap-ros2-support', 'ament_python')}


def test_every_ros_package_is_forbidden_to_the_cores():
    forbidden = set(_lines(_contracts()['importlinter:contract:cores-free-of-ros']
                           ['forbidden_modules']))
    missing = _ros_packages_declared() - forbidden
    assert not missing, f'ROS packages in package.xml the cores may still import: {missing}'


def test_no_two_sibling_packages_import_each_other():
    graph = grimp.build_graph(*PACKAGES)
    cycles = []
    for parent in sorted(m for m in graph.modules if graph.find_children(m)):
        kids = sorted(k for k in graph.find_children(parent) if graph.find_children(k))
        for i, a in enumerate(kids):
            for b in kids[i + 1:]:
                if graph.chain_exists(a, b, as_packages=True) and \
                        graph.chain_exists(b, a, as_packages=True):
                    cycles.append((a, b))
    assert not cycles, cycles


# (where, module text, what lint-imports must say) - one of each kind of violation
PLANTED = [
    ('mp3_driver/probe.py', 'import rclpy\n', 'mp3_driver is not allowed to import rclpy'),
    ('mp3_sim/probe.py', 'import tf2_msgs.msg\n', 'mp3_sim is not allowed to import tf2_msgs'),
    ('mp3_analysis/probe.py', 'import ament_index_python\n',
     'mp3_analysis is not allowed to import ament_index_python'),
    ('mp3_sim/ros/probe.py', 'import mp3_driver.controller\n',
     'mp3_sim.ros.probe -> mp3_driver.controller'),
    ('mp3_driver/ros/probe.py', 'import mp3_analysis.ros.mcap_ros\n',
     'mp3_driver.ros.probe -> mp3_analysis.ros.mcap_ros'),
    ('mp3_analysis/modes/probe.py', 'import mp3_analysis.study.claims\n',
     'mp3_analysis.modes.probe -> mp3_analysis.study.claims'),
]


@pytest.mark.parametrize('where, text, says', PLANTED, ids=[p[0] for p in PLANTED])
def test_a_planted_violation_is_caught(tmp_path, where, text, says):
    for name in PACKAGES:
        shutil.copytree(f'{REPO}/{name}', tmp_path / name,
                        ignore=shutil.ignore_patterns('__pycache__'))
    shutil.copy(f'{REPO}/.importlinter', tmp_path / '.importlinter')
    (tmp_path / where).write_text('"""Probe."""\n' + text)
    res = _lint_imports(tmp_path)
    assert res.returncode != 0
    assert says in res.stdout, res.stdout
