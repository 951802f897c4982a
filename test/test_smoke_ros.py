# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Smoke tests of the ROS 2 wheels: publish/subscribe and a service, in-process."""

import math

import pytest

from conftest import spin_until

pytestmark = pytest.mark.ros


def test_joint_state_publish_subscribe(ros_context, executor):
    import rclpy
    from sensor_msgs.msg import JointState

    node = rclpy.create_node('smoke_pubsub', namespace='/mp3', context=ros_context)
    executor.add_node(node)
    received = []
    node.create_subscription(JointState, 'joint_states', received.append, 10)
    pub = node.create_publisher(JointState, 'joint_states', 10)
    msg = JointState(name=['phi', 'delta'], position=[0.1, -0.02], velocity=[0.0, 0.5])

    def publish_and_check():
        if not received:
            pub.publish(msg)
        return bool(received)

    assert spin_until(executor, publish_and_check)
    got = received[0]
    assert list(got.name) == ['phi', 'delta']
    assert got.position[0] == pytest.approx(0.1) and got.velocity[1] == pytest.approx(0.5)
    node.destroy_node()


def test_trigger_service_call(ros_context, executor):
    import rclpy
    from std_srvs.srv import Trigger

    node = rclpy.create_node('smoke_srv', context=ros_context)
    executor.add_node(node)

    def handle(request, response):
        response.success = True
        response.message = '{"pi": %r}' % math.pi
        return response

    node.create_service(Trigger, 'linearize', handle)
    client = node.create_client(Trigger, 'linearize')
    assert spin_until(executor, client.service_is_ready)
    future = client.call_async(Trigger.Request())
    assert spin_until(executor, future.done)
    assert future.result().success
    assert str(math.pi) in future.result().message
    node.destroy_node()
