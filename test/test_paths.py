# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The shipped configuration is found without ROS: source tree, install prefix, variable."""

import os
import subprocess
import sys

from conftest import REPO
from mp3_sim import paths


def test_an_installed_layout_finds_its_share_folder(tmp_path):
    # setup.py's layout: <prefix>/lib/pythonX.Y/site-packages and <prefix>/share/<pkg>/config
    site = tmp_path / 'lib' / 'python3.11' / 'site-packages'
    site.mkdir(parents=True)
    share = tmp_path / 'share' / 'mp3_stability' / 'config' / 'vehicles'
    share.mkdir(parents=True)
    assert paths.installed_config(str(site), 'vehicles') == str(share)
    assert paths.installed_config(str(site), 'tyres') is None


def test_the_source_tree_wins_and_the_variable_overrides(monkeypatch, tmp_path):
    assert paths.config_dir('vehicles') == os.path.join(paths.PACKAGE_ROOT, 'config',
                                                        'vehicles')
    monkeypatch.setenv('MP3_STABILITY_CONFIG', str(tmp_path))
    assert paths.config_dir('tyres') == os.path.join(str(tmp_path), 'tyres')


def test_loading_a_vehicle_imports_nothing_of_ros():
    code = ('import sys; from mp3_sim.vehicle_params import load_vehicle; load_vehicle("mp3"); '
            'print(sorted(m for m in sys.modules if m.split(".")[0] in '
            '("rclpy", "ament_index_python")))')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         cwd=REPO, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]'
