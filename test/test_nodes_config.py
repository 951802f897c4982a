# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Every shipped config/ros/*.yaml takes effect, and bad arguments are one line and exit 2.

A params file whose node key matches nothing is silently ignored by rcl, so each file is
loaded the way ``ros2 run ... --ros-args --params-file FILE`` loads it and every key it sets
is read back from the node.
"""

import glob
import os
import subprocess

import pytest
import yaml

from conftest import REPO
from conftest import ros2_run_executable as _exe

pytestmark = pytest.mark.ros

CONFIG = os.path.join(REPO, 'config', 'ros')
#: executable -> (node module, class) of each shipped params file (config/ros/<file>.yaml)
NODES = {
    'simulator': ('mp3_sim.ros.simulator_node', 'SimulatorNode'),
    'virtual_driver': ('mp3_driver.ros.driver_node', 'DriverNode'),
    'rider_input': ('mp3_driver.ros.rider_input_node', 'RiderInputNode'),
    'replay': ('mp3_driver.ros.replay_node', 'ReplayNode'),
    'analysis': ('mp3_analysis.ros.analysis_node', 'AnalysisNode'),
}


def _recording(path):
    from std_msgs.msg import Float64

    from mp3_analysis.ros.mcap_ros import RosMcapLogger

    with RosMcapLogger(path) as log:
        for i in range(3):
            log.write_ros('/mp3/steering_torque', Float64(data=0.1 * i), 10_000_000 * (i + 1))
    return str(path)


def test_every_shipped_file_has_a_test():
    shipped = sorted(os.path.basename(p)[:-5] for p in glob.glob(os.path.join(CONFIG, '*.yaml')))
    assert shipped == sorted(NODES)


@pytest.mark.parametrize('name', sorted(NODES))
def test_shipped_params_file_takes_effect(name, tmp_path):
    import importlib

    import rclpy
    from rclpy.context import Context

    path = os.path.join(CONFIG, f'{name}.yaml')
    with open(path, encoding='utf-8') as fh:
        data = yaml.safe_load(fh)
    (key, section), = data.items()
    wanted = section['ros__parameters']
    # what a file cannot hold for a test: the files and sources it names
    extra = {'replay': {'file': _recording(tmp_path / 'ride.mcap')},
             'analysis': {'output': str(tmp_path / 'out.mcap')},
             'simulator': {'start_paused': True}}.get(name, {})
    args = ['--ros-args', '--params-file', path]
    for k, v in extra.items():
        args += ['-p', f'{k}:={v}']
    ctx = Context()
    rclpy.init(args=args, context=ctx)
    module, cls = NODES[name]
    node = getattr(importlib.import_module(module), cls)(context=ctx)
    try:
        for param, value in wanted.items():
            got = node.get_parameter(param).value
            want = extra.get(param, value)
            if isinstance(want, list):
                got = list(got)
            assert got == want, (name, param, got, want)
        assert len(wanted) >= 5
    finally:
        node.close()
        node.destroy_node()
        ctx.try_shutdown()


def _refused(exe, *ros_args):
    res = subprocess.run([_exe(exe), '--ros-args', *ros_args], capture_output=True, text=True,
                         timeout=120)
    lines = [ln for ln in res.stderr.strip().splitlines() if ln.strip()]
    return res.returncode, lines, res.stderr


@pytest.mark.parametrize('exe', sorted(NODES))
def test_missing_params_file_is_one_line_and_exit_2(exe, tmp_path):
    code, lines, err = _refused(exe, '--params-file', str(tmp_path / 'nope.yaml'))
    assert code == 2 and 'Traceback' not in err
    assert len(lines) == 1 and lines[0].startswith(f'{exe}: error: params file'), lines
    assert 'nope.yaml' in lines[0] and 'No such file' in lines[0]


def test_bad_yaml_bad_rule_and_use_sim_time_are_one_line_and_exit_2(tmp_path):
    bad = tmp_path / 'bad.yaml'
    bad.write_text('/**:\n  ros__parameters:\n    dt: [1, 2\n')
    flat = tmp_path / 'flat.yaml'
    flat.write_text('dt: 0.001\n')
    cases = [(('--params-file', str(bad)), 'not valid YAML at line'),
             (('--params-file', str(flat)), 'expected node names mapping to ros__parameters'),
             (('-p', 'dt'), "-p 'dt': expected NAME:=VALUE"),
             (('-p', 'use_sim_time:=true'), 'the simulator owns the clock')]
    for args, needle in cases:
        code, lines, err = _refused('simulator', *args)
        assert code == 2 and 'Traceback' not in err, (args, err)
        errors = [ln for ln in lines if 'error' in ln]
        assert len(errors) == 1 and needle in errors[0], (args, lines)


@pytest.mark.parametrize('exe', sorted(NODES) + ['foxglove'])
def test_unknown_parameter_name_is_one_line_and_exit_2(exe, tmp_path):
    """A misspelt name, from -p or from a params file, is refused: rcl would keep it silently."""
    code, lines, err = _refused(exe, '-p', 'real_time_factr:=0.0')
    assert code == 2 and 'Traceback' not in err, err
    assert len(lines) == 1 and lines[0].startswith(f"{exe}: error: parameter 'real_time_factr'")
    assert 'no such parameter (from -p real_time_factr:=0.0)' in lines[0], lines
    params = tmp_path / 'typo.yaml'
    params.write_text('/**:\n  ros__parameters:\n    use_sim_time: false\n'
                      '/other_node:\n  ros__parameters:\n    not_mine: 1\n'
                      f'/mp3/{"virtual_driver" if exe == "virtual_driver" else exe}:\n'
                      '  ros__parameters:\n    nosuch_key: 1.0\n')
    code, lines, err = _refused(exe, '--params-file', str(params))
    assert code == 2 and 'Traceback' not in err, err
    assert len(lines) == 1 and "parameter 'nosuch_key'" in lines[0], lines
    assert 'typo.yaml' in lines[0] and 'not_mine' not in lines[0]


def test_unknown_parameter_names_a_close_match():
    code, lines, _err = _refused('simulator', '-p', 'real_time_factr:=0.0')
    assert code == 2 and "did you mean 'real_time_factor'?" in lines[0], lines


def test_params_file_section_matching():
    from mp3_sim.ros.node_common import _section_matches

    for key in ('/**', '**', '/mp3/simulator', 'mp3/simulator', '/**/simulator', '/mp3/*',
                '/*/simulator'):
        assert _section_matches(key, '/mp3/simulator'), key
    for key in ('/simulator', '/mp3/driver', '/*', '/other/**'):
        assert not _section_matches(key, '/mp3/simulator'), key
