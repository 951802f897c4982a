# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator's 3D outputs: ``/robot_description`` (URDF), ``/tf_static`` and ``/tf``.

:class:`VisualPublisher` is built by the simulator node with its model:

- ``/robot_description`` (std_msgs/String, transient local, depth 1: a late subscriber such
  as robot_state_publisher, RViz or Foxglove still gets it) and the read-only parameter
  ``robot_description``: the URDF of :func:`mp3_sim.urdf.vehicle_urdf`;
- ``/tf_static`` once (the links fixed to the main body; transient local) and ``/tf`` at every
  publish (``odom -> main_body -> bodies``, :func:`mp3_sim.visual.body_transforms`), as
  tf2_msgs/msg/TFMessage: the standard type (``make build`` builds it from its definition,
  ``third_party/tf2_msgs``, where no ROS install provides it), so every tf2 listener, RViz and
  Foxglove over ROS see the vehicle.
"""

from geometry_msgs.msg import TransformStamped
from rclpy.qos import DurabilityPolicy, QoSProfile
from rcl_interfaces.msg import ParameterDescriptor
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

from mp3_sim.urdf import vehicle_urdf
from mp3_sim.visual import body_transforms, fixed_bodies

LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)


def transform_message(tf, stamp):
    """Return the geometry_msgs/TransformStamped of a :class:`mp3_sim.visual.Transform`."""
    msg = TransformStamped()
    msg.header.stamp = stamp
    msg.header.frame_id, msg.child_frame_id = tf.parent, tf.child
    t, r = msg.transform.translation, msg.transform.rotation
    t.x, t.y, t.z = (float(v) for v in tf.translation)
    r.x, r.y, r.z, r.w = (float(v) for v in tf.rotation)
    return msg


class VisualPublisher:
    """The URDF, ``/tf_static`` and ``/tf`` of a simulator node (see the module docstring)."""

    def __init__(self, node, model):
        """Publish the description of ``model`` on ``node`` (a :class:`rclpy.node.Node`)."""
        self.node, self.model = node, model
        self.urdf = vehicle_urdf(model)
        node.declare_parameter('robot_description', self.urdf, ParameterDescriptor(
            description='URDF of the simulated vehicle (generated)', read_only=True))
        self.description_pub = node.create_publisher(String, '/robot_description', LATCHED)
        self.description_pub.publish(String(data=self.urdf))
        self._fixed = set(fixed_bodies(model))
        self._static_sent = False
        self._tf_pub = node.create_publisher(TFMessage, '/tf', 100)
        self._static_pub = node.create_publisher(TFMessage, '/tf_static', LATCHED)
        self._messages = {}               # child frame -> its TransformStamped, reused
        self._moving = TFMessage()

    def publish(self, state, stamp, q_full=None):
        """Publish ``/tf`` (and ``/tf_static`` the first time) at an augmented ``state``.

        ``q_full``: the model's ``q_full`` output there, when the caller has it.

        The TransformStamped messages are built once per child frame and then updated in
        place: building ~17 nested rclpy messages at 100 Hz was the largest share of the
        simulator's publishing time.
        """
        moving, fixed = [], []
        for tf in body_transforms(self.model, state, q_full):
            msg = self._messages.get(tf.child)
            if msg is None:
                msg = self._messages[tf.child] = transform_message(tf, stamp)
            else:
                _update(msg, tf, stamp)
            (fixed if tf.child in self._fixed else moving).append(msg)
        if not self._static_sent:
            self._static_pub.publish(TFMessage(transforms=fixed))
            self._static_sent = True
        self._moving.transforms = moving
        self._tf_pub.publish(self._moving)


def _update(msg, tf, stamp):
    """Set the stamp and the pose of ``tf`` on an existing TransformStamped ``msg``."""
    msg.header.stamp = stamp
    t, r = msg.transform.translation, msg.transform.rotation
    t.x, t.y, t.z = (float(v) for v in tf.translation)
    r.x, r.y, r.z, r.w = (float(v) for v in tf.rotation)
