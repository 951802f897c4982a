# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""``analysis`` node: the paper's method on the live system, logged to one MCAP file.

For each speed of ``speeds`` (m/s) it commands the virtual driver (``driver/command``,
geometry_msgs/Twist: linear.x speed, angular.z curvature 1/R), waits for a steady state on
``joint_states`` and ``odom`` (over the last ``settle_window`` s: the speed within
``speed_tolerance`` m/s of the target and its spread below it, and the spread of every angular
rate (the yaw rate from ``odom``) but the wheel spins below ``rate_tolerance`` rad/s; at most
``settle_timeout`` s, then it goes on and marks the point ``steady: false``), calls the
simulator's ``simulator/linearize`` (mp3_stability_interfaces/srv/Linearize, current state)
and publishes and records the result.

Results: ``<namespace>/analysis/eigen`` (default ``/mp3/analysis/eigen``;
mp3_stability_interfaces/msg/ModalAnalysis, reliable, transient local, keep last 100): one per
speed, the simulator's analysis with ``target_speed`` and ``steady`` (the settle test) filled
in; a failed linearization gives ``steady`` false, the reason in ``note`` and no eigenvalues.

Everything goes to ``output`` (.mcap, :class:`mp3_analysis.recording.mcap_log.McapLogger`):
every topic under the node's namespace (default ``/mp3``, found on the graph every second),
``/clock`` and ``/diagnostics`` (:class:`~mp3_analysis.ros.mcap_ros.TopicRecorder`; log time =
the message's own stamp where its type starts with one, else the node clock at reception, i.e.
simulated time with ``use_sim_time``); the node's parameters as a ``ros__parameters`` YAML
attachment; the results as typed ModalAnalysis messages (ros2msg schema embedded, log time =
the stamp of the state analysed). The 3D channels ``/robot_description``, ``/tf_static``,
``/tf`` and ``/mp3/scene`` are computed from ``model_state`` with the model of ``vehicle`` and
``model`` (:class:`mp3_analysis.ros.visual_recording.ModelStateVisuals`, 50 Hz).

Parameters (``config/ros/analysis.yaml``): ``vehicle``, ``model`` (recorded as metadata),
``speeds`` (m/s), ``radius`` (m, 0 = straight), ``output``, ``exit_when_done``,
``settle_window`` (s), ``speed_tolerance`` (m/s), ``rate_tolerance`` (rad/s),
``settle_timeout`` (s), ``command_period`` (s: the target is re-sent this often).
"""

import collections
import math
from typing import Any, Sequence

from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from mp3_stability_interfaces.msg import ModalAnalysis
from mp3_stability_interfaces.srv import Linearize
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from rclpy.task import Future
from sensor_msgs.msg import JointState

from mp3_analysis.recording.mcap_log import McapLogger
from mp3_analysis.ros.mcap_ros import TopicRecorder
from mp3_analysis.ros.visual_recording import ModelStateVisuals
from mp3_sim.errors import InputError
from mp3_sim.model import Model, VARIANTS
from mp3_sim.ros.node_common import DEFAULT_NAMESPACE, one_of, Params, positive, run, STATE_QOS
from mp3_sim.vehicle_params import load_vehicle

#: The results topic: every result stays available to a late subscriber (a sweep is short).
RESULT_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                        durability=DurabilityPolicy.TRANSIENT_LOCAL)
RESULT_TYPE = 'mp3_stability_interfaces/msg/ModalAnalysis'


class SteadyDetector:
    """Residual test on joint states: speed and angular rates steady over a time window."""

    def __init__(self, window: float, speed_tol: float, rate_tol: float) -> None:
        """``window`` (s), ``speed_tol`` (m/s), ``rate_tol`` (rad/s)."""
        self.window, self.speed_tol, self.rate_tol = window, speed_tol, rate_tol
        # (t s, speed m/s, the angular rates rad/s)
        self.samples: collections.deque[tuple[float, float, tuple[float, ...]]] = \
            collections.deque()

    def clear(self) -> None:
        """Forget the samples (a new target)."""
        self.samples.clear()

    def add(self, t: float, names: Sequence[str], velocity: Sequence[float],
            speed: float | None = None) -> None:
        """Add a joint-state sample at time ``t`` (s).

        ``speed`` (m/s) is the base's, from ``odom``, when the joint states leave the floating
        base out (the simulator's do); otherwise it comes from the rates of ``x``, ``y``.
        """
        vel = dict(zip(names, velocity))
        if speed is None:
            speed = math.hypot(vel.get('x', 0.0), vel.get('y', 0.0))
        rates = tuple(v for n, v in sorted(vel.items())
                      if n not in ('x', 'y') and not n.startswith('chi'))
        if self.samples and t < self.samples[-1][0]:
            self.clear()                  # time went back: start again
        self.samples.append((t, speed, rates))
        while self.samples and self.samples[0][0] < t - 2 * self.window:
            self.samples.popleft()

    def steady(self, target: float) -> bool:
        """Return True when the last ``window`` s are steady at ``target`` speed (m/s)."""
        if not self.samples:
            return False
        t_end = self.samples[-1][0]
        win = [s for s in self.samples if s[0] >= t_end - self.window]
        if t_end - self.samples[0][0] < self.window or len(win) < 3:
            return False
        speeds = [s[1] for s in win]
        if max(abs(v - target) for v in speeds) > self.speed_tol:
            return False
        if max(speeds) - min(speeds) > self.speed_tol:
            return False
        for k in range(len(win[0][2])):
            col = [s[2][k] for s in win]
            if max(col) - min(col) > self.rate_tol:
                return False
        return True


class AnalysisNode(Node):
    """Speed sweep with live linearization; see the module docstring."""

    NODE_NAME = 'analysis'

    def __init__(self, **kwargs: Any) -> None:
        """Create the node (``kwargs`` go to rclpy's Node: context, parameter_overrides...)."""
        kwargs.setdefault('namespace', DEFAULT_NAMESPACE)
        super().__init__(self.NODE_NAME, **kwargs)
        p = Params(self)
        self.vehicle = p.get('vehicle', 'mp3', str, lambda s: bool(s), 'a vehicle name or path')
        self.variant = p.get('model', 'full', str, one_of(*VARIANTS),
                             ', '.join(VARIANTS))
        self.speeds = p.get('speeds', [10.0, 20.0], 'float_list',
                            lambda v: bool(v) and all(0 < s <= 100 for s in v),
                            'one or more speeds in 0 .. 100 m/s')
        self.radius = p.get('radius', 0.0, float, lambda x: x == 0 or abs(x) >= 2.0,
                            '0 (straight) or |R| >= 2 m')
        output = p.get('output', 'analysis.mcap', str, lambda s: s.endswith('.mcap'),
                       'a path ending in .mcap')
        self.exit_when_done = p.get('exit_when_done', True, bool)
        window = p.get('settle_window', 1.0, float, positive, '> 0 s')
        speed_tol = p.get('speed_tolerance', 0.05, float, positive, '> 0 m/s')
        rate_tol = p.get('rate_tolerance', 0.01, float, positive, '> 0 rad/s')
        self.timeout = p.get('settle_timeout', 60.0, float, positive, '> 0 s')
        period = p.get('command_period', 0.5, float, positive, '> 0 s')
        p.check_unknown()
        try:
            self.logger = McapLogger(output)
        except OSError as exc:
            raise InputError(f'cannot write {output}: {exc.strerror}',
                             where="parameter 'output'") from None
        names = self.list_parameters([], 0).names          # depth 0: every parameter
        self.logger.attach_parameters(self.get_fully_qualified_name(), {
            par.name: par.value for par in self.get_parameters(names)})
        self.logger.add_metadata('analysis', {'vehicle': self.vehicle, 'model': self.variant,
                                              'speeds': self.speeds, 'radius': self.radius})
        self.detector = SteadyDetector(window, speed_tol, rate_tol)
        self.results: list[ModalAnalysis] = []
        self.finished = False
        self.index = 0                # speed being analysed
        self.pending: Future | None = None     # linearize future
        self.t_start: float | None = None      # node-clock time the current target was set (s)
        ns = self.get_namespace().rstrip('/')
        self.eigen_topic = f'{ns}/analysis/eigen'
        self.recorders: dict[str, TopicRecorder] = {}
        self.cmd_pub = self.create_publisher(Twist, 'driver/command', 10)
        self.create_subscription(JointState, 'joint_states', self.on_joints, STATE_QOS)
        # (speed m/s, yaw rate rad/s) of the latest odom
        self.base: tuple[float, float] | None = None
        self.create_subscription(Odometry, 'odom', self.on_odom, STATE_QOS)
        self.result_pub = self.create_publisher(ModalAnalysis, 'analysis/eigen', RESULT_QOS)
        self.client = self.create_client(Linearize, 'simulator/linearize')
        self._discover_timer = self.create_timer(1.0, self.discover)
        self._cmd_timer = self.create_timer(period, self.send_command)
        self.discover()
        # 3D channels (/tf, /tf_static, /robot_description, /mp3/scene) from model_state
        self.visuals = ModelStateVisuals(self, self.logger, Model(
            load_vehicle(self.vehicle), self.variant, compiled=False))
        self.get_logger().info(f'analysis: {len(self.speeds)} speeds, radius '
                               f'{self.radius or "straight"}, into {output}')

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    # --- recording ------------------------------------------------------------------------
    def discover(self) -> None:
        """Record every topic under the namespace, /clock and /diagnostics (once each)."""
        if self.logger.closed:
            return
        ns = self.get_namespace().rstrip('/') + '/'
        for topic, types in self.get_topic_names_and_types():
            if topic in self.recorders or not types:
                continue
            if topic == self.eigen_topic:
                continue                  # written by on_linearized itself, typed
            if topic.startswith(ns) or topic in ('/clock', '/diagnostics'):
                self.recorders[topic] = TopicRecorder(self, self.logger, [],
                                                      types={topic: types[0]},
                                                      discovery_period=0)

    # --- sweep ------------------------------------------------------------------------------
    @property
    def target(self) -> float | None:
        """Current target speed (m/s), or None when done."""
        return self.speeds[self.index] if self.index < len(self.speeds) else None

    def send_command(self) -> None:
        """(Re-)send the current target to the virtual driver."""
        if self.target is None:
            return
        msg = Twist()
        msg.linear.x = float(self.target)
        msg.angular.z = 0.0 if self.radius == 0 else 1.0 / self.radius
        self.cmd_pub.publish(msg)

    def on_odom(self, msg: Odometry) -> None:
        """Keep the base's speed (m/s) and yaw rate (rad/s)."""
        twist = msg.twist.twist
        self.base = (math.hypot(twist.linear.x, twist.linear.y), twist.angular.z)

    def on_joints(self, msg: JointState) -> None:
        """Feed the steady-state test; linearize when steady (or after the timeout)."""
        if self.target is None or self.pending is not None:
            return
        now = self._now()
        if self.t_start is None:
            self.t_start = now
            self.detector.clear()
            self.send_command()
        names, velocity, speed = list(msg.name), list(msg.velocity), None
        if 'x' not in names:            # floating base left out: speed and yaw rate from odom
            if self.base is None:
                return
            speed = self.base[0]
            names.append('psi')
            velocity.append(self.base[1])
        self.detector.add(now, names, velocity, speed)
        steady = self.detector.steady(self.target)
        if steady or now - self.t_start > self.timeout:
            if not self.client.service_is_ready():
                return
            self.pending = self.client.call_async(Linearize.Request(current_state=True))
            self.pending.add_done_callback(lambda f, s=steady: self.on_linearized(f, s))

    def on_linearized(self, future: Future, steady: bool) -> None:
        """Publish and record one result, then move to the next speed."""
        resp = future.result()
        target = self.target
        assert target is not None, 'linearize is called for a target only (on_joints)'
        if resp is not None and resp.success:
            msg = resp.analysis
        else:
            reason = resp.message if resp is not None else 'no response'
            self.get_logger().error(f'linearize failed at {target} m/s: {reason}')
            msg = ModalAnalysis(vehicle=self.vehicle, model=self.variant,
                                radius=float(self.radius), note=f'linearize failed: {reason}')
            msg.header.stamp = self.get_clock().now().to_msg()
        msg.target_speed, msg.steady = float(target), bool(steady)
        self.result_pub.publish(msg)
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        self.logger.write_ros_raw(self.eigen_topic, RESULT_TYPE, serialize_message(msg),
                                  max(0, stamp_ns))
        self.results.append(msg)
        weave = [e for e in msg.eigenvalues if e.mode == 'weave' and e.im >= 0]
        self.get_logger().info(
            f'{target} m/s: {"steady" if steady else "NOT steady (timeout)"}, weave '
            + (f'{weave[0].re:.4f} {weave[0].im:+.4f}j' if weave else 'none'))
        self.index += 1
        self.t_start = None
        self.pending = None
        if self.target is None:
            self.logger.flush()
            self.get_logger().info(f'analysis done: {len(self.results)} points')
            if self.exit_when_done:
                self.finished = True
        else:
            self.send_command()

    def close(self) -> None:
        """Stop recording and close the MCAP file (called before the node is destroyed)."""
        for timer in (self._discover_timer, self._cmd_timer):
            self.destroy_timer(timer)
        for rec in self.recorders.values():
            rec.stop()
        self.logger.close()


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``ros2 run mp3_stability analysis``."""
    return run(AnalysisNode, argv)


if __name__ == '__main__':
    raise SystemExit(main())
