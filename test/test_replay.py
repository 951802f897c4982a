# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Replay of MCAP recordings: timing schedule, selection, remapping, in-process publishing."""

import pytest

from conftest import REPO, spin_until
from mp3_sim.errors import InputError

MS = 1_000_000


@pytest.fixture
def recording(tmp_path):
    """Write an MCAP file: Float64 torque every 10 ms, JointState every 20 ms, one JSON result."""
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64

    from mp3_analysis.ros.mcap_ros import RosMcapLogger as McapLogger

    path = tmp_path / 'ride.mcap'
    with McapLogger(path) as log:
        for i in range(40):
            t = 1_000 * MS + 10 * MS * i
            log.write_ros('/mp3/steering_torque', Float64(data=0.5 * i), t)
            if i % 2 == 0:
                log.write_ros('/mp3/joint_states',
                              JointState(name=['phi'], position=[0.01 * i]), t + 1)
        log.write_json('/mp3/analysis/eigen', {'speed_mps': 3.0}, 1_000 * MS)
    return str(path)


def test_schedule_follows_recorded_time_and_rate(recording):
    from mp3_driver.replay import Player

    player = Player(recording, rate=2.0)
    assert player.publications == {'/mp3/steering_torque': 'std_msgs/msg/Float64',
                                   '/mp3/joint_states': 'sensor_msgs/msg/JointState'}
    first = player.due(0)
    assert [(t, lt) for t, lt, _d in first] == [('/mp3/steering_torque', 1_000 * MS)]
    # 10 ms of wall time at rate 2 is 20 ms of recording: torques 1, 2 and states 0, 2.
    got = player.due(10 * MS)
    assert [lt - 1_000 * MS for _t, lt, _d in got] == [1, 10 * MS, 20 * MS]
    rest = player.due(10**12)
    times = [lt for _t, lt, _d in first + got + rest]
    assert times == sorted(times) and len(times) == 60
    assert player.finished and player.due(10**13) == []


def test_prepared_player_anchors_its_clock_after_reading(recording):
    from mp3_driver.replay import Player

    player = Player(recording, rate=2.0)
    player.prepare()                           # reads the file: no clock yet
    assert not player.started and player.next_due_wall() is None
    player.start(7 * MS)
    assert player.next_due_wall() == 7 * MS    # the first message is due at the start
    assert player.next_due_wall() == 7 * MS    # (prepare again changes nothing)
    player.prepare()
    assert [lt for _t, lt, _d in player.due(7 * MS)] == [1_000 * MS]
    assert player.next_due_wall() == 7 * MS + 1 // 2      # state 0 at +1 ns of recording


def test_selection_remap_and_loop(recording):
    from mp3_driver.replay import parse_remaps, Player

    remap = parse_remaps(['/mp3/steering_torque:=/mp3/replayed/steering_torque'])
    player = Player(recording, topics=['/mp3/steering_torque'], remap=remap, loop=True)
    assert list(player.publications) == ['/mp3/replayed/steering_torque']
    got = player.due(0) + player.due(1000 * MS)
    assert len(got) > 80 and player.loops >= 2 and not player.finished
    times = [lt for _t, lt, _d in got]
    assert all(b > a for a, b in zip(times, times[1:]))
    assert got[40][1] - got[0][1] == player.loop_shift_ns > 390 * MS
    assert got[40][2] == got[0][2]


def test_bad_parameters_are_refused_naming_them(recording, tmp_path):
    from mp3_driver.replay import parse_remaps, Player

    for pairs in (['nope'], [':=/x'], ['/a:=']):
        with pytest.raises(InputError, match='remap'):
            parse_remaps(pairs)
    with pytest.raises(InputError, match='topics'):
        Player(recording, topics=['/no/such'])
    with pytest.raises(InputError, match='rate'):
        Player(recording, rate=0.0)
    with pytest.raises(InputError, match='file'):
        Player(str(tmp_path / 'missing.mcap'))
    (tmp_path / 'junk.mcap').write_bytes(b'junk' * 10)
    with pytest.raises(InputError, match='junk.mcap'):
        Player(str(tmp_path / 'junk.mcap'))


@pytest.mark.ros
def test_node_publishes_recorded_messages_in_order(ros_context, executor, recording):
    import rclpy
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64

    from mp3_driver.ros.replay_node import ReplayNode

    listener = rclpy.create_node('listener', namespace='/mp3', context=ros_context)
    got = []
    listener.create_subscription(Float64, 'replayed/torque', lambda m: got.append(m.data), 1000)
    states = []
    listener.create_subscription(JointState, 'joint_states', states.append, 1000)
    node = ReplayNode(context=ros_context, parameter_overrides=[
        Parameter('file', value=recording),
        Parameter('rate', value=50.0),
        Parameter('remap', value=['/mp3/steering_torque:=/mp3/replayed/torque']),
        Parameter('publish_clock', value=True),
        Parameter('wait_for_subscribers', value=1)])
    clocks = []
    from rosgraph_msgs.msg import Clock

    listener.create_subscription(Clock, '/clock', clocks.append, 1000)
    executor.add_node(listener)
    executor.add_node(node)
    assert spin_until(executor, lambda: len(got) == 40 and len(states) == 20,
                      max_spins=4000, step=0.01)
    assert got == [0.5 * i for i in range(40)]
    assert [s.position[0] for s in states] == pytest.approx([0.01 * i for i in range(0, 40, 2)])
    assert clocks
    stamps = [c.clock.sec * 10**9 + c.clock.nanosec for c in clocks]
    assert stamps == sorted(stamps) and stamps[0] >= 1_000 * MS
    node.destroy_node()
    listener.destroy_node()


@pytest.mark.ros
def test_node_refuses_mistyped_parameter(ros_context, recording):
    from rclpy.parameter import Parameter

    from mp3_driver.ros.replay_node import ReplayNode

    with pytest.raises(InputError, match="parameter 'rate'"):
        ReplayNode(context=ros_context, parameter_overrides=[
            Parameter('file', value=recording), Parameter('rate', value='fast')])
    with pytest.raises(InputError, match="parameter 'rate'"):
        ReplayNode(context=ros_context, parameter_overrides=[
            Parameter('file', value=recording), Parameter('rate', value=-1.0)])


@pytest.mark.ros
def test_executable_replays_to_the_end_and_exits_0(recording):
    import os
    import subprocess

    from ament_index_python.packages import get_package_prefix

    exe = os.path.join(get_package_prefix('mp3_stability'), 'lib', 'mp3_stability', 'replay')
    params = os.path.join(REPO, 'config', 'ros', 'replay.yaml')
    res = subprocess.run([exe, '--ros-args', '--params-file', params,
                          '-p', f'file:={recording}', '-p', 'rate:=20.0',
                          '-p', 'publish_clock:=true', '-r', '__ns:=/replay_test'],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert 'Traceback' not in res.stderr
    assert 'replay finished: 60 messages' in res.stderr


@pytest.mark.ros
def test_node_leaves_out_uninstalled_types_unless_selected(ros_context, tmp_path,
                                                           monkeypatch):
    from rclpy.parameter import Parameter

    from mp3_analysis.recording.mcap_log import McapLogger
    from mp3_driver.ros import replay_node
    from mp3_driver.ros.replay_node import ReplayNode

    # tf2_msgs stands for a type missing here, whether or not this machine has it
    installed = replay_node.message_class

    def without_tf2(type_name):
        if type_name.startswith('tf2_msgs/'):
            raise InputError(f'message type {type_name} is not installed (tf2_msgs)')
        return installed(type_name)

    monkeypatch.setattr(replay_node, 'message_class', without_tf2)

    path = tmp_path / 'with_tf.mcap'
    with McapLogger(path) as log:
        for i in range(3):
            log.write_ros_fields('/mp3/steering_torque', 'std_msgs/msg/Float64',
                                 {'data': float(i)}, (i + 1) * MS)
            log.write_ros_fields('/tf', 'tf2_msgs/msg/TFMessage', {'transforms': []},
                                 (i + 1) * MS)
    node = ReplayNode(context=ros_context, parameter_overrides=[
        Parameter('file', value=str(path))])
    assert list(node.pubs) == ['/mp3/steering_torque']
    node.destroy_node()
    with pytest.raises(InputError, match='tf2_msgs'):
        ReplayNode(context=ros_context, parameter_overrides=[
            Parameter('file', value=str(path)), Parameter('topics', value=['/tf'])])


def _gap_errors_ms(recorded_ns, received_ns):
    """Per gap: |received spacing - recorded spacing| (ms)."""
    import numpy as np

    return np.abs(np.diff(np.asarray(received_ns, float))
                  - np.diff(np.asarray(recorded_ns, float))) * 1e-6


def _analysis_recording(path, gaps_ns):
    """Write /clock and joint_states as the analysis node logs them (log time = the stamp)."""
    import numpy as np
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState

    from mp3_analysis.ros.mcap_ros import RosMcapLogger

    log_ns = 5_000 * MS + np.concatenate([[0], np.cumsum(gaps_ns)])
    with RosMcapLogger(path) as log:
        for t in log_ns.tolist():
            clock = Clock()
            clock.clock.sec, clock.clock.nanosec = divmod(t, 1_000_000_000)
            log.write_ros('/clock', clock, t)
            state = JointState(name=['phi'], position=[1e-9 * t])
            state.header.stamp = clock.clock
            log.write_ros('/mp3/joint_states', state, t)
    return log_ns.tolist()


def _replayed_clock(ctx, executor, path, count):
    """Run the ``replay`` executable on ``path``; return [(stamp, received, source) ns]."""
    import os
    import subprocess

    from ament_index_python.packages import get_package_prefix
    from rclpy.node import Node
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState

    listener = Node('clock_listener', namespace='/mp3', context=ctx)
    got = []
    listener.create_subscription(
        Clock, '/clock', lambda m, info: got.append((
            m.clock.sec * 1_000_000_000 + m.clock.nanosec, info['received_timestamp'],
            info['source_timestamp'])), 1000)
    listener.create_subscription(JointState, 'joint_states', lambda _m: None, 1000)
    executor.add_node(listener)
    exe = os.path.join(get_package_prefix('mp3_stability'), 'lib', 'mp3_stability', 'replay')
    proc = subprocess.Popen([exe, '--ros-args', '-p', f'file:={path}',
                             '-p', 'wait_for_subscribers:=1'],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        assert spin_until(executor, lambda: len(got) == count or proc.poll() is not None,
                          max_spins=20000, step=0.01)
        assert proc.wait(timeout=30) == 0, proc.stderr.read()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        executor.remove_node(listener)
        listener.destroy_node()
    return got


# A control process that sleeps until fixed deadlines and prints its worst lateness (ms): the
# machine's own wake-up noise while the replay runs.
_CONTROL = """
import sys, time
end = time.monotonic_ns() + int(float(sys.argv[1]) * 1e9)
due, worst = time.monotonic_ns(), 0
while due < end:
    due += 7_000_000
    while time.monotonic_ns() < due:
        time.sleep(max(due - time.monotonic_ns(), 0) * 1e-9)
    worst = max(worst, time.monotonic_ns() - due)
print(worst * 1e-6)
"""


@pytest.mark.ros
def test_executable_replay_keeps_the_recorded_clock_spacing_within_5_ms(ros_context, executor,
                                                                          tmp_path):
    """An analysis-style recording (/clock and joint_states at irregular 4-16 ms spacing).

    Replayed by the ``replay`` executable (its own process): the spacing of /clock as the
    subscriber's middleware receives it (``received_timestamp``) and as the replay sent it
    (``source_timestamp``) follows the recorded log-time spacing within 5 ms at every gap.
    The machine is shared (2 cores of a VM, often at load 5-8, with stalls of 100 ms and
    more): a control process sleeping to fixed deadlines runs alongside, and a replay counts
    only when the control woke within 4 ms of every deadline (a quiet enough machine: a
    gap error is the difference of two wake-up delays, 1 ms is left for the replay); up
    to five replays, and the first that counts must hold the bound at every gap. When none
    counts the test is skipped with every attempt's figures (not passed).
    """
    import subprocess
    import sys

    import numpy as np

    gaps = np.random.default_rng(7).integers(4 * MS, 16 * MS, size=249)
    log_ns = _analysis_recording(tmp_path / 'analysis.mcap', gaps)
    span = (log_ns[-1] - log_ns[0]) * 1e-9 + 3.0
    attempts = []
    for _ in range(5):
        control = subprocess.Popen([sys.executable, '-c', _CONTROL, str(span)],
                                   stdout=subprocess.PIPE, text=True)
        got = _replayed_clock(ros_context, executor, tmp_path / 'analysis.mcap', len(log_ns))
        noise = float(control.communicate(timeout=60)[0])
        assert [g[0] for g in got] == log_ns                   # every one, in order
        errs = {what: _gap_errors_ms(log_ns, [g[col] for g in got])
                for col, what in ((1, 'received'), (2, 'source'))}
        attempts.append(({w: (round(float(np.median(e)), 3), round(float(e.max()), 3))
                          for w, e in errs.items()}, round(noise, 3)))
        print(f'/clock gap |error| (median, max) ms over {len(gaps)} gaps: {attempts[-1][0]}; '
              f'control process worst wake-up {noise:.3f} ms')
        if noise <= 4.0:
            assert max(e.max() for e in errs.values()) <= 5.0, attempts
            assert max(float(np.median(e)) for e in errs.values()) <= 1.0, attempts
            return
    pytest.skip(f'machine too loaded to judge 5 ms pacing (control wake-up > 4 ms in '
                f'every attempt): {attempts}')
