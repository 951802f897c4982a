# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The foxglove bridge: a WebSocket client gets the transforms and scene of a live simulation."""

import asyncio
import base64
import json
import math
import struct
import threading

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle

pytestmark = pytest.mark.ros


def _decoder(channel):
    """Return the protobuf class of an advertised channel, from its FileDescriptorSet."""
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    files = descriptor_pb2.FileDescriptorSet.FromString(base64.b64decode(channel['schema']))
    pool = descriptor_pool.DescriptorPool()
    for f in files.file:
        pool.Add(f)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(channel['schemaName']))


async def _receive(port, topics, per_topic):
    """Subscribe to ``topics``; return {topic: [decoded message, ...]} (``per_topic`` each)."""
    import websockets
    from google.protobuf.json_format import MessageToDict

    got = {t: [] for t in topics}
    async with websockets.connect(f'ws://127.0.0.1:{port}',
                                  subprotocols=['foxglove.sdk.v1']) as ws:
        subs = {}
        while any(len(v) < per_topic for v in got.values()):
            frame = await asyncio.wait_for(ws.recv(), timeout=30)
            if isinstance(frame, str):
                op = json.loads(frame)
                if op['op'] == 'advertise':
                    for ch in op['channels']:
                        if ch['topic'] in got:
                            sid = len(subs) + 1
                            subs[sid] = (ch['topic'], ch)
                            await ws.send(json.dumps({'op': 'subscribe', 'subscriptions': [
                                {'id': sid, 'channelId': ch['id']}]}))
                continue
            assert frame[0] == 0x01                       # message data
            sid = struct.unpack_from('<I', frame, 1)[0]
            topic, ch = subs[sid]
            payload = frame[13:]
            if ch['encoding'] == 'json':
                got[topic].append(json.loads(payload))
            else:
                got[topic].append(MessageToDict(_decoder(ch).FromString(payload),
                                                always_print_fields_with_no_presence=True))
    return got


def _params(**kw):
    from rclpy.parameter import Parameter

    return [Parameter(k, value=v) for k, v in kw.items()]


def _spinning(executor, action):
    """Return ``action()``, run while ``executor`` spins in a thread (the client blocks)."""
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            executor.spin_once(timeout_sec=0.01)
    spinner = threading.Thread(target=spin)
    spinner.start()
    try:
        return action()
    finally:
        stop.set()
        spinner.join()


def _numbers(obj):
    if isinstance(obj, dict):
        return [v for x in obj.values() for v in _numbers(x)]
    if isinstance(obj, list):
        return [v for x in obj for v in _numbers(x)]
    return [obj] if isinstance(obj, (int, float)) and not isinstance(obj, bool) else []


def test_client_receives_finite_transforms_and_scene_of_a_running_simulation(ros_context,
                                                                              executor):
    from mp3_analysis.ros.foxglove_bridge import FoxgloveNode
    from mp3_sim.ros.simulator_node import SimulatorNode

    sim = SimulatorNode(context=ros_context, parameter_overrides=_params(
        model='simplified', real_time_factor=0.0, initial_speed=8.0, compiled=False))
    fox = FoxgloveNode(context=ros_context, parameter_overrides=_params(
        model='simplified', port=0, rate=20.0))
    for n in (sim, fox):
        executor.add_node(n)
    try:
        got = _spinning(executor, lambda: asyncio.run(_receive(
            fox.port, ['/tf', '/scene', '/mp3/plot/speed', '/mp3/plot/roll',
                       '/mp3/steering_torque'], 2)))
    finally:
        fox.close()
        sim.close()
    bodies = {b.name for b in sim.core.model.bodies()}
    for msg in got['/tf']:
        frames = {(t['parentFrameId'], t['childFrameId']): t for t in msg['transforms']}
        assert set(frames) == {('odom', 'main_body')} | {('main_body', b) for b in bodies
                                                         if b != 'main_body'}
        values = _numbers(msg['transforms'])
        assert values and all(math.isfinite(v) for v in values)
        root = frames[('odom', 'main_body')]
        quat = [root['rotation'][k] for k in 'xyzw']
        assert abs(np.linalg.norm(quat) - 1.0) < 1e-9
        assert 0.3 < root['translation']['z'] < 0.8          # the main body's mass centre
        roll = Rotation.from_quat(quat).as_euler('ZXY')[1]
        assert abs(roll) < 0.3                                 # upright, straight running
    for msg in got['/scene']:
        ids = {e['id'] for e in msg['entities']}
        assert ids == bodies
        assert all(math.isfinite(v) for v in _numbers(msg['entities']))
        wheels = [e for e in msg['entities'] if e['cylinders']]
        assert len(wheels) == 3 and all(e['frameLocked'] for e in msg['entities'])
    assert all(7.0 < msg['data'] < 9.0 for msg in got['/mp3/plot/speed'])
    assert all(abs(msg['data']) < 0.3 for msg in got['/mp3/plot/roll'])
    assert all(math.isfinite(msg['data']) for msg in got['/mp3/steering_torque'])


def test_executable_is_installed_and_refuses_a_bad_port_with_one_line():
    import subprocess

    from conftest import ros2_run_executable

    res = subprocess.run([ros2_run_executable('foxglove'), '--ros-args', '-p', 'port:=70000'],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and 'Traceback' not in res.stderr
    assert "foxglove: error: parameter 'port'" in res.stderr, res.stderr


def test_simulator_latches_the_urdf_and_holds_it_as_a_read_only_parameter(ros_context,
                                                                           executor):
    import xml.etree.ElementTree as ET

    from rclpy.node import Node
    from rclpy.parameter import Parameter
    from std_msgs.msg import String

    from conftest import spin_until
    from mp3_sim.ros.simulator_node import SimulatorNode
    from mp3_sim.ros.visual import LATCHED

    sim = SimulatorNode(context=ros_context, parameter_overrides=[
        Parameter('model', value='simplified'), Parameter('start_paused', value=True),
        Parameter('real_time_factor', value=0.0)])
    late = Node('late_listener', context=ros_context)      # subscribes after the publication
    got = []
    late.create_subscription(String, '/robot_description', got.append, LATCHED)
    for n in (sim, late):
        executor.add_node(n)
    assert spin_until(executor, lambda: got)
    robot = ET.fromstring(got[0].data)
    assert {link.get('name') for link in robot.findall('link')} == \
        {b.name for b in sim.core.model.bodies()}
    assert sim.get_parameter('robot_description').value == got[0].data
    result = sim.set_parameters([Parameter('robot_description', value='<robot/>')])[0]
    assert not result.successful
    sim.close()


def test_transform_message_carries_the_frame_tree_entry():
    from builtin_interfaces.msg import Time

    from mp3_sim.ros.visual import transform_message
    from mp3_sim.visual import Transform

    tf = Transform('main_body', 'wheel_left', np.array([0.75, 0.21, -0.26]),
                   Rotation.from_euler('z', 0.3).as_quat())
    msg = transform_message(tf, Time(sec=3, nanosec=5))
    assert (msg.header.frame_id, msg.child_frame_id) == ('main_body', 'wheel_left')
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (3, 5)
    t, r = msg.transform.translation, msg.transform.rotation
    assert [t.x, t.y, t.z] == pytest.approx(tf.translation, abs=0)
    assert [r.x, r.y, r.z, r.w] == pytest.approx(tf.rotation, abs=0)


def test_executable_serves_a_running_simulator_executable():
    # What a user runs: two processes on the graph, a WebSocket client on loopback.
    import re
    import signal
    import subprocess

    from conftest import ros2_run_executable, wait_for_line

    sim = subprocess.Popen([ros2_run_executable('simulator'), '--ros-args', '-p',
                            'model:=simplified', '-p', 'initial_speed:=8.0'],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    # the bridge takes no vehicle or model: it asks the running simulator
    fox = subprocess.Popen([ros2_run_executable('foxglove'), '--ros-args',
                            '-p', 'port:=0', '-p', 'rate:=20.0'],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        seen = wait_for_line(fox, 'foxglove: ws://')
        port = int(re.search(r'ws://127\.0\.0\.1:(\d+)', seen).group(1))
        got = asyncio.run(_receive(port, ['/tf', '/scene'], 1))
        for proc in (fox, sim):
            proc.send_signal(signal.SIGINT)
        codes = [proc.wait(timeout=60) for proc in (fox, sim)]
    finally:
        for proc in (fox, sim):
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    assert codes == [0, 0]
    transforms = got['/tf'][0]['transforms']
    n_bodies = len(Model(load_vehicle('mp3'), 'simplified', compiled=False).bodies())
    assert len(transforms) == n_bodies and all(math.isfinite(v) for v in _numbers(transforms))
    assert len(got['/scene'][0]['entities']) == n_bodies
    assert all(math.isfinite(v) for v in _numbers(got['/scene'][0]['entities']))


def test_bridge_without_parameters_follows_the_simulator_and_its_restart(ros_context,
                                                                           executor):
    """No parameters: the simulator's model is drawn, and another one after a restart."""
    from conftest import spin_until
    from mp3_analysis.ros.foxglove_bridge import FoxgloveNode
    from mp3_sim.ros.simulator_node import SimulatorNode

    def sim_with(model):
        return SimulatorNode(context=ros_context, parameter_overrides=_params(
            model=model, real_time_factor=1.0, compiled=False))

    def served(port):
        return _spinning(executor, lambda: asyncio.run(_receive(port, ['/tf', '/scene'], 1)))

    sim = sim_with('simplified')
    fox = FoxgloveNode(context=ros_context, parameter_overrides=_params(port=0, rate=20.0))
    pinned = FoxgloveNode(context=ros_context, parameter_overrides=_params(
        port=0, model='simplified'))
    for n in (sim, fox, pinned):
        executor.add_node(n)
    try:
        got = served(fox.port)
        simplified = {b.name for b in sim.core.model.bodies()}
        assert fox.model.name == sim.core.model.name
        assert {t['childFrameId'] for t in got['/tf'][0]['transforms']} == simplified
        assert {e['id'] for e in got['/scene'][0]['entities']} == simplified
        executor.remove_node(sim)
        sim.close()
        sim.destroy_node()
        sim = sim_with('full')                 # restarted with the other variant
        executor.add_node(sim)
        assert spin_until(executor, lambda: fox.model.name == sim.core.model.name,
                          max_spins=2000)
        got = served(fox.port)
        full = {b.name for b in sim.core.model.bodies()}
        assert {t['childFrameId'] for t in got['/tf'][0]['transforms']} == full
        # an explicit model wins over the simulator's
        assert spin_until(executor, lambda: pinned.model is not None, max_spins=2000)
        assert pinned.model.name.endswith('simplified') and pinned.explicit['model']
    finally:
        for n in (fox, pinned, sim):
            n.close()


@pytest.mark.ros
def test_follower_asks_again_when_an_answer_never_comes(ros_context, monkeypatch):
    """A request lost with a restarting simulator (or its reply) is given up and asked again.

    Before, the first request's future waited forever and the bridge never drew anything.
    """
    from rclpy.node import Node
    from rclpy.parameter import Parameter
    from rclpy.task import Future

    from mp3_analysis.ros import follow_simulator

    class Client:                      # the parameter services, up; answers only when told
        def __init__(self):
            self.asked = []

        def services_are_ready(self):
            return True

        def get_parameters(self, names):
            self.asked.append((names, Future()))
            return self.asked[-1][1]

    now = [100.0]
    monkeypatch.setattr(follow_simulator.time, 'monotonic', lambda: now[0])
    node = Node('follower_test', context=ros_context)
    got = []
    follower = follow_simulator.SimulatorFollower(node, 'simulator',
                                                  lambda *c: got.append(c))
    follower.client = client = Client()
    follower.poll()
    follower.poll()                    # still pending: not asked twice
    assert [n for n, _f in client.asked] == [['vehicle', 'model']]
    now[0] += follow_simulator.ANSWER_TIMEOUT + 0.1
    follower.poll()                    # no answer in time: asked again
    assert len(client.asked) == 2

    def answer(future, *values):
        msg = type('Response', (), {})()
        msg.values = [Parameter('p', value=v).to_parameter_msg().value for v in values]
        future.set_result(msg)

    answer(client.asked[0][1], 'mp3', 'full')          # the late answer is ignored
    assert len(client.asked) == 2 and got == []
    answer(client.asked[1][1], 'mp3', 'simplified')
    assert client.asked[2][0] == ['overrides']
    answer(client.asked[2][1], ['rider.mass=90'])
    assert got == [('mp3', ['rider.mass=90'], 'simplified')]
    follower.close()
    node.destroy_node()
