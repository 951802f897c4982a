# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""``rider_input`` node: HIL rider-input injection into the simulator.

Publishes ``steering_torque`` (std_msgs/Float64, N m) and ``drive_force`` (std_msgs/Float64, N)
at ``publish_rate`` Hz, relative names so the namespace (default ``/mp3``) applies, and a
diagnostic_msgs/DiagnosticArray on ``/diagnostics`` every ``diagnostics_period`` s.

Parameters (``config/ros/rider_input.yaml``; units N m, N, s, Hz):

- ``source``: ``topic`` (live handlebar sensor), ``file`` (manoeuvre YAML/CSV, see
  ``mp3_driver.manoeuvre``) or ``mcap`` (a recording);
- ``mode``: ``replace`` (publish the input alone) or ``add`` (subscribe to the virtual
  driver's ``driver_torque_topic``/``driver_force_topic`` and publish driver + input);
- ``input_type`` (source ``topic``): ``wrench`` (geometry_msgs/WrenchStamped on
  ``wrench_topic``: torque.z steering torque, force.x drive force) or ``float64``
  (std_msgs/Float64 on ``torque_topic`` and ``force_topic``);
- ``file``: manoeuvre or MCAP file; ``mcap_torque_topic``/``mcap_force_topic``: recorded
  topics (Float64 or WrenchStamped); ``loop``: repeat the manoeuvre; ``start_delay`` (s);
- ``max_steering_torque``, ``max_drive_force``: saturation (> 0);
- ``steering_torque_rate``, ``drive_force_rate``: rate limits (> 0, N m/s and N/s);
- ``timeout``: watchdog (s): a live source or the driver silent longer than this counts as
  zero;
- ``start_time`` (s of the node clock; -1, the default: when the simulator subscribes): a
  ``file`` or ``mcap`` source publishes nothing and its manoeuvre clock does not run until
  both ``steering_torque`` and ``drive_force`` have a subscriber (or the node clock reaches
  ``start_time``), so that a pulse at 1 s reaches the simulator at 1 s of its run;
- ``lockstep`` (bool): answer the simulator in lockstep (declare ``lockstep_inputs:=
  [rider_input]`` on it) instead of publishing on a timer: for each ``joint_states`` (mode
  ``replace``) or each stamped driver answer on ``driver_stamped_topic`` (mode ``add``; remap
  the driver's ``input_stamped`` there), publish the input for that sim time, also on
  ``input_stamped`` with the same stamp;
- ``publish_rate`` (Hz), ``diagnostics_period`` (s).

QoS: a live sensor is read best effort (sensor data, keep last 10: it matches reliable and
best-effort publishers); the driver's topics and the outputs are reliable, keep last 1000.

Time is the node clock, so ``use_sim_time`` makes shaping and the watchdog follow ``/clock``.
"""

import math
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import WrenchStamped
from rclpy.node import Node
from rclpy.publisher import Publisher
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64

from mp3_driver.manoeuvre import load, Manoeuvre
from mp3_driver.rider_input import mcap_manoeuvre, RiderInput
from mp3_sim.errors import InputError
from mp3_sim.ros.node_common import (DEFAULT_NAMESPACE, INPUT_QOS, one_of, Params, positive,
                                     run, STATE_QOS)

_NS = 1e-9


class RiderInputNode(Node):
    """Rider input from a live topic, a manoeuvre file or an MCAP recording."""

    NODE_NAME = 'rider_input'

    def __init__(self, **kwargs: Any) -> None:
        """Create the node (``kwargs`` go to rclpy's Node: context, parameter_overrides...)."""
        kwargs.setdefault('namespace', DEFAULT_NAMESPACE)
        super().__init__(self.NODE_NAME, **kwargs)
        p = Params(self)
        source = p.get('source', 'topic', str, one_of('topic', 'file', 'mcap'),
                       'topic, file, mcap')
        mode = p.get('mode', 'replace', str, one_of('replace', 'add'), 'replace, add')
        input_type = p.get('input_type', 'wrench', str, one_of('wrench', 'float64'),
                           'wrench, float64')
        wrench_topic = p.get('wrench_topic', 'handlebar/wrench')
        torque_topic = p.get('torque_topic', 'handlebar/steering_torque')
        force_topic = p.get('force_topic', 'handlebar/drive_force')
        drv_torque = p.get('driver_torque_topic', 'driver/steering_torque')
        drv_force = p.get('driver_force_topic', 'driver/drive_force')
        path = p.get('file', '')
        mcap_torque = p.get('mcap_torque_topic', '/mp3/steering_torque')
        mcap_force = p.get('mcap_force_topic', '/mp3/drive_force')
        loop = p.get('loop', False)
        start_delay = p.get('start_delay', 0.0, float, lambda x: x >= 0, '>= 0 s')
        lim = (p.get('max_steering_torque', 60.0, float, positive, '> 0 N m'),
               p.get('max_drive_force', 5000.0, float, positive, '> 0 N'))
        rates = (p.get('steering_torque_rate', 600.0, float, positive, '> 0 N m/s'),
                 p.get('drive_force_rate', 50000.0, float, positive, '> 0 N/s'))
        timeout = p.get('timeout', 0.2, float, positive, '> 0 s')
        rate_hz = p.get('publish_rate', 200.0, float, lambda x: 0 < x <= 10000, '0 .. 10000 Hz')
        diag = p.get('diagnostics_period', 1.0, float, positive, '> 0 s')
        lockstep = p.get('lockstep', False, bool,
                         description='answer each simulator state on input_stamped')
        drv_stamped = p.get('driver_stamped_topic', 'driver/input_stamped')
        self.start_time = p.get('start_time', -1.0, float,
                                lambda x: x == -1.0 or x >= 0.0,
                                '-1 (when the simulator subscribes) or >= 0 s')
        p.check_unknown()

        manoeuvre: Manoeuvre | None = None
        self.skipped = 0
        if source == 'file':
            if not path:
                raise InputError('source file needs a manoeuvre file', where="parameter 'file'")
            manoeuvre = load(path)
        elif source == 'mcap':
            manoeuvre, self.skipped = mcap_manoeuvre(path, mcap_torque, mcap_force)
        self.core = RiderInput(mode, limits=lim, rates=rates, timeout=timeout,
                               manoeuvre=manoeuvre, start_delay=start_delay, loop=loop)
        self.started = manoeuvre is None        # a live source runs at once

        if source == 'topic':
            self._create_live(input_type, wrench_topic, torque_topic, force_topic)
        if mode == 'add' and not lockstep:
            self.create_subscription(Float64, drv_torque, self.on_driver_torque, INPUT_QOS)
            self.create_subscription(Float64, drv_force, self.on_driver_force, INPUT_QOS)
        self.stamped_pub: Publisher | None = (self._create_lockstep(mode, drv_stamped)
                                              if lockstep else None)
        self.torque_pub = self.create_publisher(Float64, 'steering_torque', INPUT_QOS)
        self.force_pub = self.create_publisher(Float64, 'drive_force', INPUT_QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self._timer = None if lockstep else self.create_timer(1.0 / rate_hz, self.tick)
        self._diag_timer = self.create_timer(diag, self.publish_diagnostics)
        self._reported_drops = 0
        self.get_logger().info(f'rider input: source {source}, mode {mode}')

    def _create_live(self, input_type: str, wrench_topic: str, torque_topic: str,
                     force_topic: str) -> None:
        """Subscribe to the live sensor (best effort: it matches any publisher)."""
        if input_type == 'wrench':
            self.create_subscription(WrenchStamped, wrench_topic, self.on_wrench, STATE_QOS)
        else:
            self.create_subscription(Float64, torque_topic, self.on_torque, STATE_QOS)
            self.create_subscription(Float64, force_topic, self.on_force, STATE_QOS)

    def _create_lockstep(self, mode: str, driver_topic: str) -> Publisher:
        """Subscribe to what is answered in lockstep; return the ``input_stamped`` publisher."""
        if mode == 'add':
            self.create_subscription(WrenchStamped, driver_topic, self.on_driver_stamped,
                                     INPUT_QOS)
        else:
            self.create_subscription(JointState, 'joint_states', self.on_state, STATE_QOS)
        return self.create_publisher(WrenchStamped, 'input_stamped', INPUT_QOS)

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * _NS

    def _count(self, accepted: bool) -> None:
        if not accepted and self.core.dropped > self._reported_drops:
            self._reported_drops = self.core.dropped
            self.get_logger().warn(f'non-finite input dropped ({self.core.dropped} so far); '
                                   'keeping the last good value', throttle_duration_sec=1.0)

    # --- inputs ---------------------------------------------------------------------------
    def on_wrench(self, msg: WrenchStamped) -> None:
        """Take a live WrenchStamped: torque.z steering torque, force.x drive force."""
        w = msg.wrench
        self._count(self.core.set_live(w.torque.z, w.force.x, now=self._now()))

    def on_torque(self, msg: Float64) -> None:
        """Take a live steering torque (N m)."""
        self._count(self.core.set_live(torque=msg.data, now=self._now()))

    def on_force(self, msg: Float64) -> None:
        """Take a live drive force (N)."""
        self._count(self.core.set_live(force=msg.data, now=self._now()))

    def on_driver_torque(self, msg: Float64) -> None:
        """Take the virtual driver's steering torque (N m), mode ``add``."""
        self._count(self.core.set_driver(torque=msg.data, now=self._now()))

    def on_driver_force(self, msg: Float64) -> None:
        """Take the virtual driver's drive force (N), mode ``add``."""
        self._count(self.core.set_driver(force=msg.data, now=self._now()))

    def on_state(self, msg: JointState) -> None:
        """Lockstep, mode replace: answer the simulator's state at its stamp."""
        self.answer(msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec)

    def on_driver_stamped(self, msg: WrenchStamped) -> None:
        """Lockstep, mode add: add the input to the driver's answer, same stamp."""
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        w = msg.wrench
        self._count(self.core.set_driver(w.torque.z, w.force.x, now=stamp * _NS))
        self.answer(stamp)

    # --- outputs --------------------------------------------------------------------------
    def tick(self, now_ns: int | None = None) -> tuple[float, float] | None:
        """Publish the inputs for time ``now_ns`` (default: the node clock); return them.

        Returns None (nothing published) while a manoeuvre waits for its start.
        """
        now = self._now() if now_ns is None else now_ns * _NS
        if not self.started:
            if not self._ready(now):
                return None
            self.started = True
            self.get_logger().info(f'manoeuvre starts at t = {now:.3f} s')
        torque, force = self.core.output(now)
        if math.isfinite(torque) and math.isfinite(force):
            self.torque_pub.publish(Float64(data=torque))
            self.force_pub.publish(Float64(data=force))
        return torque, force

    def answer(self, stamp_ns: int) -> tuple[float, float] | None:
        """Publish the inputs for sim time ``stamp_ns`` on every output, stamped; return them."""
        out = self.tick(stamp_ns)
        if out is not None and all(math.isfinite(v) for v in out):
            msg = WrenchStamped()
            msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(stamp_ns, 1_000_000_000)
            msg.header.frame_id = self.get_name()
            msg.wrench.torque.z, msg.wrench.force.x = out
            if self.stamped_pub is None:
                raise RuntimeError('answer: the node is not in lockstep (no input_stamped)')
            self.stamped_pub.publish(msg)
        return out

    def _ready(self, now: float) -> bool:
        """Return True when a manoeuvre may start (``start_time`` reached, or a subscriber)."""
        if self.start_time >= 0:
            return now >= self.start_time
        return (self.torque_pub.get_subscription_count() > 0
                and self.force_pub.get_subscription_count() > 0)

    def publish_diagnostics(self) -> DiagnosticStatus:
        """Publish the counters as one DiagnosticStatus."""
        level, message, values = self.core.status()
        if self.skipped:
            values['recording_nonfinite_skipped'] = self.skipped
        status = DiagnosticStatus(
            level=DiagnosticStatus.WARN if level else DiagnosticStatus.OK,
            name=f'{self.get_fully_qualified_name()}: rider input',
            hardware_id='handlebar', message=message,
            values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])
        arr = DiagnosticArray(status=[status])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.diag_pub.publish(arr)
        return status

    def close(self) -> None:
        """Stop the timers (called before the node is destroyed)."""
        for timer in (self._timer, self._diag_timer):
            if timer is not None:
                self.destroy_timer(timer)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``ros2 run mp3_stability rider_input``."""
    return run(RiderInputNode, argv)


if __name__ == '__main__':
    raise SystemExit(main())
