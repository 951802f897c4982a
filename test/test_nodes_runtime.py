# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Node run-time behaviour (issue 12): lockstep sim time, pause/reset, parameters, inputs.

Launch-free: the nodes run in-process on one executor, or as executables for the exit codes.
No timing assertions: waits are bounded spins on conditions.
"""

import math
import time

import numpy as np
import pytest

from conftest import spin_until

pytestmark = pytest.mark.ros

CIRCLE = {'radius': 20.0, 'speed': 10.0}
# The circle tests' numbers (0.4 m band about the 20 m circle) are those of the model with the
# frame-twist and rider-lean compliance, the `full` model before issue 22 made `full` the
# paper's 14-DOF one; with that model the driver's circle lies 20.26-20.41 m from the centre
# after 10 s in lockstep and up to 20.50 m after the pause (measured in the suite), just outside
# the band: a driver-tuning matter, reported, not hidden.
COMPLIANT = {'model': 'compliant'}


def _params(values):
    from rclpy.parameter import Parameter

    return [Parameter(k, value=v) for k, v in values.items()]


def _sim(ctx, ns='/mp3', **params):
    from mp3_sim.ros.simulator_node import SimulatorNode

    return SimulatorNode(context=ctx, namespace=ns, parameter_overrides=_params(params))


def _driver(ctx, ns='/mp3', **params):
    from mp3_driver.ros.driver_node import DriverNode

    return DriverNode(context=ctx, namespace=ns, parameter_overrides=_params(params))


def _close(executor, *nodes):
    for n in nodes:
        executor.remove_node(n)
        n.close()
        n.destroy_node()


def _fit_circle(xy):
    """Least-squares circle through the points (Kasa): (centre x, centre y, radius)."""
    x, y = xy[:, 0], xy[:, 1]
    a = np.column_stack([2 * x, 2 * y, np.ones_like(x)])
    cx, cy, c = np.linalg.lstsq(a, x ** 2 + y ** 2, rcond=None)[0]
    return cx, cy, math.sqrt(c + cx ** 2 + cy ** 2)


def _lockstep_circle(ctx, executor, ns, t_end=40.0, t_probe=35.0):
    """Run the lockstep circle to ``t_end`` s; return (states after 10 s, state at t_probe)."""
    sim = _sim(ctx, ns, real_time_factor=0.0, lockstep_inputs=['virtual_driver'],
               initial_speed=CIRCLE['speed'], **COMPLIANT)
    drv = _driver(ctx, ns, use_sim_time=True, **CIRCLE, **COMPLIANT)
    for n in (sim, drv):
        executor.add_node(n)
    track, probe = [], None
    steps_end = round(t_end / sim.period)
    while sim.core.steps < steps_end * sim.core.chunk and not sim.core.stopped:
        executor.spin_once(timeout_sec=1.0)
        if probe is None and sim.core.t >= t_probe - 1e-9:
            probe = (sim.core.t, sim.core.state.copy())
        if sim.core.t >= 10.0:
            track.append(sim.core.state[:2].copy())
        if sim.paused:     # the lockstep timed out: fail with its reason below
            break
    status = (sim.core.status, sim.core.reason, sim.paused, sim.core.t)
    commands = drv.commands
    _close(executor, sim, drv)
    return status, np.array(track), probe, commands


def test_lockstep_circle_stays_up_fits_the_radius_and_is_deterministic(ros_context, executor):
    runs = [_lockstep_circle(ros_context, executor, ns) for ns in ('/run_a', '/run_b')]
    for status, track, probe, commands in runs:
        assert status[:3] == ('running', '', False), status
        assert abs(status[3] - 40.0) < 1e-9
        assert probe is not None and abs(probe[0] - 35.0) < 1e-9
        cx, cy, radius = _fit_circle(track)
        dist = np.hypot(track[:, 0] - cx, track[:, 1] - cy)
        # within 0.5 % of the commanded 20 m (the driver steers the course, not the heading:
        # on the heading it held 20.32 m)
        assert abs(radius - 20.0) <= 0.1, radius
        assert np.all(np.abs(dist - 20.0) <= 0.1), (dist.min(), dist.max())
        assert math.hypot(cx, cy - 20.0) < 0.1          # the circle tangent at the start
        assert commands >= 4000                          # one answer per 10 ms period
    (_s, _t, probe_a, _c), (_s2, _t2, probe_b, _c2) = runs
    gap = float(np.max(np.abs(probe_a[1][:2] - probe_b[1][:2])))
    assert gap <= 1e-6, gap
    assert np.array_equal(probe_a[1], probe_b[1])       # bit-identical, in fact


def test_lockstep_wait_is_reported_and_times_out_into_pause(ros_context, executor):
    sim = _sim(ros_context, model='simplified', real_time_factor=0.0,
               lockstep_inputs=['ghost'], lockstep_timeout=0.6)
    executor.add_node(sim)
    assert sim.waiting_for() == ['ghost'] and sim.core.steps == 0
    level, message, values = sim.status()
    assert values['lockstep_waiting_for'] == 'ghost'
    end = time.monotonic() + 30.0
    while not sim.paused and time.monotonic() < end:
        executor.spin_once(timeout_sec=0.1)
    assert sim.paused and sim.core.steps == 0          # it paused instead of hanging
    assert sim.run_timers == () and len(list(sim.timers)) == 1  # idle: only diagnostics
    _close(executor, sim)


def _pause_service(node, executor, value):
    from std_srvs.srv import SetBool

    client = node.create_client(SetBool, f'{node.get_namespace()}/simulator/pause')
    assert spin_until(executor, client.service_is_ready)
    fut = client.call_async(SetBool.Request(data=value))
    assert spin_until(executor, fut.done) and fut.result().success


def _spin_wall(executor, seconds, sample=None):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.01)
        if sample is not None:
            sample()


def test_pause_mid_circle_at_real_time_freezes_the_driver_and_resumes_on_the_circle(
        ros_context, executor):
    # Paced lockstep: on a loaded machine the run falls behind real time rather than letting
    # the controller's delay grow (the free-paced loop can then pass the steering lock).
    sim = _sim(ros_context, real_time_factor=1.0, initial_speed=CIRCLE['speed'],
               lockstep_inputs=['virtual_driver'], **COMPLIANT)
    drv = _driver(ros_context, **CIRCLE, **COMPLIANT)
    for n in (sim, drv):
        executor.add_node(n)
    assert spin_until(executor, lambda: sim.core.t >= 8.0 or sim.core.stopped,
                      max_spins=100000, step=0.01)
    _pause_service(sim, executor, True)
    assert spin_until(executor, lambda: drv.sim_state == 'paused')
    frozen = (sim.core.t, drv.commands, drv.driver._int_roll, drv.driver._int_speed,
              drv.driver._int_yaw)
    _spin_wall(executor, 2.0)
    assert (sim.core.t, drv.commands, drv.driver._int_roll, drv.driver._int_speed,
            drv.driver._int_yaw) == frozen           # nothing integrated, nothing sent
    assert sim.run_timers == () and len(list(sim.timers)) == 1  # idle while paused
    _pause_service(sim, executor, False)
    track = []
    t_resume = sim.core.t
    assert spin_until(executor, lambda: (track.append(sim.core.state[:2].copy())
                                         or sim.core.t >= t_resume + 4.0 or sim.core.stopped),
                      max_spins=100000, step=0.01)
    assert sim.core.status == 'running', sim.core.reason
    dist = np.hypot(np.array(track)[:, 0], np.array(track)[:, 1] - 20.0)
    assert np.all(np.abs(dist - 20.0) <= 0.4), (dist.min(), dist.max())
    _close(executor, sim, drv)


def test_driver_resets_its_loops_on_a_simulator_reset(ros_context):
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

    drv = _driver(ros_context, model='simplified', **CIRCLE)

    def status(message, resets):
        return DiagnosticArray(status=[DiagnosticStatus(
            name='sim_status', message=message,
            values=[KeyValue(key='resets', value=str(resets))])])
    drv.on_sim_status(status('running', 0))
    drv.driver._int_roll, drv.anchor = 0.3, (1.0, 2.0, 0.1)
    drv.on_sim_status(status('running', 1))
    assert drv.driver._int_roll == 0.0 and drv.anchor is None
    drv.on_sim_status(status('stopped', 1))
    drv.state = ((0.0, 0.0, 0.0), np.zeros(len(drv.builder.names)), 0)
    assert drv.answer(1.0) is None and drv.commands == 0
    drv.destroy_node()


def test_set_parameters_refuses_bad_values_and_applies_live_ones(ros_context, executor):
    from rcl_interfaces.msg import ParameterType
    from rcl_interfaces.srv import SetParameters
    from rclpy.parameter import Parameter

    sim = _sim(ros_context, model='simplified', start_paused=True)
    executor.add_node(sim)
    client = sim.create_client(SetParameters, '/mp3/simulator/set_parameters')
    assert spin_until(executor, client.service_is_ready)

    def put(name, value):
        fut = client.call_async(SetParameters.Request(
            parameters=[Parameter(name, value=value).to_parameter_msg()]))
        assert spin_until(executor, fut.done)
        return fut.result().results[0]
    res = put('dt', -5.0)
    assert not res.successful and 'dt' in res.reason
    assert sim.core.dt == 0.001
    for name, value in (('model', 'bogus'), ('max_roll', 5.0), ('real_time_factor', -1.0),
                        ('input_timeout', math.nan), ('max_catch_up', 0)):
        res = put(name, value)
        assert not res.successful and res.reason, (name, value)
    assert put('max_roll', 0.9).successful and sim.core.max_roll == 0.9
    assert put('max_steering_torque', 80.0).successful and sim.core.limits[0] == 80.0
    assert put('real_time_factor', 2.0).successful and sim.rtf == 2.0
    desc = sim.describe_parameters(['overrides', 'dt', 'real_time_factor'])
    assert desc[0].type == ParameterType.PARAMETER_STRING_ARRAY
    assert desc[1].read_only and desc[1].floating_point_range[0].to_value == 0.01
    assert not desc[2].read_only and desc[2].description
    _close(executor, sim)


def test_default_simulator_selects_the_compiled_loop(ros_context):
    from mp3_sim.ros.simulator_node import SimulatorNode

    sim = SimulatorNode(context=ros_context, parameter_overrides=_params({
        'model': 'simplified', 'start_paused': True}))
    assert sim.cfg['compiled'] is True
    assert sim.core.integrator.loop.class_name() == 'External'     # the C library
    assert sim.cfg['real_time_factor'] == 1.0 and sim.cfg['model'] == 'simplified'
    sim.close()
    sim.destroy_node()


def test_simulator_refuses_use_sim_time(ros_context):
    from mp3_sim.errors import InputError

    with pytest.raises(InputError, match='owns the clock'):
        _sim(ros_context, model='simplified', use_sim_time=True)


def test_stale_input_decays_to_zero_and_is_reported(ros_context):
    sim = _sim(ros_context, model='simplified', compiled=False, real_time_factor=0.0,
               start_paused=True, input_timeout=0.2)
    sim.core.set_input(0, 5.0)
    sim.run.resume()                  # step by hand, without the timer
    for _ in range(10):
        sim.tick()
    assert sim.core.u[0] == 5.0 and not sim.run.stale     # fresh for 0.1 s
    for _ in range(60):
        sim.tick()
    assert sim.run.stale == ['steering_torque'] and abs(sim.core.u[0]) < 5.0 * math.exp(-3)
    level, message, values = sim.status()
    assert level == 1 and 'stale input (steering_torque)' in message
    assert values['stale_inputs'] == 'steering_torque'
    sim.core.set_input(0, 1.0)
    sim.tick()
    assert sim.core.u[0] == 1.0 and not sim.run.stale
    sim.close()
    sim.destroy_node()


def test_falling_behind_real_time_is_a_warning(ros_context):
    sim = _sim(ros_context, model='simplified', start_paused=True)
    sim.run.resume()                  # running (as far as the status says), no timer
    sim.achieved_rtf = 0.48
    level, message, values = sim.status()
    assert level == 1 and 'achieved real-time factor 0.48 of 1' in message
    assert values['real_time_factor_achieved'] == '0.48'
    sim.achieved_rtf = 0.97
    assert sim.status()[0] == 0
    sim.close()
    sim.destroy_node()


def test_state_streams_use_sensor_data_qos_and_inputs_deep_queues(ros_context):
    from rclpy.qos import DurabilityPolicy, ReliabilityPolicy

    sim = _sim(ros_context, model='simplified', start_paused=True)
    for pub in [sim.joint_pub, sim.state_pub, sim.odom_pub, *sim.tyre_pubs.values()]:
        assert pub.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT
    assert sim.status_pub.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL
    depths = {s.topic_name: s.qos_profile.depth for s in sim.subscriptions}
    assert depths['/mp3/steering_torque'] == depths['/mp3/input_stamped'] == 1000
    sim.close()
    sim.destroy_node()


def test_driver_clamps_an_infeasible_target_with_a_warning(ros_context):
    from mp3_driver.controller import lean_limited_speed, MAX_LEAN

    drv = _driver(ros_context, model='simplified', speed=15.0, radius=20.0)
    limit = math.sqrt(9.81 * 20.0 * math.tan(MAX_LEAN))
    assert limit < 15.0 and drv.driver.target_speed == pytest.approx(limit, rel=1e-3)
    assert lean_limited_speed(20.0, drv.driver.g) == drv.driver.target_speed
    drv.set_target(10.0, 20.0)               # feasible: 10^2 / (g 20) = 0.51 < tan(40 deg)
    assert drv.driver.target_speed == 10.0
    drv.set_target(30.0, math.inf)           # straight: no lean needed
    assert drv.driver.target_speed == 30.0
    drv.destroy_node()


def test_rider_input_file_source_starts_when_the_simulator_subscribes(ros_context, executor):
    import os

    from rclpy.node import Node
    from std_msgs.msg import Float64

    from conftest import REPO
    from mp3_driver.ros.rider_input_node import RiderInputNode

    path = os.path.join(REPO, 'config', 'manoeuvres', 'wobble_impulse.yaml')
    ns = '/rider_start'        # a namespace of its own: no other test's node listens there
    node = RiderInputNode(context=ros_context, namespace=ns, parameter_overrides=_params(
        {'source': 'file', 'file': path}))
    executor.add_node(node)
    assert node.tick(1_000_000_000) is None and node.core.start is None   # nobody listens
    listener = Node('listener', namespace=ns, context=ros_context)
    for topic in ('steering_torque', 'drive_force'):
        listener.create_subscription(Float64, topic, lambda _m: None, 10)
    executor.add_node(listener)
    assert spin_until(executor, lambda: node._ready(0.0))
    node._timer.cancel()
    assert node.tick(5_000_000_000) is not None and node.started
    assert node.core.start == pytest.approx(5.0 + node.core.start_delay)
    _close(executor, node)
    listener.destroy_node()


def _burst_rig(ctx, executor):
    """Return (paused simulator, node, its steering_torque publisher), matched, one sent."""
    from rclpy.node import Node
    from std_msgs.msg import Float64

    from mp3_sim.ros.node_common import INPUT_QOS

    # A namespace of its own: a publisher left on /mp3/steering_torque by another test would
    # make a gap read as a second publisher's stream rather than as loss.
    sim = _sim(ctx, '/burst', model='simplified', compiled=False, start_paused=True)
    helper = Node('burst', namespace='/burst', context=ctx)
    pub = helper.create_publisher(Float64, 'steering_torque', INPUT_QOS)
    for n in (sim, helper):
        executor.add_node(n)
    assert spin_until(executor, lambda: pub.get_subscription_count() > 0)
    # The publisher seeing the subscription does not mean the subscription sees the publisher
    # (discovery runs both ways): a message sent before that never exists for the simulator,
    # and no count could know of it. One message taken proves the reader side matched too.
    pub.publish(Float64(data=0.0))
    assert spin_until(executor, lambda: sim.received == 1, max_spins=2000, step=0.01)
    return sim, helper, pub


def test_an_input_burst_is_queued_not_lost(ros_context, executor):
    from std_msgs.msg import Float64

    sim, helper, pub = _burst_rig(ros_context, executor)
    burst = 900                   # a 10 kHz source during one 100 Hz publish period is 100
    for i in range(burst):
        pub.publish(Float64(data=0.001 * (i + 1)))
    taken = burst + 1             # and _burst_rig's first
    assert spin_until(executor, lambda: sim.received >= taken, max_spins=5000, step=0.01)
    assert sim.received == taken and sim.lost == 0
    assert sim.core.u[0] == pytest.approx(0.001 * burst)       # the last one is held
    values = sim.status()[2]
    assert values['inputs_received'] == str(taken) and values['lost_inputs'] == '0'
    _close(executor, sim)
    helper.destroy_node()


def test_rider_input_answers_in_lockstep_and_its_pulse_arrives_on_time(ros_context, executor):
    import os

    from conftest import REPO
    from mp3_driver.ros.rider_input_node import RiderInputNode

    path = os.path.join(REPO, 'config', 'manoeuvres', 'wobble_impulse.yaml')   # 20 N m at 1 s
    ns = '/rider_lockstep'
    sim = _sim(ros_context, ns, model='simplified', real_time_factor=0.0,
               lockstep_inputs=['rider_input'])
    rider = RiderInputNode(context=ros_context, namespace=ns, parameter_overrides=_params(
        {'source': 'file', 'file': path, 'lockstep': True}))
    for n in (sim, rider):
        executor.add_node(n)
    torque = {}             # start of each period (s) -> steering torque held over it (N m)
    while sim.core.t < 1.3 - 1e-9 and not sim.core.stopped:
        steps = sim.core.steps
        executor.spin_once(timeout_sec=1.0)
        if sim.core.steps != steps:      # a step ran in this callback, with these inputs
            torque[round(sim.core.t - sim.period, 3)] = float(sim.core.u[0])
        assert not sim.paused, 'lockstep timed out'
    before = [v for t, v in torque.items() if t < 1.0]
    pulse = [v for t, v in torque.items() if 1.0 <= t < 1.1]
    assert len(torque) == 130 and max(abs(v) for v in before) == 0.0
    assert pulse[0] == pytest.approx(6.0)          # 600 N m/s rate limit over 10 ms
    assert max(pulse) == pytest.approx(20.0)       # the manoeuvre's amplitude, on time
    assert rider.core.start == 0.0                 # its clock started at the first state
    _close(executor, sim, rider)


def test_driver_takes_the_floating_base_from_odom_of_the_same_stamp(ros_context):
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import JointState

    sim = _sim(ros_context, model='simplified', compiled=False, start_paused=True)
    drv = _driver(ros_context, model='simplified', **CIRCLE)
    sim.core.set_input(0, 3.0)
    for _ in range(30):
        sim.core.advance()
    sim.core.state[2] = 0.7                   # any heading
    names, q, qd = sim.core.joints()
    stamp = sim.stamp()
    full = JointState(name=names, position=list(q), velocity=list(qd))
    full.header.stamp = stamp
    want = drv.builder.build(names, q, qd)
    keep = [i for i, n in enumerate(names) if n not in ('x', 'y', 'psi')]
    bare = JointState(name=[names[i] for i in keep], position=[float(q[i]) for i in keep],
                      velocity=[float(qd[i]) for i in keep])
    bare.header.stamp = stamp
    drv.on_joints(bare)
    assert drv.commands == 0                  # waits for the odometry of that stamp
    odom = sim.streams.odometry(stamp.sec, stamp.nanosec)      # as odom carries it
    assert isinstance(odom, Odometry)
    drv.on_odom(odom)
    assert drv.commands == 1
    pose, x, got_stamp = drv.state
    assert np.allclose(pose, want[0], atol=1e-12) and np.allclose(x, want[1], atol=1e-9)
    drv.on_odom(odom)                         # the same pair again: not answered twice
    assert drv.commands == 1
    drv.on_joints(full)                       # joint_states with the base: answered alone
    assert drv.commands == 2
    for n in (sim, drv):
        n.close()
        n.destroy_node()


def test_stamped_input_outside_lockstep_is_ignored(ros_context):
    from geometry_msgs.msg import WrenchStamped

    sim = _sim(ros_context, model='simplified', compiled=False, start_paused=True)
    before = sim.core.u.copy()
    msg = WrenchStamped()
    msg.header.frame_id = 'virtual_driver'
    msg.wrench.torque.z, msg.wrench.force.x = 7.0, 100.0
    sim.on_stamped(msg)              # free-running: the driver's Float64 topics count instead
    assert np.array_equal(sim.core.u, before)
    sim.close()
    sim.destroy_node()


def test_a_burst_that_overflows_the_queue_counts_what_it_lost(ros_context, executor):
    """Lost inputs are the gaps in the publisher's sequence numbers: taken + lost = sent."""
    from std_msgs.msg import Float64

    sim, helper, pub = _burst_rig(ros_context, executor)
    sent = 1                          # _burst_rig's first message
    for chunk in (800, 1200, 700):    # the 1000-deep queue overflows on the second chunk
        for _ in range(chunk):
            sent += 1
            pub.publish(Float64(data=0.001 * sent))
        for _ in range(50):           # the simulator takes a few while the source pauses
            executor.spin_once(timeout_sec=0.01)
    assert spin_until(executor, lambda: sim.core.u[0] == pytest.approx(0.001 * sent),
                      max_spins=5000, step=0.01)
    for _ in range(50):
        executor.spin_once(timeout_sec=0.01)
    assert sim.lost > 0 and sim.received + sim.lost == sent, (sim.received, sim.lost)
    values = sim.status()[2]
    assert values['lost_inputs'] == str(sim.lost)
    _close(executor, sim)
    helper.destroy_node()


def _lockstep_resets(ctx, executor, ns, resets=10, every=2.0):
    """Lockstep circle with a ~/reset every ``every`` s; return (torque per period, status)."""
    sim = _sim(ctx, ns, real_time_factor=0.0, lockstep_inputs=['virtual_driver'],
               initial_speed=CIRCLE['speed'])
    drv = _driver(ctx, ns, use_sim_time=True, **CIRCLE)
    for n in (sim, drv):
        executor.add_node(n)
    torques, done, steps = [], 0, sim.core.steps
    t_next = every
    while done <= resets and not sim.core.stopped and not sim.paused:
        executor.spin_once(timeout_sec=1.0)
        if sim.core.steps != steps:        # one publish period integrated
            steps = sim.core.steps
            torques.append((done, float(sim.core.u[0])))
        if sim.core.t >= t_next - 1e-9:
            if done < resets:
                sim.on_reset(None, type('Resp', (), {})())
            done += 1
            t_next = sim.core.t + every
    status = (sim.core.status, sim.core.reason, sim.paused)
    _close(executor, sim, drv)
    return torques, status


def test_ten_resets_in_lockstep_repeat_the_start_up_transient(ros_context, executor):
    """After each reset the start-up transient again, to 1e-6 N m; two runs bit-identical.

    Before the reset started a new stamp epoch, the driver paired the last joint_states
    before a reset with the first odometry after it (same stamp): each reset gave another
    transient (and a saturated torque on a live graph).
    """
    runs = [_lockstep_resets(ros_context, executor, ns) for ns in ('/reset_a', '/reset_b')]
    for torques, status in runs:
        assert status == ('running', '', False), status
        start = np.array([tq for k, tq in torques if k == 0])
        for k in range(1, 11):
            # the first period after a reset is the reset's own (its new stamp), then the
            # transient of the start follows period by period
            after = np.array([tq for j, tq in torques if j == k])[1:]
            n = min(len(after), len(start)) - 1
            assert n > 150, (k, n)
            assert start.min() - 1e-9 <= after.min() and after.max() <= start.max() + 1e-9, k
            gap = float(np.max(np.abs(after[:n] - start[:n])))
            assert gap <= 1e-6, (k, gap)
    assert runs[0][0] == runs[1][0]            # bit-identical torque sequences
