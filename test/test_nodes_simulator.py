# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator node: bad inputs, ~/linearize, stops and reset, determinism, executable."""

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


def _call_linearize(sim, executor, **request):
    from mp3_stability_interfaces.srv import Linearize

    client = sim.create_client(Linearize, '/mp3/simulator/linearize')
    assert spin_until(executor, client.service_is_ready)
    fut = client.call_async(Linearize.Request(**request))
    assert spin_until(executor, fut.done, max_spins=20000)
    return fut.result()


def _sorted_roots(values):
    return sorted(values, key=lambda v: (round(abs(v), 6), -v.imag))


def test_linearize_service_matches_eigensweep(ros_context, executor):
    """The typed ~/linearize at the current state gives mp3-stability eigen's roots to 1e-9."""
    from mp3_analysis.modes.sweep import EigenSweep

    sim = _sim(ros_context, start_paused=False)
    executor.add_node(sim)
    assert spin_until(executor, lambda: sim.core.steps >= 50)
    resp = _call_linearize(sim, executor, current_state=True, with_matrices=True)
    assert resp.success, resp.message
    an = resp.analysis
    model = sim.core.model
    assert an.steady_state.trimmed and an.radius == 0.0 and an.vehicle == 'mp3'
    assert abs(an.speed - 10.0) < 1e-6
    assert list(an.steady_state.state_names) == list(model.state_names)
    assert list(an.steady_state.input_names) == list(model.input_names)
    stamp_ns = an.header.stamp.sec * 10**9 + an.header.stamp.nanosec
    assert 50 * 10**6 <= stamp_ns <= sim._stamp_ns()      # the sim time of the state
    nx, nu = len(resp.state_names), len(resp.input_names)
    assert (nx, nu) == (model.nx, model.nu) and len(resp.a) == nx * nx and len(resp.b) == nx * nu
    ref = EigenSweep(model, [10.0])
    want = _sorted_roots([lam for lam, _lab, _v in ref.per_speed[0]])
    got = _sorted_roots([complex(e.re, e.im) for e in an.eigenvalues])
    assert len(got) == len(want) == nx
    assert max(abs(g - w) for g, w in zip(got, want)) <= 1e-9 * max(1.0, max(map(abs, want)))
    names = {lab for _lam, lab, _v in ref.per_speed[0]}
    assert {'weave', 'wobble'} <= {e.mode for e in an.eigenvalues} <= names
    for e in an.eigenvalues:    # the derived fields are those of the root
        lam = complex(e.re, e.im)
        assert e.frequency == pytest.approx(abs(lam.imag) / (2 * math.pi), abs=1e-12)
        if abs(lam) > 0:
            assert e.damping_ratio == pytest.approx(-lam.real / abs(lam), abs=1e-12)
    a = np.array(resp.a).reshape(nx, nx)      # A itself: its roots are the eigenvalues
    assert _sorted_roots(np.linalg.eigvals(a)) == pytest.approx(got, abs=1e-9)


def test_linearize_service_at_an_operating_point(ros_context, executor):
    """An operating point (speed, radius) is trimmed like `eigen`; a bad one is refused."""
    from mp3_analysis.modes.sweep import EigenSweep

    sim = _sim(ros_context)
    executor.add_node(sim)
    resp = _call_linearize(sim, executor, current_state=False, speed=15.0, radius=50.0)
    assert resp.success, resp.message
    assert resp.analysis.radius == 50.0 and resp.analysis.steady_state.trimmed
    assert len(resp.a) == 0                  # no matrices unless asked for
    ref = EigenSweep(sim.core.model, [15.0], 50.0)
    want = _sorted_roots([lam for lam, _lab, _v in ref.per_speed[0]])
    got = _sorted_roots([complex(e.re, e.im) for e in resp.analysis.eigenvalues])
    assert max(abs(g - w) for g, w in zip(got, want)) <= 1e-9 * max(map(abs, want))
    bad = _call_linearize(sim, executor, current_state=False, speed=-1.0)
    assert not bad.success and 'speed' in bad.message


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
