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

After the first publish (which also sends ``/tf_static``, the fixed links, once) ``/tf`` is
computed by one CasADi function of the state, :func:`moving_transforms_function` (the
model's body-pose expressions with its parameter values folded in, the relative poses and
their quaternions, the same algebra as :func:`mp3_sim.visual.body_transforms`), and sent
through a :class:`mp3_sim.ros.serialized.SerializedTemplate`: at 100 Hz the scipy rotations
and the ~17 nested rclpy messages were the largest share of the simulator's CPU.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import casadi as ca
from geometry_msgs.msg import TransformStamped
import numpy as np
from numpy.typing import ArrayLike, NDArray
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile
from rcl_interfaces.msg import ParameterDescriptor
from builtin_interfaces.msg import Time
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

from mp3_sim.integrators import Layout
from mp3_sim.ros.node_common import NO_PUBLISHER_EVENTS
from mp3_sim.ros.serialized import SerializedTemplate
from mp3_sim.urdf import vehicle_urdf
from mp3_sim.visual import body_transforms, fixed_bodies, ROOT, Transform

if TYPE_CHECKING:
    from mp3_sim.model import Model

LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)


def transform_message(tf: Transform, stamp: Time) -> TransformStamped:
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

    def __init__(self, node: Node, model: Model) -> None:
        """Publish the description of ``model`` on ``node`` (a :class:`rclpy.node.Node`)."""
        self.node, self.model = node, model
        self.urdf = vehicle_urdf(model)
        node.declare_parameter('robot_description', self.urdf, ParameterDescriptor(
            description='URDF of the simulated vehicle (generated)', read_only=True))
        self.description_pub = node.create_publisher(String, '/robot_description', LATCHED,
                                                     event_callbacks=NO_PUBLISHER_EVENTS)
        self.description_pub.publish(String(data=self.urdf))
        self._fixed = set(fixed_bodies(model))
        self._layout = Layout(model)
        self._tf_pub = node.create_publisher(TFMessage, '/tf', 100,
                                             event_callbacks=NO_PUBLISHER_EVENTS)
        self._static_pub = node.create_publisher(TFMessage, '/tf_static', LATCHED,
                                                 event_callbacks=NO_PUBLISHER_EVENTS)
        self._moving, self.children = moving_transforms_function(model)
        # /tf serialized, built at the first publish
        self._template: SerializedTemplate | None = None

    def publish(self, state: ArrayLike, stamp: Time,
                q_full: NDArray[np.float64] | None = None) -> None:
        """Publish ``/tf`` (and ``/tf_static`` the first time) at an augmented ``state``.

        ``q_full``: the model's ``q_full`` output there, when the caller has it.
        """
        if self._template is None:
            self._publish_first(state, stamp, q_full)
            return
        pose, x, z = self._layout.split(np.asarray(state, float))
        if q_full is None:
            q_full = self.model.outputs(x, z if self.model.nz else None, (0.0, 0.0))['q_full']
        values = np.asarray(self._moving(q_full, pose), float).ravel()
        self._tf_pub.publish(self._template.serialize(values, stamp.sec, stamp.nanosec))

    def _publish_first(self, state: ArrayLike, stamp: Time,
                       q_full: NDArray[np.float64] | None) -> None:
        """/tf_static (sent once: the fixed links) and /tf as messages; build the template."""
        moving: list[Transform] = []
        fixed: list[Transform] = []
        for tf in body_transforms(self.model, state, q_full):
            (fixed if tf.child in self._fixed else moving).append(tf)
        self._static_pub.publish(TFMessage(transforms=[transform_message(tf, stamp)
                                                       for tf in fixed]))
        self._tf_pub.publish(TFMessage(transforms=[transform_message(tf, stamp)
                                                   for tf in moving]))
        if [tf.child for tf in moving] != [ROOT, *self.children]:
            raise RuntimeError('/tf: the moving frames differ from the pose function\'s')
        msgs = [transform_message(tf, Time()) for tf in moving]    # a stamp object each
        slots = [(holder, name, None) for m in msgs
                 for holder, names in ((m.transform.translation, 'xyz'),
                                       (m.transform.rotation, 'xyzw'))
                 for name in names]
        self._template = SerializedTemplate(TFMessage(transforms=msgs), slots,
                                            [m.header.stamp for m in msgs])


def moving_transforms_function(model: Model) -> tuple[ca.Function, list[str]]:
    """Return (CasADi function, child frames) of the moving part of the frame tree.

    The function maps (``q_full`` (n,), the augmented state's pose part (npose,)) to the
    stacked (translation (3,) m, quaternion x, y, z, w (4,)) of ``odom -> main_body`` and then
    of ``main_body -> child`` for each child (the bodies not fixed to the main body, in the
    model's body order): :func:`mp3_sim.visual.body_transforms` with the model's parameter
    values folded in. Quaternions as scipy's ``Rotation.from_matrix`` picks them (the same
    branch rule and sign), the relative ones as its composition ``root^-1 * body``.
    """
    d = model.definition
    layout = Layout(model)
    q = ca.SX.sym('q_full', len(d.coords_full))
    pose = ca.SX.sym('pose', layout.npose)
    coords = [q[i] for i in range(q.numel())]
    for k, name in enumerate(layout.pose_names):
        coords[d.coords_full.index(name)] = pose[k]
    positions, rotations = d.body_poses(ca.vertcat(*coords), ca.DM(model.p))
    names = [b.name for b in d.bodies]
    quats = [_quaternion(rotations[:, 3 * i:3 * i + 3]) for i in range(len(names))]
    root = names.index(ROOT)
    inv = ca.vertcat(-quats[root][0], -quats[root][1], -quats[root][2], quats[root][3])
    to_root = _matrix(inv)
    fixed = set(fixed_bodies(model))
    out, children = [positions[:, root], quats[root]], []
    for i, name in enumerate(names):
        if i != root and name not in fixed:
            out += [ca.mtimes(to_root, positions[:, i] - positions[:, root]),
                    _compose(inv, quats[i])]
            children.append(name)
    return ca.Function('moving_transforms', [q, pose], [ca.vertcat(*out)]), children


def _quaternion(r: ca.SX) -> ca.SX:
    """Return the unit quaternion (x, y, z, w) of a rotation matrix ``r`` (3, 3).

    scipy's branch: on the largest of the diagonal and the trace, the first of equals.
    """
    tr = r[0, 0] + r[1, 1] + r[2, 2]
    d0, d1, d2 = r[0, 0], r[1, 1], r[2, 2]
    cases = [
        ca.vertcat(1 - tr + 2 * d0, r[1, 0] + r[0, 1], r[2, 0] + r[0, 2], r[2, 1] - r[1, 2]),
        ca.vertcat(r[1, 0] + r[0, 1], 1 - tr + 2 * d1, r[2, 1] + r[1, 2], r[0, 2] - r[2, 0]),
        ca.vertcat(r[2, 0] + r[0, 2], r[2, 1] + r[1, 2], 1 - tr + 2 * d2, r[1, 0] - r[0, 1]),
        ca.vertcat(r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1], 1 + tr)]
    quat = ca.if_else(
        ca.logic_and(ca.logic_and(d0 >= d1, d0 >= d2), d0 >= tr), cases[0],
        ca.if_else(ca.logic_and(d1 >= d2, d1 >= tr), cases[1],
                   ca.if_else(d2 >= tr, cases[2], cases[3])))
    return quat / ca.norm_2(quat)


def _compose(p: ca.SX, q: ca.SX) -> ca.SX:
    """Quaternion product p q (x, y, z, w): the rotation q, then p."""
    pv, qv = p[:3], q[:3]
    return ca.vertcat(p[3] * qv + q[3] * pv + ca.cross(pv, qv), p[3] * q[3] - ca.dot(pv, qv))


def _matrix(quat: ca.SX) -> ca.SX:
    """Rotation matrix of a unit quaternion (x, y, z, w)."""
    x, y, z, w = quat[0], quat[1], quat[2], quat[3]
    x2, y2, z2, w2 = x * x, y * y, z * z, w * w
    return ca.vertcat(
        ca.horzcat(x2 - y2 - z2 + w2, 2 * (x * y - z * w), 2 * (x * z + y * w)),
        ca.horzcat(2 * (x * y + z * w), -x2 + y2 - z2 + w2, 2 * (y * z - x * w)),
        ca.horzcat(2 * (x * z - y * w), 2 * (y * z + x * w), -x2 - y2 + z2 + w2))
