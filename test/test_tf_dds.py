# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Live /tf and /tf_static over DDS as the standard tf2_msgs/msg/TFMessage."""

import json
import os
import signal
import subprocess

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from conftest import ros2_run_executable as _exe, spin_until
from conftest import wait_for_line as _wait_for_line

pytestmark = pytest.mark.ros

# The type hash of tf2_msgs/msg/TFMessage in ROS 2 Jazzy (its rosidl type description): the
# locally built package must give the very same, or no tf2 listener would match our topic.
JAZZY_TF_MESSAGE_HASH = 'RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087'


def test_tf2_msgs_is_the_standard_type():
    from ament_index_python.packages import get_package_share_directory
    from tf2_msgs.msg import TFMessage

    assert TFMessage.get_fields_and_field_types() == {
        'transforms': 'sequence<geometry_msgs/TransformStamped>'}
    path = os.path.join(get_package_share_directory('tf2_msgs'), 'msg', 'TFMessage.json')
    with open(path, encoding='utf-8') as fh:
        hashes = {h['type_name']: h['hash_string'] for h in json.load(fh)['type_hashes']}
    assert hashes['tf2_msgs/msg/TFMessage'] == JAZZY_TF_MESSAGE_HASH


def _ground_poses(static, moving):
    """{child: (position, quaternion)} in odom, composing odom -> main_body -> body."""
    tfs = {t.child_frame_id: t for t in list(static.transforms) + list(moving.transforms)}

    def pose(tf):
        t, r = tf.transform.translation, tf.transform.rotation
        return np.array([t.x, t.y, t.z]), Rotation.from_quat([r.x, r.y, r.z, r.w])

    root_p, root_r = pose(tfs['main_body'])
    assert tfs['main_body'].header.frame_id == 'odom'
    out = {'main_body': (root_p, root_r)}
    for child, tf in tfs.items():
        if child != 'main_body':
            assert tf.header.frame_id == 'main_body', child
            p, r = pose(tf)
            out[child] = (root_p + root_r.apply(p), root_r * r)
    return out


def _tf_listener(ctx, executor):
    """Subscribe a node to /tf and /tf_static (latched); return their message lists."""
    from rclpy.node import Node
    from tf2_msgs.msg import TFMessage

    from mp3_sim.ros.visual import LATCHED

    listener = Node('tf_listener', context=ctx)
    moving, static = [], []
    listener.create_subscription(TFMessage, '/tf', moving.append, 100)
    listener.create_subscription(TFMessage, '/tf_static', static.append, LATCHED)
    executor.add_node(listener)
    return moving, static


def test_a_tf2_subscriber_gets_the_model_body_poses(ros_context, executor):
    """A TFMessage subscriber of /tf and /tf_static: every body at Model.body_poses, 1e-9."""
    from rclpy.parameter import Parameter

    from mp3_sim.integrators import Layout
    from mp3_sim.ros.simulator_node import SimulatorNode

    moving, static = _tf_listener(ros_context, executor)
    sim = SimulatorNode(context=ros_context, parameter_overrides=[
        Parameter('model', value='simplified'), Parameter('start_paused', value=False),
        Parameter('real_time_factor', value=0.0), Parameter('compiled', value=False)])
    executor.add_node(sim)
    assert spin_until(executor, lambda: static and len(moving) >= 3)
    sim.paused = True                 # the state stays that of the last /tf from now on
    for _ in range(20):
        executor.spin_once(timeout_sec=0.02)
    model = sim.core.model
    pose, x, z = Layout(model).split(np.asarray(sim.core.state, float))
    want = model.body_poses(x, z if model.nz else None, pose=pose)
    got = _ground_poses(static[-1], moving[-1])
    assert set(got) == set(want) == {b.name for b in model.bodies()}
    stamp = moving[-1].transforms[0].header.stamp
    assert stamp.sec * 10**9 + stamp.nanosec == sim._stamp_ns()
    for body, (p, q) in want.items():
        np.testing.assert_allclose(got[body][0], p, rtol=0, atol=1e-9, err_msg=body)
        # q and -q are the same rotation: compare the rotation matrices
        np.testing.assert_allclose(got[body][1].as_matrix(), Rotation.from_quat(q).as_matrix(),
                                   rtol=0, atol=1e-9, err_msg=body)
    sim.close()


def test_simulator_executable_publishes_tf_for_every_body(ros_context, executor):
    """Only `simulator` running: a TFMessage subscriber gets a frame for every body."""
    from mp3_sim.model import Model
    from mp3_sim.vehicle_params import load_vehicle

    moving, static = _tf_listener(ros_context, executor)
    proc = subprocess.Popen([_exe('simulator'), '--ros-args', '-p', 'model:=simplified'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        _wait_for_line(proc, 'simulator: mp3 three_wheeler_simplified')
        assert spin_until(executor, lambda: static and len(moving) >= 5, max_spins=1200)
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    bodies = {b.name for b in Model(load_vehicle('mp3'), 'simplified', compiled=False).bodies()}
    frames = {t.child_frame_id for t in static[-1].transforms} | \
        {t.child_frame_id for t in moving[-1].transforms}
    assert frames == bodies
