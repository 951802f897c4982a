# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""End to end: simulator + virtual_driver + analysis (in process, on /clock) into MCAP."""

import math

import pytest

from conftest import spin_until

pytestmark = pytest.mark.ros


def test_analysis_sweep_into_mcap_matches_eigen(ros_context, executor, tmp_path):
    from mcap.reader import make_reader
    from mcap_ros2.reader import read_ros2_messages
    from rclpy.parameter import Parameter

    from mp3_analysis.ros.analysis_node import AnalysisNode
    from mp3_analysis.modes.sweep import EigenSweep
    from mp3_driver.ros.driver_node import DriverNode
    from mp3_sim.ros.simulator_node import SimulatorNode

    def params(**kw):
        return [Parameter(k, value=v) for k, v in kw.items()]

    out = tmp_path / 'analysis.mcap'
    sim = SimulatorNode(context=ros_context, parameter_overrides=params(
        model='simplified', real_time_factor=0.0, initial_speed=10.0, compiled=True))
    drv = DriverNode(context=ros_context, parameter_overrides=params(
        model='simplified', speed=10.0, use_sim_time=True))
    ana = AnalysisNode(context=ros_context, parameter_overrides=params(
        model='simplified', speeds=[10.0, 20.0], output=str(out), use_sim_time=True,
        settle_timeout=40.0))
    for n in (sim, drv, ana):
        executor.add_node(n)
    assert spin_until(executor, lambda: ana.finished or sim.core.stopped,
                      max_spins=400000, step=0.0)
    assert not sim.core.stopped, sim.core.reason
    ana.close()
    assert [r.target_speed for r in ana.results] == [10.0, 20.0]
    assert all(r.steady and r.steady_state.trimmed for r in ana.results)

    ref = EigenSweep(sim.core.model, [10.0, 20.0])
    topics, results, attachments = set(), [], []
    with open(out, 'rb') as f:
        reader = make_reader(f)
        for _schema, channel, message in reader.iter_messages():
            topics.add(channel.topic)
            if channel.topic == '/mp3/analysis/eigen':
                assert channel.message_encoding == 'cdr' and _schema.encoding == 'ros2msg'
                assert _schema.name == 'mp3_stability_interfaces/msg/ModalAnalysis'
                assert channel.metadata['topic_type_hash'].startswith('RIHS01_')
        f.seek(0)
        attachments = [a.name for a in make_reader(f).iter_attachments()]
    for t in ('/mp3/joint_states', '/mp3/model_state', '/mp3/odom', '/mp3/steering_torque',
              '/mp3/drive_force', '/mp3/tyre/rear', '/mp3/tyre/left', '/mp3/tyre/right',
              '/mp3/driver/command', '/clock', '/diagnostics', '/mp3/analysis/eigen'):
        assert t in topics, (t, sorted(topics))
    assert any('parameters' in a for a in attachments)
    # the whole bag decodes as ROS 2 messages, no topic filter (every channel ros2msg/CDR)
    decoded = [m.channel.topic for m in read_ros2_messages(str(out))]
    assert set(decoded) == topics and decoded.count('/mp3/analysis/eigen') == 2
    assert decoded.count('/robot_description') == 1 and decoded.count('/tf_static') == 1
    assert decoded.count('/tf') == ana.visuals.written > 100 and '/mp3/scene' in topics
    # the typed results decode field by field with the embedded schema alone
    results = [m.ros_msg for m in read_ros2_messages(str(out), topics=['/mp3/analysis/eigen'])]
    assert len(results) == 2
    for k, (res, live) in enumerate(zip(results, ana.results)):
        assert res.vehicle == 'mp3' and res.target_speed == [10.0, 20.0][k] and res.steady
        assert res.radius == 0.0 and abs(res.speed - [10, 20][k]) < 0.06
        assert list(res.steady_state.state_names) == list(sim.core.model.state_names)
        assert list(res.steady_state.state) == list(live.steady_state.state)
        assert [(e.re, e.im, e.mode) for e in res.eigenvalues] == \
            [(e.re, e.im, e.mode) for e in live.eigenvalues]
        for e in res.eigenvalues:
            assert e.frequency == pytest.approx(abs(e.im) / (2 * math.pi), abs=1e-12)
        for mode in ('weave', 'wobble'):
            want = [lam for lam, lab, _v in ref.per_speed[k] if lab == mode
                    and lam.imag > 0][0]
            got = [complex(e.re, e.im) for e in res.eigenvalues
                   if e.mode == mode and e.im > 0][0]
            assert abs(got - want) <= 0.05 * abs(want), (k, mode, got, want)
