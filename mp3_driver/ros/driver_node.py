# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""``virtual_driver`` node: the paper's virtual rider (controller.VirtualDriver) over ROS 2.

Relative names, so the namespace (default ``/mp3``) applies. SI units, radians.

Subscribes to:

- ``joint_states`` (sensor_msgs/JointState, from the simulator): the generalized coordinates
  and rates by the paper's names. The model state is rebuilt from them: its coordinates (q)
  are positions; ``u``, ``v`` are the ground-frame rates of ``x``, ``y`` turned into the
  body frame with ``psi``; ``r`` is the rate of ``psi``; ``<name>_dot`` is the rate of
  ``<name>``. The pose is (x, y, psi). When joint_states does not carry the floating base
  (x, y, psi), it comes from ``odom`` (nav_msgs/Odometry: position, yaw, body-frame twist u,
  v, r) of the same stamp.
- ``model_state`` (std_msgs/Float64MultiArray, from the simulator; names comma-separated in
  ``layout.dim[0].label``): supplies the model states that are not generalized coordinates
  (the tyre slip states) by name; they are 0 until it arrives.
- ``driver/command`` (geometry_msgs/Twist): ``linear.x`` target speed (m/s), ``angular.z``
  target path curvature 1/R (1/m; 0 = straight, > 0 left).

- ``sim_status`` (diagnostic_msgs/DiagnosticArray, latched, from the simulator): while the
  simulator is paused or stopped the driver sends nothing and its integrators stay frozen;
  a change of the ``resets`` count clears them and re-anchors the path (no wind-up).

Publishes, for every ``joint_states`` message (``rate`` 0, the default) or every 1/``rate`` s
of the node clock, ``steering_torque`` (std_msgs/Float64, N m), ``drive_force``
(std_msgs/Float64, N) and ``input_stamped`` (geometry_msgs/WrenchStamped: torque.z, force.x;
``header.stamp`` the sim time of the state answered, ``header.frame_id`` this node's name),
which the simulator waits for in lockstep (``lockstep_inputs``). With ``rate`` 0 the
controller's time is the state's stamp, so its integrators follow sim time exactly.

The path is anchored at the vehicle's pose when the node takes its first state and again at
every change of radius and after a reset: a straight target follows the line ahead of the
vehicle, a turn the circle tangent to it there.

A target beyond the lean limit (v^2 / (g R) > tan(``max_lean``)) is clamped to the highest
feasible speed, with a warning.

Parameters (``config/ros/virtual_driver.yaml``): read-only ``vehicle``, ``overrides``,
``model`` (full | simplified: whose state names to rebuild), ``rate`` (Hz, 0 = answer every
state); live ``speed`` (m/s), ``radius`` (m, 0 = straight), ``acceleration`` (m/s^2,
speed-reference ramp; 0 = step), ``max_lean`` (rad).
"""

import math
from typing import Any, Sequence

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Twist, WrenchStamped
from nav_msgs.msg import Odometry
import numpy as np
from numpy.typing import NDArray
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray, Header

from mp3_driver.controller import lean_limited_speed, MAX_LEAN, VirtualDriver
from mp3_sim.model import Model, VARIANTS
from mp3_sim.ros.node_common import (DEFAULT_NAMESPACE, INPUT_QOS, LATCHED_QOS, one_of, Params,
                                     run, STATE_QOS)
from mp3_sim.vehicle_params import load_vehicle

#: A planar pose (x m, y m, psi rad).
Pose = tuple[float, float, float]
#: The floating base from odometry: (x, y, yaw, u, v, r) (m, rad, body-frame m/s, rad/s).
Base = tuple[float, float, float, float, float, float]


def _radius(curvature_or_zero_radius: float, is_curvature: bool) -> float:
    """Path radius (m, inf straight) from a curvature (1/m) or a radius (m, 0 straight)."""
    v = float(curvature_or_zero_radius)
    if v == 0 or not math.isfinite(v):
        return math.inf
    return 1.0 / v if is_curvature else v


class StateBuilder:
    """Rebuild the model state vector (order ``model.state_names``) from joint states."""

    def __init__(self, model: Model) -> None:
        """Bind to ``model`` (a :class:`mp3_sim.model.Model`)."""
        self.model = model
        self.names = list(model.state_names)
        self.extra: dict[str, float] = {}    # name -> value from model_state (slip states)

    def take_model_state(self, labels: Sequence[str], data: Sequence[float]) -> None:
        """Store the states that joint_states lacks, from a ``model_state`` message."""
        for n, v in zip(labels, data):
            if n in self.names:
                self.extra[n] = float(v)

    def build(self, names: Sequence[str], position: Sequence[float],
              velocity: Sequence[float],
              base: Base | None = None) -> tuple[Pose, NDArray[np.float64]]:
        """Return (pose (x, y, psi), model state x) from joint-state arrays.

        ``base`` = (x, y, psi, u, v, r) (m, rad, body-frame m/s, rad/s), from odometry, when
        the joint states do not carry the floating base.
        """
        pos = dict(zip(names, position))
        vel = dict(zip(names, velocity))
        if base is not None:
            pos.update(x=base[0], y=base[1], psi=base[2])
            body = {'u': base[3], 'v': base[4], 'r': base[5]}
        else:
            psi = float(pos.get('psi', 0.0))
            c, s = math.cos(psi), math.sin(psi)
            xd, yd = float(vel.get('x', 0.0)), float(vel.get('y', 0.0))
            body = {'u': xd * c + yd * s, 'v': -xd * s + yd * c,
                    'r': float(vel.get('psi', 0.0))}
        psi = float(pos.get('psi', 0.0))
        x = np.zeros(len(self.names))
        for i, n in enumerate(self.names):
            if n in body:
                x[i] = body[n]
            elif n in pos:
                x[i] = pos[n]
            elif n.endswith('_dot') and n[:-4] in vel:
                x[i] = vel[n[:-4]]
            else:
                x[i] = self.extra.get(n, 0.0)
        return (float(pos.get('x', 0.0)), float(pos.get('y', 0.0)), psi), x


def odom_base(msg: Odometry) -> Base:
    """(x, y, yaw, u, v, r) of a nav_msgs/Odometry (yaw of the yaw-then-roll quaternion)."""
    o = msg.pose.pose.orientation
    yaw = math.atan2(2.0 * (o.w * o.z + o.x * o.y), 1.0 - 2.0 * (o.y * o.y + o.z * o.z))
    tw = msg.twist.twist
    return (msg.pose.pose.position.x, msg.pose.pose.position.y, yaw, tw.linear.x,
            tw.linear.y, tw.angular.z)


def _stamp_ns(header: Header) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


def _in_frame(pose: Pose, anchor: Pose) -> Pose:
    """``pose`` (x, y, psi) expressed in the frame of ``anchor`` (x, y, psi)."""
    dx, dy = pose[0] - anchor[0], pose[1] - anchor[1]
    c, s = math.cos(anchor[2]), math.sin(anchor[2])
    return dx * c + dy * s, -dx * s + dy * c, pose[2] - anchor[2]


class DriverNode(Node):
    """The virtual driver over ROS; see the module docstring for the interface."""

    NODE_NAME = 'virtual_driver'

    def __init__(self, **kwargs: Any) -> None:
        """Create the node (``kwargs`` go to rclpy's Node: context, parameter_overrides...)."""
        kwargs.setdefault('namespace', DEFAULT_NAMESPACE)
        super().__init__(self.NODE_NAME, **kwargs)
        self.params = Params(self)
        cfg = self._read_parameters(self.params)
        self.params.check_unknown()
        model = Model(load_vehicle(cfg['vehicle'], cfg['overrides'] or None), cfg['model'],
                      compiled=False)
        self.builder = StateBuilder(model)
        self.max_lean = cfg['max_lean']
        self.driver = VirtualDriver(model)
        # (pose, x, stamp ns) of the latest joint_states
        self.state: tuple[Pose, NDArray[np.float64], int] | None = None
        self.anchor: Pose | None = None     # pose the path is anchored at
        self.driver.set_target(acceleration=cfg['acceleration'])
        self.set_target(cfg['speed'], _radius(cfg['radius'], False))
        # the simulator's run state (sim_status), None: unknown
        self.sim_state: str | None = None
        self.resets: str | None = None
        self.commands = 0
        self.last = (math.nan, math.nan)
        self._joints: JointState | None = None         # the latest joint_states
        self._odom: tuple[int, Base] | None = None     # (stamp, base) of the latest odom
        self.create_subscription(JointState, 'joint_states', self.on_joints, STATE_QOS)
        self.create_subscription(Odometry, 'odom', self.on_odom, STATE_QOS)
        self.create_subscription(Float64MultiArray, 'model_state', self.on_model_state,
                                 STATE_QOS)
        self.create_subscription(Twist, 'driver/command', self.on_command, INPUT_QOS)
        self.create_subscription(DiagnosticArray, 'sim_status', self.on_sim_status,
                                 LATCHED_QOS)
        self.torque_pub = self.create_publisher(Float64, 'steering_torque', INPUT_QOS)
        self.force_pub = self.create_publisher(Float64, 'drive_force', INPUT_QOS)
        self.stamped_pub = self.create_publisher(WrenchStamped, 'input_stamped', INPUT_QOS)
        self.rate = cfg['rate']
        self._timer = self.create_timer(1.0 / self.rate, self.tick) if self.rate else None
        self.params.on_change = self.apply_parameter
        self.get_logger().info(
            f'virtual driver: {cfg["vehicle"]} {model.name}, {self.driver.target_speed:g} m/s, '
            f'radius {cfg["radius"] or "straight"}, '
            f'{f"{self.rate:g} Hz" if self.rate else "answering every state"}')

    @staticmethod
    def _read_parameters(p: Params) -> dict[str, Any]:
        """Declare and check every parameter; return {name: value}."""
        return {
            'vehicle': p.get('vehicle', 'mp3', str, bool, 'a vehicle name or path'),
            'overrides': p.get('overrides', [], 'str_list'),
            'model': p.get('model', 'full', str, one_of(*VARIANTS),
                           ', '.join(VARIANTS)),
            'speed': p.get('speed', 10.0, float, lo=0.0, hi=100.0, accepted='0 .. 100 m/s',
                           live=True),
            'radius': p.get('radius', 0.0, float, lambda x: x == 0 or abs(x) >= 2.0,
                            '0 (straight) or |R| >= 2 m', live=True),
            'acceleration': p.get('acceleration', 0.0, float, lo=0.0, hi=100.0,
                                  accepted='0 (step) .. 100 m/s^2', live=True),
            'rate': p.get('rate', 0.0, float, lo=0.0, hi=2000.0,
                          accepted='0 (every state) .. 2000 Hz'),
            'max_lean': p.get('max_lean', MAX_LEAN, float, lo=0.05, hi=1.5,
                              accepted='0.05 .. 1.5 rad', live=True),
        }

    def apply_parameter(self, name: str, value: Any) -> None:
        """Apply an accepted change of a live parameter."""
        if name == 'speed':
            self.set_target(value, self.driver.radius)
        elif name == 'radius':
            self.set_target(self.driver.target_speed, _radius(value, False))
        elif name == 'acceleration':
            self.driver.set_target(acceleration=value)
        elif name == 'max_lean':
            self.max_lean = value
            self.set_target(self.driver.target_speed, self.driver.radius)

    def set_target(self, speed: float, radius: float) -> None:
        """Set the target, the speed clamped to the lean limit (with a warning); re-anchor."""
        limit = lean_limited_speed(radius, self.driver.g, self.max_lean)
        if speed > limit:
            self.get_logger().warn(
                f'target {speed:g} m/s on a {abs(radius):g} m radius needs '
                f'v^2/(gR) = {speed ** 2 / (self.driver.g * abs(radius)):.3g} > tan(max_lean '
                f'{self.max_lean:.3g} rad) = {math.tan(self.max_lean):.3g}: clamped to '
                f'{limit:.3g} m/s')
            speed = limit
        if radius != self.driver.radius and self.state is not None:
            self.anchor = self.state[0]
        self.driver.set_target(speed=speed, radius=radius)

    def on_joints(self, msg: JointState) -> None:
        """Take the simulator's joint states; with ``rate`` 0, answer them."""
        self._joints = msg
        self._take_state(_stamp_ns(msg.header), answer_again=True)

    def on_odom(self, msg: Odometry) -> None:
        """Take the floating base from odometry (used when joint_states lacks it)."""
        self._odom = (_stamp_ns(msg.header), odom_base(msg))
        if self._joints is not None and not {'x', 'y', 'psi'} <= set(self._joints.name):
            self._take_state(self._odom[0], answer_again=False)

    def _take_state(self, stamp: int, answer_again: bool) -> None:
        """Rebuild the state stamped ``stamp`` once its parts are in; answer it (``rate`` 0).

        The floating base comes from joint_states when it carries x, y, psi, else from the
        odometry of the same stamp (exact-time pairing, so lockstep stays deterministic).
        ``answer_again`` False skips a state already answered (a pair completed twice).
        """
        msg = self._joints
        if msg is None or _stamp_ns(msg.header) != stamp:
            return
        base = None
        if not {'x', 'y', 'psi'} <= set(msg.name):
            if self._odom is None or self._odom[0] != stamp:
                return
            base = self._odom[1]
        if not answer_again and self.state is not None and self.state[2] == stamp:
            return
        pose, x = self.builder.build(msg.name, msg.position, msg.velocity, base)
        if self.anchor is None:
            self.anchor = pose
        self.state = (pose, x, stamp)
        if not self.rate:
            self.answer(stamp * 1e-9)

    def on_model_state(self, msg: Float64MultiArray) -> None:
        """Take the slip states from the simulator's augmented state."""
        labels = msg.layout.dim[0].label.split(',') if msg.layout.dim else []
        self.builder.take_model_state(labels, msg.data)

    def on_sim_status(self, msg: DiagnosticArray) -> None:
        """Freeze while the simulator is paused or stopped; clear the loops after a reset."""
        if not msg.status:
            return
        st = msg.status[0]
        values = {kv.key: kv.value for kv in st.values}
        if self.resets is not None and values.get('resets') != self.resets:
            self.driver.reset()
            self.anchor = None
            self.get_logger().info('simulator reset: controller cleared, path re-anchored')
        self.resets = values.get('resets')
        if st.message != 'running':
            self.driver.hold()
        self.sim_state = st.message

    def on_command(self, msg: Twist) -> None:
        """Take a target: linear.x speed (m/s), angular.z curvature (1/m, 0 straight)."""
        speed, k = float(msg.linear.x), float(msg.angular.z)
        if not (math.isfinite(speed) and math.isfinite(k)) or speed < 0:
            self.get_logger().warn(f'ignored command: speed {speed}, curvature {k}')
            return
        radius = _radius(k, True)
        before = (self.driver.target_speed, self.driver.radius)
        self.set_target(speed, radius)
        if (self.driver.target_speed, self.driver.radius) != before:
            self.get_logger().info(f'target {self.driver.target_speed:g} m/s, '
                                   f'radius {radius:g} m')

    def tick(self) -> tuple[float, float] | None:
        """Timer (``rate`` > 0): answer the latest state at the node clock's time."""
        return self.answer(self.get_clock().now().nanoseconds * 1e-9)

    def answer(self, t: float) -> tuple[float, float] | None:
        """Publish the command for the latest state at controller time ``t`` (s); return it.

        Nothing is sent (and nothing integrates) before a state or while the simulator is
        paused or stopped.
        """
        if (self.state is None or self.anchor is None
                or self.sim_state in ('paused', 'stopped')):
            return None      # (no anchor: after a reset, until the next state re-anchors)
        pose, x, stamp = self.state
        tau, force = self.driver.command(t, _in_frame(pose, self.anchor), x)
        if math.isfinite(tau) and math.isfinite(force):
            self.torque_pub.publish(Float64(data=float(tau)))
            self.force_pub.publish(Float64(data=float(force)))
            msg = WrenchStamped()
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp, 1_000_000_000)
            msg.header.frame_id = self.get_name()
            msg.wrench.torque.z, msg.wrench.force.x = float(tau), float(force)
            self.stamped_pub.publish(msg)
            self.commands += 1
            self.last = (tau, force)
        return tau, force

    def close(self) -> None:
        """Stop the timer (called before the node is destroyed)."""
        if self._timer is not None:
            self.destroy_timer(self._timer)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``ros2 run mp3_stability virtual_driver``."""
    return run(DriverNode, argv)


if __name__ == '__main__':
    raise SystemExit(main())
