# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""`mp3-stability simulate`: CSV and MCAP output, bad input, from the command line."""

import csv
import io
import os
import subprocess
import sys

import pytest

from conftest import REPO
from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle


def _run(*args):
    return subprocess.run([sys.executable, '-m', 'mp3_analysis', 'simulate', *args],
                          capture_output=True, text=True, cwd=REPO, timeout=600)


def test_csv_run_holds_the_straight_trim():
    res = _run('scooter_2w', '--model', 'simplified', '--duration', '0.2', '--speed', '8')
    assert res.returncode == 0, res.stderr
    rows = list(csv.DictReader(io.StringIO(res.stdout)))
    assert len(rows) == 21                      # t = 0 and every 10 ms
    assert float(rows[-1]['t']) == pytest.approx(0.2)
    assert float(rows[-1]['x']) == pytest.approx(8 * 0.2, rel=1e-6)
    assert abs(float(rows[-1]['phi'])) < 1e-9
    assert 'completed' in res.stderr


def test_mcap_run_is_readable_with_every_topic(tmp_path):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    out = tmp_path / 'run.mcap'
    manoeuvre = os.path.join(REPO, 'config', 'manoeuvres', 'wobble_impulse.yaml')
    res = _run('mp3', '--model', 'compliant', '--duration', '0.3', '--input', manoeuvre,
               '--out', str(out))
    assert res.returncode == 0, res.stderr
    topics = ['/mp3/joint_states', '/mp3/odom', '/mp3/steering_torque', '/mp3/drive_force']
    counts = dict.fromkeys(topics, 0)
    names = None
    with open(out, 'rb') as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        for _schema, channel, _raw, msg in reader.iter_decoded_messages(topics=topics):
            counts[channel.topic] += 1
            if channel.topic == '/mp3/joint_states':
                names = list(msg.name)
    assert all(c == 31 for c in counts.values()), counts
    # the whole file decodes as ROS 2 messages with no topic filter, 3D channels included
    from mcap_ros2.reader import read_ros2_messages
    every = {}
    for m in read_ros2_messages(str(out)):
        every.setdefault(m.channel.topic, []).append(m.ros_msg)
    assert {t: len(v) for t, v in every.items() if t not in topics} == {
        '/robot_description': 1, '/tf_static': 1, '/tf': 31, '/mp3/scene': 1,
        '/mp3/simulation/status': 1, '/mp3/plot/roll': 31, '/mp3/plot/steer': 31,
        '/mp3/plot/speed': 31, '/mp3/rider_lean_torque': 31}
    assert every['/mp3/plot/speed'][0].data == pytest.approx(10.0, rel=1e-3)
    assert every['/robot_description'][0].data.startswith('<?xml')
    assert [t.child_frame_id for t in every['/tf_static'][0].transforms] == ['rider']
    # every body of the model: the fixed rider on /tf_static, the rest on /tf, one marker each
    n_bodies = len(Model(load_vehicle('mp3'), 'compliant', compiled=False).bodies())
    assert len(every['/tf'][-1].transforms) == n_bodies - 1
    assert len(every['/mp3/scene'][0].markers) == n_bodies
    # the mp3 file declares a frame twist and a rider lean (issue 13): their joints follow
    # the coordinate they sit on
    assert names == ['x', 'y', 'psi', 'r2', 'phi', 'theta2', 'theta3', 'frame_twist',
                     'rider_lean', 'beta', 'delta', 'theta11', 'theta12', 'chi2', 'chi11',
                     'chi12']


@pytest.mark.parametrize('args, word', [
    (['mp3', '--duration', '-1'], 'duration'),
    (['mp3', '--duration', '1', '--out', 'run.txt'], '--out'),
    (['mp3', '--duration', '1', '--speed', '0'], '--speed'),
])
def test_bad_input_is_one_line_exit_2(args, word):
    res = _run(*args)
    assert res.returncode == 2
    assert 'Traceback' not in res.stderr and word in res.stderr
