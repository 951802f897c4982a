# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""ament_python set-up of the mp3_stability ROS 2 package."""

from glob import glob
import os

from setuptools import find_packages, setup

PACKAGE = 'mp3_stability'


def _data_tree(folder):
    """Map every file under ``folder`` to share/<pkg>/<its sub-folder>, keeping the layout."""
    out = {}
    for path in glob(os.path.join(folder, '**', '*'), recursive=True):
        if os.path.isfile(path):
            out.setdefault(os.path.join('share', PACKAGE, os.path.dirname(path)), []).append(path)
    return sorted(out.items())


# Executables found by `ros2 run mp3_stability EXE`: console scripts land in lib/<pkg>
# through setup.cfg. The node executables are added here as their modules arrive.
CONSOLE_SCRIPTS = [
    'mp3-stability = mp3_analysis.cli.parser:main',
    'replay = mp3_driver.ros.replay_node:main',
    'rider_input = mp3_driver.ros.rider_input_node:main',
    'simulator = mp3_sim.ros.simulator_node:main',
    'virtual_driver = mp3_driver.ros.driver_node:main',
    'analysis = mp3_analysis.ros.analysis_node:main',
    'foxglove = mp3_analysis.ros.foxglove_bridge:main',
]

# `make venv` also installs the package editable into the venv, for the Python user
# (docs/architecture.md, "Dependencies"): only the command line goes on PATH there. The node
# executables live in lib/mp3_stability/ alone (colcon, setup.cfg), where `ros2 run` looks.
if os.environ.get('MP3_STABILITY_CLI_ONLY'):
    CONSOLE_SCRIPTS = [s for s in CONSOLE_SCRIPTS if s.startswith('mp3-stability ')]

setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(include=['mp3_sim*', 'mp3_driver*', 'mp3_analysis*']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
    ] + _data_tree('config'),
    include_package_data=True,
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='mp3_stability maintainers',
    maintainer_email='maintainers@mp3-stability.invalid',
    description='Tilting three-wheeler simulation and stability analysis (ROS 2 Jazzy).',
    license='Apache-2.0',
    entry_points={'console_scripts': CONSOLE_SCRIPTS},
)
