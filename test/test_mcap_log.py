# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""MCAP logger: ros2 profile, ros2msg schemas, CDR, JSON results, rosbag2 record, recorder."""

import json

import pytest

from conftest import spin_until


def read_ros(path, topics=None):
    """Return the decoded (log time ns, topic, message) of an MCAP file, in log-time order."""
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(path, 'rb') as fh:
        reader = make_reader(fh, decoder_factories=[DecoderFactory()])
        return [(m.log_time, c.topic, msg)
                for _s, c, m, msg in reader.iter_decoded_messages(topics=topics)]


def _joint_state(i):
    from sensor_msgs.msg import JointState

    return JointState(name=['phi', 'delta'], position=[0.001 * i, -0.5], velocity=[1.0, float(i)])


def test_definition_holds_dependencies_in_msg_convention():
    from mp3_analysis.recording.mcap_log import message_definition

    text = message_definition('nav_msgs/msg/Odometry')
    for dep in ('std_msgs/Header', 'builtin_interfaces/Time', 'geometry_msgs/PoseWithCovariance',
                'geometry_msgs/Pose', 'geometry_msgs/Point', 'geometry_msgs/Quaternion',
                'geometry_msgs/TwistWithCovariance', 'geometry_msgs/Twist',
                'geometry_msgs/Vector3'):
        assert text.count(f'\nMSG: {dep}\n') == 1, dep
    assert text.count('=' * 80 + '\nMSG: ') == 9


def test_written_file_reads_back_with_mcap_ros2_and_rclpy(tmp_path):
    from mcap.reader import make_reader
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64, String

    from mp3_analysis.ros.mcap_ros import RosMcapLogger as McapLogger

    path = tmp_path / 'log.mcap'
    n = 3000
    with McapLogger(path) as log:
        for i in range(n):
            log.write_ros('/mp3/joint_states', _joint_state(i), 1_000_000 * i)
            if i % 10 == 0:
                log.write_ros('/mp3/steering_torque', Float64(data=0.1 * i), 1_000_000 * i + 1)
        log.write_json('/mp3/analysis/eigen', {'speed_mps': 5.0, 're': -1.5, 'im': float('inf'),
                                               'mode': 'weave'}, 7,
                       schema={'title': 'mp3_stability/Eigen', 'type': 'object',
                               'properties': {'speed_mps': {'type': 'number'}}})
        log.attach_parameters('/mp3/simulator', {'rate': 1000.0, 'vehicle': 'mp3'})
    got = read_ros(path, ['/mp3/joint_states'])
    assert len(got) == n
    assert [t for t, _c, _m in got] == [1_000_000 * i for i in range(n)]
    assert list(got[123][2].position) == pytest.approx([0.123, -0.5])
    with open(path, 'rb') as fh:
        reader = make_reader(fh)
        header = reader.get_header()
        summary = reader.get_summary()
        assert header.profile == 'ros2'
        assert summary.statistics.message_count == n + n // 10 + 1
        assert summary.statistics.chunk_count > 1
        schemas = {s.name: s for s in summary.schemas.values()}
        assert schemas['sensor_msgs/msg/JointState'].encoding == 'ros2msg'
        assert schemas['std_msgs/msg/String'].encoding == 'ros2msg'
        assert {s.encoding for s in schemas.values()} == {'ros2msg'}
        for ch in summary.channels.values():
            assert ch.message_encoding == 'cdr'
            assert 'offered_qos_profiles' in ch.metadata
            assert ch.metadata['topic_type_hash'].startswith('RIHS01_')
        eigen = next(c for c in summary.channels.values() if c.topic == '/mp3/analysis/eigen')
        assert eigen.metadata['json_schema_name'] == 'mp3_stability/Eigen'
        assert json.loads(eigen.metadata['json_schema'])['properties'] == {
            'speed_mps': {'type': 'number'}}
        for cidx in summary.chunk_indexes:
            assert cidx.compression == 'zstd'
            assert cidx.uncompressed_size < 80 * 1024
        raw = [(c.topic, m) for _s, c, m in reader.iter_messages()]
        js = [m for t, m in raw if t == '/mp3/analysis/eigen']
        result = json.loads(deserialize_message(js[0].data, String).data)
        assert result == {'speed_mps': 5.0, 're': -1.5, 'im': None, 'mode': 'weave'}
        torques = [deserialize_message(m.data, Float64).data
                   for t, m in raw if t == '/mp3/steering_torque']
        assert torques == pytest.approx([0.1 * i for i in range(0, n, 10)])
        js0 = deserialize_message(next(m for t, m in raw if t == '/mp3/joint_states').data,
                                  JointState)
        assert list(js0.name) == ['phi', 'delta']
        atts = list(reader.iter_attachments())
        assert atts[0].media_type == 'application/yaml'
        assert b'ros__parameters' in atts[0].data


def test_every_message_reads_with_mcap_ros2_and_the_bag_carries_rosbag2_metadata(tmp_path):
    # rosbag2 and mcap_ros2 need every channel ros2msg/CDR: read the whole file, no filter.
    import yaml
    from mcap.reader import make_reader
    from mcap_ros2.reader import read_ros2_messages

    from mp3_analysis.recording.mcap_log import McapLogger

    path = tmp_path / 'whole.mcap'
    with McapLogger(path) as log:
        log.write_ros_fields('/mp3/steering_torque', 'std_msgs/msg/Float64', {'data': 1.5}, 10)
        log.write_json('/mp3/analysis/eigen', {'re': float('nan'), 'mode': 'weave'}, 20,
                       schema={'title': 'mp3_stability/Eigen', 'type': 'object'})
        log.write_json('/mp3/analysis/eigen', {'re': -2.0, 'mode': 'wobble'}, 30)
    got = [(m.channel.topic, m.ros_msg) for m in read_ros2_messages(str(path))]
    assert [t for t, _m in got] == ['/mp3/steering_torque'] + ['/mp3/analysis/eigen'] * 2
    assert got[0][1].data == 1.5
    assert [json.loads(m.data) for _t, m in got[1:]] == [{'re': None, 'mode': 'weave'},
                                                          {'re': -2.0, 'mode': 'wobble'}]
    with open(path, 'rb') as fh:
        records = {m.name: m.metadata for m in make_reader(fh).iter_metadata()}
    assert records['rosbag2']['ROS_DISTRO'] == 'jazzy'
    bag = yaml.safe_load(records['rosbag2']['serialized_metadata'])
    bag = bag['rosbag2_bagfile_information']
    assert bag['storage_identifier'] == 'mcap' and bag['message_count'] == 3
    assert bag['starting_time']['nanoseconds_since_epoch'] == 10
    assert bag['duration']['nanoseconds'] == 20
    counts = {t['topic_metadata']['name']: (t['topic_metadata']['type'], t['message_count'])
              for t in bag['topics_with_message_count']}
    assert counts == {'/mp3/steering_torque': ('std_msgs/msg/Float64', 1),
                      '/mp3/analysis/eigen': ('std_msgs/msg/String', 2)}


def test_bad_arguments(tmp_path):
    from std_msgs.msg import Float64

    from mp3_analysis.ros.mcap_ros import RosMcapLogger as McapLogger

    log = McapLogger(tmp_path / 'x.mcap')
    with pytest.raises(ValueError):
        log.write_ros('/a', Float64(), -1)
    with pytest.raises(ValueError):
        log.write_ros('/a', Float64(), 1.5)
    log.write_ros('/a', Float64(), 1)
    with pytest.raises(ValueError):
        log.write_json('/a', {}, 2)
    log.close()
    log.close()
    with pytest.raises(ValueError):
        log.write_ros('/a', Float64(), 3)


@pytest.mark.ros
def test_topic_recorder_records_raw_messages(ros_context, executor, tmp_path):
    import rclpy
    from std_msgs.msg import Float64

    from mp3_analysis.ros.mcap_ros import RosMcapLogger as McapLogger, TopicRecorder

    node = rclpy.create_node('recorder', namespace='/mp3', context=ros_context)
    executor.add_node(node)
    pub = node.create_publisher(Float64, 'steering_torque', 100)
    log = McapLogger(tmp_path / 'rec.mcap')
    rec = TopicRecorder(node, log, ['steering_torque'], discovery_period=0.1)
    assert spin_until(executor, lambda: rec.topics == ['/mp3/steering_torque'])
    sent = [0]

    def publish_until_recorded():
        if sent[0] < 50 and pub.get_subscription_count() > 0:
            pub.publish(Float64(data=float(sent[0])))
            sent[0] += 1
        return rec.counts['/mp3/steering_torque'] >= 50

    assert spin_until(executor, publish_until_recorded, max_spins=2000, step=0.01)
    rec.stop()
    log.close()
    vals = [m.data for _t, _c, m in read_ros(tmp_path / 'rec.mcap')]
    assert vals == [float(i) for i in range(50)]
    node.destroy_node()


@pytest.mark.ros
def test_a_stalled_recorder_keeps_the_stamps_spacing(ros_context, executor, tmp_path):
    """A batch taken at once (a recorder stall) is logged at the stamps, not at one time.

    /clock and every type that starts with a Header carry their stamp as log time, so a replay
    keeps the recorded spacing; a type without a stamp (Float64) gets the reception time.
    """
    import rclpy
    from mcap.reader import make_reader
    from rosgraph_msgs.msg import Clock
    from std_msgs.msg import Float64

    from mp3_analysis.ros.mcap_ros import log_time_ns, RosMcapLogger, starts_with_stamp
    from mp3_analysis.ros.mcap_ros import TopicRecorder

    assert starts_with_stamp('rosgraph_msgs/msg/Clock')
    assert starts_with_stamp('sensor_msgs/msg/JointState')
    assert not starts_with_stamp('std_msgs/msg/Float64')
    assert not starts_with_stamp('tf2_msgs/msg/TFMessage')
    node = rclpy.create_node('recorder', context=ros_context)
    executor.add_node(node)
    clock_pub = node.create_publisher(Clock, '/clock', 1000)
    value_pub = node.create_publisher(Float64, '/value', 1000)
    log = RosMcapLogger(tmp_path / 'stall.mcap')
    rec = TopicRecorder(node, log, ['/clock', '/value'], discovery_period=0.1, qos_depth=1000)
    assert spin_until(executor, lambda: len(rec.topics) == 2 and
                      clock_pub.get_subscription_count() and value_pub.get_subscription_count())
    t0 = node.get_clock().now().nanoseconds
    stamps = [t0 + k * 10_000_000 for k in range(100)]       # 1 s of a 100 Hz clock
    for ns in stamps:                                         # all sent while nobody spins
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = divmod(ns, 1_000_000_000)
        clock_pub.publish(msg)
        value_pub.publish(Float64(data=1.0))
    assert spin_until(executor, lambda: rec.counts['/clock'] == 100
                      and rec.counts['/value'] == 100, max_spins=4000, step=0.01)
    rec.stop()
    log.close()
    with open(tmp_path / 'stall.mcap', 'rb') as fh:
        times = {}
        for _s, ch, m in make_reader(fh).iter_messages(log_time_order=False):
            times.setdefault(ch.topic, []).append(m.log_time)
    assert times['/clock'] == stamps                          # the spacing of the stamps
    assert all(t >= t0 for t in times['/value'])              # reception times
    assert log_time_ns('rosgraph_msgs/msg/Clock', b'\0\1\0\0' + bytes(8), 42) == 42   # unset
