# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator node: bad inputs, ~/linearize, stops and reset, determinism, executable."""

import json
import math
import signal
import subprocess

import numpy as np
import pytest

from conftest import ros2_run_executable as _exe, spin_until
from conftest import wait_for_line as _wait_for_line

pytestmark = pytest.mark.ros


def _sim(ctx, ns='/mp3', **params):
    from rclpy.parameter import Parameter

    from mp3_sim.ros.simulator_node import SimulatorNode

    base = {'model': 'simplified', 'real_time_factor': 0.0, 'initial_speed': 10.0,
            'compiled': False, 'start_paused': True}
    base.update(params)
    return SimulatorNode(context=ctx, namespace=ns,
                         parameter_overrides=[Parameter(k, value=v) for k, v in base.items()])


def test_bad_inputs_are_dropped_counted_and_never_integrated(ros_context, executor):
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.node import Node
    from std_msgs.msg import Float64

    sim = _sim(ros_context)
    helper = Node('helper', namespace='/mp3', context=ros_context)
    tq = helper.create_publisher(Float64, 'steering_torque', 10)
    fo = helper.create_publisher(Float64, 'drive_force', 10)
    diags = []
    helper.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 10)
    for n in (sim, helper):
        executor.add_node(n)
    assert spin_until(executor, lambda: tq.get_subscription_count() and
                      fo.get_subscription_count())
    trim_force = float(sim.core.u[1])
    for bad in (math.nan, math.inf, -math.inf, 501.0, -1e9):
        tq.publish(Float64(data=bad))
    for bad in (math.nan, 2.5e4):
        fo.publish(Float64(data=bad))
    tq.publish(Float64(data=1.5))
    assert spin_until(executor, lambda: sim.core.u[0] == 1.5 and
                      sum(sim.core.dropped.values()) == 7)
    assert sim.core.dropped == {'steering_torque': 5, 'drive_force': 2}
    assert sim.core.u[1] == trim_force          # the last good drive force is kept
    sim.paused = False
    steps = sim.core.steps
    assert spin_until(executor, lambda: sim.core.steps >= steps + 50)
    assert np.all(np.isfinite(sim.core.big)) and sim.core.status == 'running'
    sim.publish_diagnostics()

    def reported():
        vals = [{kv.key: kv.value for kv in s.values} for a in diags for s in a.status
                if s.name.endswith('simulator: vehicle')]
        return [v for v in vals if v['dropped_steering_torque'] == '5'
                and v['dropped_drive_force'] == '2']
    assert spin_until(executor, reported)
    assert reported()[-1]['steering_torque_nm'] == '1.5'


def test_linearize_service_matches_eigensweep(ros_context, executor):
    from std_srvs.srv import Trigger

    from mp3_analysis.modes.sweep import EigenSweep

    sim = _sim(ros_context, start_paused=False)
    executor.add_node(sim)
    assert spin_until(executor, lambda: sim.core.steps >= 50)
    client = sim.create_client(Trigger, '/mp3/simulator/linearize')
    assert spin_until(executor, client.service_is_ready)
    fut = client.call_async(Trigger.Request())
    assert spin_until(executor, fut.done)
    resp = fut.result()
    assert resp.success, resp.message
    res = json.loads(resp.message)
    assert res['refined'] is True and res['radius_m'] is None
    assert abs(res['speed_mps'] - 10.0) < 1e-6
    assert set(res['state']) == set(sim.core.model.state_names)
    assert {'steering_torque_nm', 'drive_force_n'} == set(res['inputs'])
    ref = EigenSweep(sim.core.model, [10.0])
    for mode in ('weave', 'wobble'):
        want = [lam for lam, lab, _v in ref.per_speed[0] if lab == mode and lam.imag > 0][0]
        got = [complex(e['re'], e['im']) for e in res['eigenvalues']
               if e['mode'] == mode and e['im'] > 0][0]
        assert abs(got - want) <= 0.05 * abs(want), (mode, got, want)


def test_capsize_stops_cleanly_and_reset_restarts(ros_context, executor):
    from std_srvs.srv import Trigger

    sim = _sim(ros_context, start_paused=False, max_roll=0.05)
    executor.add_node(sim)
    sim.core.set_input(0, 40.0)      # a hard steering torque: the vehicle falls over
    assert spin_until(executor, lambda: sim.core.stopped, max_spins=4000)
    assert sim.core.status in ('capsized', 'diverged') and 'at t =' in sim.core.reason
    steps, t_stop = sim.core.steps, sim.core.t
    for _ in range(20):
        executor.spin_once(timeout_sec=0.01)
    assert sim.core.steps == steps and sim.core.t == t_stop    # integration halted
    assert np.all(np.isfinite(sim.core.big))
    level, message, values = sim.status()
    assert level == 2 and values['status'] == sim.core.status and message == sim.core.reason
    client = sim.create_client(Trigger, '/mp3/simulator/reset')
    assert spin_until(executor, client.service_is_ready)
    fut = client.call_async(Trigger.Request())
    assert spin_until(executor, fut.done) and fut.result().success
    assert sim.core.status == 'running' and sim.core.t >= t_stop   # the clock never goes back
    assert spin_until(executor, lambda: sim.core.steps > steps + 20)


def test_replayed_inputs_give_the_same_trajectory(ros_context, executor):
    from rclpy.node import Node
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64

    from mp3_sim.ros.node_common import STATE_QOS

    sims = [_sim(ros_context, ns=f'/run{i}') for i in range(2)]
    helper = Node('replayer', context=ros_context)
    pubs = [(helper.create_publisher(Float64, f'/run{i}/steering_torque', 10),
             helper.create_publisher(Float64, f'/run{i}/drive_force', 10)) for i in range(2)]
    seen = [[], []]
    for i in range(2):
        helper.create_subscription(JointState, f'/run{i}/joint_states',
                                   lambda m, i=i: seen[i].append(m), STATE_QOS)
    for n in sims + [helper]:
        executor.add_node(n)
    assert spin_until(executor, lambda: all(p.get_subscription_count() for pp in pubs
                                            for p in pp))
    rng = np.random.default_rng(7)
    sequence = [(float(rng.normal(0, 2.0)), float(60 + rng.normal(0, 20))) for _ in range(8)]
    for k, (tau, force) in enumerate(sequence):
        for tq, fo in pubs:
            tq.publish(Float64(data=tau))
            fo.publish(Float64(data=force))
        assert spin_until(executor, lambda: all(s.core.u[0] == tau and s.core.u[1] == force
                                                for s in sims))
        for s in sims:
            s.core.advance()
            s.publish()
    assert spin_until(executor, lambda: all(len(x) >= len(sequence) for x in seen))
    assert np.array_equal(sims[0].core.big, sims[1].core.big)
    assert sims[0].core.steps == 8 * sims[0].core.chunk
    for a, b in zip(seen[0], seen[1]):
        assert list(a.position) == list(b.position) and list(a.velocity) == list(b.velocity)
    assert abs(sims[0].core.value('phi')) > 0     # the inputs did something


def test_simulator_executable_starts_and_exits_cleanly_on_sigint():

    proc = subprocess.Popen([_exe('simulator'), '--ros-args', '-p', 'model:=simplified'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        seen = _wait_for_line(proc, 'simulator: mp3 three_wheeler_simplified')
        assert 'simulator: mp3' in seen, seen
        proc.send_signal(signal.SIGINT)
        _out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    err = seen + err.decode(errors='replace')
    assert proc.returncode == 0, err
    assert 'Traceback' not in err


def test_bad_parameter_is_refused_with_one_line():
    res = subprocess.run([_exe('simulator'), '--ros-args', '-p', 'model:=rigid'],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2 and 'Traceback' not in res.stderr
    assert "simulator: error: parameter 'model': 'rigid' is out of range" in res.stderr
