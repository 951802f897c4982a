# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator node takes a rider lean torque on rider_lean_torque (issue 13)."""

import math

import pytest

from conftest import spin_until

pytestmark = pytest.mark.ros


def test_rider_lean_torque_topic(ros_context, executor):
    from rclpy.node import Node
    from rclpy.parameter import Parameter
    from std_msgs.msg import Float64

    from mp3_sim.ros.simulator_node import SimulatorNode

    params = {'vehicle': 'sport_2004', 'model': 'compliant', 'real_time_factor': 0.0,
              'initial_speed': 10.0, 'compiled': False, 'start_paused': True}
    sim = SimulatorNode(context=ros_context, namespace='/lean',
                        parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
    helper = Node('lean_helper', namespace='/lean', context=ros_context)
    lean = helper.create_publisher(Float64, 'rider_lean_torque', 10)
    for n in (sim, helper):
        executor.add_node(n)
    assert spin_until(executor, lambda: lean.get_subscription_count())
    assert sim.core.model.input_names[2] == 'rider_lean_torque'
    for bad in (math.nan, 501.0):
        lean.publish(Float64(data=bad))
    lean.publish(Float64(data=25.0))
    assert spin_until(executor, lambda: sim.core.u[2] == 25.0
                      and sim.core.dropped['rider_lean_torque'] == 2)
    sim.paused = False
    steps = sim.core.steps
    assert spin_until(executor, lambda: sim.core.steps >= steps + 50)
    x = sim.core.parts()[1]
    assert x[sim.core.model.index('rider_lean')] > 0.0      # the torque leans the rider right
