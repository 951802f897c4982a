# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The virtual driver node closes the loop on the simulator node (in process, on /clock)."""

import math

import numpy as np
import pytest

from conftest import spin_until

pytestmark = pytest.mark.ros


def _nodes(ctx, sim_params=None, drv_params=None):
    from rclpy.parameter import Parameter

    from mp3_driver.ros.driver_node import DriverNode
    from mp3_sim.ros.simulator_node import SimulatorNode

    sp = {'model': 'simplified', 'real_time_factor': 0.0, 'initial_speed': 10.0,
          'compiled': True}
    sp.update(sim_params or {})
    dp = {'model': 'simplified', 'speed': 10.0, 'use_sim_time': True}
    dp.update(drv_params or {})
    sim = SimulatorNode(context=ctx, parameter_overrides=[Parameter(k, value=v)
                                                          for k, v in sp.items()])
    drv = DriverNode(context=ctx, parameter_overrides=[Parameter(k, value=v)
                                                       for k, v in dp.items()])
    return sim, drv


def test_state_is_rebuilt_from_joint_states():
    from mp3_driver.ros.driver_node import StateBuilder
    from mp3_sim.model import Model
    from mp3_sim.stepper import straight_stepper as SimCore
    from mp3_sim.vehicle_params import load_vehicle

    model = Model(load_vehicle('mp3'), 'simplified', compiled=False)
    core = SimCore(model, 10.0, 1e-3, chunk=10)
    core.set_input(0, 3.0)
    for _ in range(30):
        core.advance()
    core.big[2] = 0.7          # any heading: u, v come back from the ground-frame rates
    names, q, qd = core.joints()
    b = StateBuilder(model)
    lay = core.layout
    b.take_model_state(lay.names(), core.big)
    pose, x = b.build(names, q, qd)
    assert np.allclose(x, core.parts()[1], atol=1e-12)
    assert np.allclose(pose, core.big[:3])
    # without model_state only the slip states are missing
    pose, x2 = StateBuilder(model).build(names, q, qd)
    slips = [i for i, n in enumerate(model.state_names) if 'slip' in n]
    keep = [i for i in range(model.nx) if i not in slips]
    assert np.allclose(x2[keep], x[keep], atol=1e-12) and not x2[slips].any()
    # the simulator's joint_states leave the floating base out: odometry of the same stamp
    # supplies it (pose x, y, psi and body-frame u, v, r)
    names, q, qd = core.joints(floating_base=False)
    assert not {'x', 'y', 'psi', 'r2'} & set(names)
    b = StateBuilder(model)
    b.take_model_state(lay.names(), core.big)
    state = dict(zip(model.state_names, core.parts()[1]))
    base = (*core.big[:3], state['u'], state['v'], state['r'])
    pose, x3 = b.build(names, q, qd, base)
    assert np.allclose(x3, core.parts()[1], atol=1e-12) and np.allclose(pose, core.big[:3])


def test_closed_loop_straight_stays_up_and_tracks_speed(ros_context, executor):
    from geometry_msgs.msg import Twist
    from rclpy.node import Node

    sim, drv = _nodes(ros_context)
    helper = Node('commander', namespace='/mp3', context=ros_context)
    cmd = helper.create_publisher(Twist, 'driver/command', 10)
    for n in (sim, drv, helper):
        executor.add_node(n)
    assert spin_until(executor, lambda: drv.commands > 10, max_spins=4000)
    assert spin_until(executor, lambda: cmd.get_subscription_count() > 0)
    msg = Twist()
    msg.linear.x = 13.0
    cmd.publish(msg)
    assert spin_until(executor, lambda: drv.driver.target_speed == 13.0)
    t0 = sim.core.t
    assert spin_until(executor, lambda: sim.core.t > t0 + 8.0 or sim.core.stopped,
                      max_spins=200000, step=0.0)
    assert sim.core.status == 'running', sim.core.reason
    assert abs(sim.core.value('phi')) < 0.02          # upright
    assert abs(sim.core.speed() - 13.0) < 0.1         # speed tracked
    assert abs(sim.core.big[1]) < 0.5                 # on the line y = 0
    assert drv.commands > 100 and all(math.isfinite(v) for v in drv.last)
    assert not any(sim.core.dropped.values())


@pytest.mark.parametrize('radius', [13.0, -13.0])
def test_closed_loop_on_a_circle_tracks_the_radius(ros_context, executor, radius):
    # The driver's circle starts at the vehicle's initial pose (origin, heading +x), so its
    # centre is (0, R): R > 0 turns left.
    sim, drv = _nodes(ros_context, sim_params={'initial_speed': 6.0},
                      drv_params={'speed': 6.0, 'radius': radius})
    for n in (sim, drv):
        executor.add_node(n)
    assert spin_until(executor, lambda: sim.core.t > 14.0 or sim.core.stopped,
                      max_spins=400000, step=0.0)
    assert sim.core.status == 'running', sim.core.reason
    x, y = sim.core.big[0], sim.core.big[1]
    dist = math.hypot(x, y - radius)
    assert abs(dist - abs(radius)) < 0.02 * abs(radius), dist
    assert abs(sim.core.speed() - 6.0) < 0.1
    # leaning into the turn: left turn leans left (negative roll), and vice versa
    assert sim.core.value('phi') * radius < 0
    assert np.sign(sim.core.value('r')) == np.sign(radius)
