# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""``simulator`` node: the vehicle model integrated live (RK4), driven over ROS topics.

Relative names, so the namespace (default ``/mp3``) applies. SI units, radians. Every stamp is
the simulated time (from 0 at start), and ``/clock`` carries it: the simulator owns the
clock, so ``use_sim_time`` on the simulator itself is refused (exit code 2).

Publishes every publish period (``round(1 / (publish_rate dt))`` RK4 steps of ``dt``), with
sensor-data QoS (best effort, keep last 10; see ``node_common.STATE_QOS``):

- ``joint_states`` (sensor_msgs/JointState): every generalized coordinate but the floating
  base (``x``, ``y``, ``psi``, ``r2``: the pose is in ``odom``, ``model_state`` and ``/tf``)
  and its rate by the paper's names (as :func:`mp3_sim.stepper.joint_values`: dependent
  coordinates of the simplified model filled in);
- ``model_state`` (std_msgs/Float64MultiArray): the augmented state, names comma-separated in
  ``layout.dim[0].label`` (:meth:`mp3_sim.integrators.Layout.names`);
- ``odom`` (nav_msgs/Odometry, ``odom`` -> ``base_link`` at the rear contact P2);
- ``tyre/<wheel>`` (geometry_msgs/WrenchStamped, frame ``<wheel>_contact``): tyre forces (N)
  and moments (N m);
- ``/clock`` (rosgraph_msgs/Clock): the simulated time;
- ``/robot_description`` (std_msgs/String, transient local: the URDF of :mod:`mp3_sim.urdf`)
  once, and ``/tf`` (the model's body poses, :mod:`mp3_sim.ros.visual`) every publish period
  where tf2_msgs is installed;
- ``sim_status`` (diagnostic_msgs/DiagnosticArray, reliable, transient local, depth 1) at
  every change: ``status[0].message`` is running, paused or stopped; values ``sim_time_s``,
  ``reason``, ``resets`` (count of ``~/reset`` calls: a change means a reset);
- ``/diagnostics`` every ``diagnostics_period`` s and at every status change: status, reason,
  inputs, dropped (bad values), lost (gaps in the publishers' sequence numbers, see
  :mod:`mp3_sim.input_loss`, plus any the middleware reports) and stale inputs, overruns,
  target and achieved real-time factor (WARN when it falls below 0.9 of the target),
  lockstep waits.

Subscribes (reliable, keep last 1000) to ``steering_torque`` (std_msgs/Float64, N m),
``drive_force`` (std_msgs/Float64, N), for a vehicle with a rider lean joint
``rider_lean_torque`` (std_msgs/Float64, N m; limit 500 N m), and ``input_stamped``
(geometry_msgs/WrenchStamped: torque.z steering torque, force.x drive force,
``header.stamp`` the sim time of the state it answers, ``header.frame_id`` the name of the
source node; used only from the declared lockstep sources, in lockstep, and ignored
otherwise). NaN, inf and values beyond
``max_steering_torque``/``max_drive_force`` are dropped, counted and reported. Until the first
good message the inputs are the straight-running trim's; an input silent for more than
``input_timeout`` s of sim time decays to zero (time constant 0.1 s) and is reported stale.

Time modes:

- ``real_time_factor`` > 0: paced to the wall clock (``max_catch_up`` publish periods per tick
  at most; the rest is counted as overrun);
- ``real_time_factor`` 0 and ``lockstep_inputs`` empty: free-running, as fast as possible;
- ``lockstep_inputs`` naming source nodes: lockstep co-simulation. After publishing the state
  at sim time t the simulator waits until every declared source has sent an
  ``input_stamped`` message stamped t; the sum of their inputs is then held over the next
  publish period. At ``real_time_factor`` 0 the next period follows at once; paced, it also
  waits until it is due, so a slow source makes the run fall behind real time (reported)
  instead of running open loop. While waiting it re-sends the state every 0.1 s (wall), logs what
  it waits for after 1 s, and after ``lockstep_timeout`` s pauses with an error naming the source.

Paused or stopped, no timer runs (no CPU). Services: ``~/reset`` (std_srvs/Trigger: back to
the initial trim; the clock keeps running), ``~/pause`` (std_srvs/SetBool: true pauses),
``~/linearize`` (mp3_stability_interfaces/srv/Linearize: at the current state or at the steady
state of a speed and radius, eigenvalues with mode names, A and B on request; see
:meth:`SimulatorNode.on_linearize`).

Parameters (``config/ros/simulator.yaml``; table in ``docs/contracts.md``): read-only
``vehicle``, ``overrides``, ``model``, ``dt``, ``publish_rate``, ``initial_speed``,
``compiled`` (default true: the RK4 loop in C, from the cache; the first start compiles it),
``compiled_model``, ``start_paused``, ``lockstep_inputs``; live (``set_parameters`` applies
them) ``real_time_factor``, ``max_roll``, ``max_steer``, ``max_steering_torque``,
``max_drive_force``, ``diagnostics_period``, ``max_catch_up``, ``input_timeout``,
``lockstep_timeout``.

The run loop and its stop rules are those of :class:`mp3_sim.stepper.Stepper`. A run that
capsizes, passes the steering lock or diverges stops at the last good step: the status (level
ERROR, with reason and time) is published, integration halts, and ``~/reset`` starts again.
Nothing non-finite is ever integrated or published.
"""

import math
import time
from typing import Any, Callable, cast

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
import numpy as np
from rclpy.event_handler import QoSMessageLostInfo, SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.timer import Timer
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64, Float64MultiArray
from std_srvs.srv import SetBool, Trigger

from mp3_stability_interfaces.srv import Linearize

from mp3_sim import operating_point
from mp3_sim.model import Model
from mp3_sim.operating_point import OperatingPointAnalysis
from mp3_sim.run_control import Phase, RunControl
from mp3_sim.errors import InputError
from mp3_sim.input_loss import SequenceLossCounter
from mp3_sim.ros.node_common import (DEFAULT_NAMESPACE, INPUT_QOS, LATCHED_QOS,
                                     NO_PUBLISHER_EVENTS, Params, run, STATE_QOS)
from mp3_sim.ros.interfaces import modal_analysis_message
from mp3_sim.modes import name_roots
from mp3_sim.ros.simulator_diagnostics import diagnostic_array, status_array, vehicle_status
from mp3_sim.ros.simulator_params import read_parameters
from mp3_sim.ros.state_streams import StateStreams
from mp3_sim.ros.visual import VisualPublisher
from mp3_sim.stepper import INPUT_NAMES, straight_stepper
from mp3_sim.vehicle_params import load_vehicle


class SimulatorNode(Node):
    """Live simulation of one vehicle model; see the module docstring for the interface.

    The run modes (paced, free, lockstep; running, paused, stopped) are one ROS-free state
    machine, :class:`mp3_sim.run_control.RunControl` (``self.run``): the node creates the timers
    it asks for and forwards their callbacks and the stamped answers to it.
    """

    NODE_NAME = 'simulator'

    def __init__(self, **kwargs: Any) -> None:
        """Create the node (``kwargs`` go to rclpy's Node: context, parameter_overrides...)."""
        kwargs.setdefault('namespace', DEFAULT_NAMESPACE)
        super().__init__(self.NODE_NAME, **kwargs)
        if self.get_parameter('use_sim_time').value:
            raise InputError('refused: the simulator owns the clock (it publishes /clock); '
                             'set use_sim_time on the other nodes', where="parameter "
                             "'use_sim_time'")
        self.params = Params(self)
        cfg = read_parameters(self.params)
        self.params.check_unknown(also=('robot_description',))    # VisualPublisher's
        self.cfg = cfg
        if cfg['compiled']:
            self.get_logger().info('loading the compiled RK4 loop (a first start compiles it, '
                                   'which can take a minute; then it is cached)')
        model = Model(load_vehicle(cfg['vehicle'], cfg['overrides'] or None), cfg['model'],
                      compiled=cfg['compiled_model'])
        chunk = max(1, int(round(1.0 / (cfg['publish_rate'] * cfg['dt']))))
        self.core = straight_stepper(model, cfg['initial_speed'], cfg['dt'], chunk=chunk,
                                     compiled=cfg['compiled'], max_roll=cfg['max_roll'],
                                     max_steer=cfg['max_steer'], limits=cfg['limits'])
        self.period = chunk * cfg['dt']          # simulated time per publish (s)
        self.run = RunControl(self.core, period=self.period, rtf=cfg['real_time_factor'],
                              sources=cfg['lockstep_inputs'], max_catch_up=cfg['max_catch_up'],
                              input_timeout=cfg['input_timeout'],
                              lockstep_timeout=cfg['lockstep_timeout'],
                              paused=cfg['start_paused'])
        self.wheels = list(model.defn.tyre_labels)
        self.lost = 0                    # input messages lost (sequence gaps + rmw events)
        self.received = 0                # input messages taken (all three input topics)
        self.resets = 0
        # (wall, sim time) at the last diagnostics
        self._rtf_mark: tuple[float, float] | None = None
        self.achieved_rtf = math.nan
        # 'step'/'watchdog' -> the timer RunControl asked for
        self._run_timers: dict[str, Timer] = {}
        self._create_interfaces()
        self.visual = VisualPublisher(self, model)    # 3D: /robot_description, /tf
        self.streams = StateStreams(self.core, {
            'clock': self.clock_pub, 'joint_states': self.joint_pub,
            'model_state': self.state_pub, 'odom': self.odom_pub, 'tyres': self.tyre_pubs},
            self.visual)
        self._diag_timer = self.create_timer(cfg['diagnostics_period'],
                                             self.publish_diagnostics)
        self.get_logger().info(
            f'simulator: {cfg["vehicle"]} {model.name}, dt {cfg["dt"]} s, {chunk} steps per '
            f'publish, real-time factor {self.run.rtf:g}'
            f'{", lockstep on " + ", ".join(self.run.sources) if self.run.lockstep else ""}, '
            f'{"compiled" if cfg["compiled"] else "virtual machine"}, '
            f'trim at {cfg["initial_speed"]} m/s')
        self.params.on_change = self.apply_parameter
        self.publish()
        self.publish_status()
        self._schedule()

    @property
    def paused(self) -> bool:
        """True while paused (``~/pause``); setting it starts or stops the timers."""
        return self.run.paused

    @paused.setter
    def paused(self, value: bool) -> None:
        self.run.set_paused(value)
        self._schedule()
        self.publish_status()

    @property
    def run_timers(self) -> tuple[str, ...]:
        """Names of the run timers running now ('step', 'watchdog'): none when idle."""
        return tuple(sorted(self._run_timers))

    @property
    def rtf(self) -> float:
        """The target real-time factor (0 = as fast as possible)."""
        return self.run.rtf

    def waiting_for(self) -> list[str]:
        """Names of the lockstep sources whose answer to the current state is missing."""
        return self.run.waiting_for()

    def apply_parameter(self, name: str, value: Any) -> None:
        """Apply an accepted change of a live parameter."""
        core = self.core
        if name in ('max_roll', 'max_steer'):
            setattr(core, name, value)
        elif name == 'max_steering_torque':
            core.limits = (value, *core.limits[1:])
        elif name == 'max_drive_force':
            core.limits = (core.limits[0], value, *core.limits[2:])
        elif name == 'diagnostics_period':
            self.destroy_timer(self._diag_timer)
            self._diag_timer = self.create_timer(value, self.publish_diagnostics)
        else:
            self.cfg[name] = value
            if name == 'real_time_factor':
                self.run.set_rate(value)
                self._schedule()
            elif name in ('max_catch_up', 'input_timeout', 'lockstep_timeout'):
                setattr(self.run, name, value)
        self.get_logger().info(f'parameter {name} set to {value!r}')

    def _create_interfaces(self) -> None:
        """Create the subscriptions, publishers and services of the module docstring."""
        # The loss count only: rclpy's default incompatible-QoS/type warnings would add two
        # waitables per subscription to every spin's wait set; the publishing side warns with
        # its own defaults (see node_common.NO_PUBLISHER_EVENTS).
        lost = SubscriptionEventCallbacks(message_lost=self._on_lost,
                                          use_default_callbacks=False)
        topics: list[tuple[type[Any], str, Callable[[Any], None]]] = [
            (Float64, 'steering_torque', self.on_torque),
            (Float64, 'drive_force', self.on_force),
            (WrenchStamped, 'input_stamped', self.on_stamped)]
        if self.core.model.nu > 2:      # a rider lean joint: rider_lean_torque (N m)
            topics.append((Float64, 'rider_lean_torque', lambda msg: self._take(2, msg.data)))
        for cls, topic, cb in topics:
            # rclpy calls a callback of two parameters with the message info too; its
            # annotation names the one-parameter form only
            counted = cast(Callable[[Any], None], self._counted(topic, cb))
            self.create_subscription(cls, topic, counted, INPUT_QOS, event_callbacks=lost)
        quiet = NO_PUBLISHER_EVENTS
        self.joint_pub = self.create_publisher(JointState, 'joint_states', STATE_QOS,
                                               event_callbacks=quiet)
        self.state_pub = self.create_publisher(Float64MultiArray, 'model_state', STATE_QOS,
                                               event_callbacks=quiet)
        self.odom_pub = self.create_publisher(Odometry, 'odom', STATE_QOS, event_callbacks=quiet)
        self.tyre_pubs = {w: self.create_publisher(WrenchStamped, f'tyre/{w}', STATE_QOS,
                                                   event_callbacks=quiet) for w in self.wheels}
        self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10,
                                              event_callbacks=quiet)
        self.status_pub = self.create_publisher(DiagnosticArray, 'sim_status', LATCHED_QOS,
                                                event_callbacks=quiet)
        self.clock_pub = self.create_publisher(Clock, '/clock', 10, event_callbacks=quiet)
        self.create_service(Trigger, '~/reset', self.on_reset)
        self.create_service(SetBool, '~/pause', self.on_pause)
        self.create_service(Linearize, '~/linearize', self.on_linearize)

    # --- inputs ---------------------------------------------------------------------------
    def on_torque(self, msg: Float64) -> None:
        """Take a steering torque (N m)."""
        self._take(0, msg.data)

    def on_force(self, msg: Float64) -> None:
        """Take a drive force (N)."""
        self._take(1, msg.data)

    def _take(self, which: int, value: float) -> None:
        self.received += 1
        if not self.core.set_input(which, value):
            self.get_logger().warn(
                f'dropped {INPUT_NAMES[which]} {value!r} (non-finite '
                f'or beyond {self.core.limits[which]:g}); dropped so far {self.core.dropped}; '
                'keeping the last good input', throttle_duration_sec=1.0)

    def _counted(self, topic: str,
                 callback: Callable[[Any], None]) -> Callable[[Any, dict[str, Any]], None]:
        """Wrap an input callback: count the sequence-number gaps of ``topic`` as lost."""
        counter = SequenceLossCounter()
        name = self.resolve_topic_name(topic)

        def with_info(msg: Any, info: dict[str, Any]) -> None:
            self.lost += counter.add(info.get('publication_sequence_number'),
                                     lambda: self.count_publishers(name))
            callback(msg)
        return with_info

    def _on_lost(self, info: QoSMessageLostInfo) -> None:
        """Count input messages the middleware reports lost (queue overflow)."""
        self.lost += int(info.total_count_change)

    def on_stamped(self, msg: WrenchStamped) -> None:
        """Take a stamped input: a declared lockstep source's answer may release a period."""
        source = msg.header.frame_id.rsplit('/', 1)[-1]
        tau, force = msg.wrench.torque.z, msg.wrench.force.x
        if not self.run.lockstep or source not in self.run.sources:
            # Not a lockstep answer: the same source's Float64 topics carry the value, and
            # applying both would undo a rider_input that adds to the driver's output.
            return
        if not all(math.isfinite(v) and abs(v) <= lim
                   for v, lim in zip((tau, force), self.core.limits)):
            self._take(0, tau)      # counted and reported; the source is still waited for
            self._take(1, force)
            return
        self.received += 1
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        if self.run.answer(source, stamp, tau, force):
            self._after_steps()

    # --- time -----------------------------------------------------------------------------
    def _schedule(self) -> None:
        """Run the timers the run control asks for in its current phase and mode (or none)."""
        for timer in self._run_timers.values():
            self.destroy_timer(timer)
        self._run_timers = {}
        self._rtf_mark = None
        periods = self.run.timers()
        for name, callback in (('watchdog', self._on_watchdog), ('step', self._on_step)):
            period = periods[name]
            if period is not None:
                self._run_timers[name] = self.create_timer(period, callback)
        if self.run.lockstep and self.run.phase is Phase.RUNNING and self.run.try_step():
            self._after_steps()

    def _on_step(self) -> None:
        """Step timer: paced or free periods, or a due lockstep period."""
        done = self.run.try_step() if self.run.lockstep else self.run.tick()
        if done:
            self._after_steps()

    def tick(self) -> int:
        """Integrate what is due (paced or free-running); return the periods done."""
        done = self.run.tick()
        if done:
            self._after_steps()
        return done

    def _on_watchdog(self) -> None:
        """While lockstep waits: re-send the state, say what is missing, time out (pause)."""
        rep = self.run.watchdog()
        if rep.action == 'none':
            return
        if rep.action == 'timeout':
            self.get_logger().error(
                f'lockstep: no input stamped t = {rep.awaited_ns * 1e-9:.4f} s from '
                f'{", ".join(rep.missing)} within {self.run.lockstep_timeout:g} s; pausing '
                '(is it running and answering joint_states on input_stamped? ~/pause false '
                'waits again)')
            self._schedule()
            self.publish_status()
            self.publish_diagnostics()
            return
        if rep.action == 'report':
            self.get_logger().warn(f'lockstep: waiting {rep.waited_s:.1f} s for input stamped '
                                   f't = {rep.awaited_ns * 1e-9:.4f} s from '
                                   f'{", ".join(rep.missing)}', throttle_duration_sec=2.0)
        self.publish()       # a best-effort state may have been lost: send it again

    def _after_steps(self) -> None:
        """Publish the new state; on a stop, report it and go idle."""
        self.publish()
        if self.core.stopped:
            self.get_logger().error(f'simulation stopped: {self.core.status}: '
                                    f'{self.core.reason}')
            self.publish_status()
            self.publish_diagnostics()
            self._schedule()

    def _stamp_ns(self) -> int:
        return self.run.stamp_ns()

    def stamp(self) -> Time:
        """Header stamp: the simulated time."""
        ns = self._stamp_ns()
        return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)

    # --- outputs --------------------------------------------------------------------------
    def publish(self) -> None:
        """Publish /clock, joint_states, /tf, model_state, odom and the tyre forces (finite)."""
        ns = self._stamp_ns()
        sec, nanosec = ns // 1_000_000_000, ns % 1_000_000_000
        self.streams.publish(sec, nanosec, Time(sec=sec, nanosec=nanosec))

    # --- services -------------------------------------------------------------------------
    def on_reset(self, _req: Trigger.Request, resp: Trigger.Response) -> Trigger.Response:
        """Service ``~/reset``: back to the initial trim (the clock keeps running).

        The reset starts a new stamp epoch (:meth:`mp3_sim.stepper.Stepper.restart`): the
        first state after it is one publish period later, never at the stamp of the last
        state before it.
        """
        self.run.reset()
        self.resets += 1
        self.publish_status()     # first, so that the driver clears its loops before it answers
        self.publish()
        self._schedule()
        self.publish_diagnostics()
        resp.success, resp.message = True, f'reset to the trim at t = {self.core.t:.4f} s'
        return resp

    def on_pause(self, req: SetBool.Request, resp: SetBool.Response) -> SetBool.Response:
        """Service ``~/pause``: data true pauses, false resumes."""
        self.paused = bool(req.data)
        self.publish_diagnostics()
        resp.success = True
        resp.message = 'paused' if self.paused else 'running'
        if self.core.stopped:
            resp.message += f' (stopped: {self.core.reason}; call ~/reset)'
        return resp

    def on_linearize(self, req: Linearize.Request,
                     resp: Linearize.Response) -> Linearize.Response:
        """Service ``~/linearize`` (mp3_stability_interfaces/srv/Linearize).

        ``current_state``: the running state (refined to the steady state at its speed and
        yaw rate when near one); otherwise the steady state at ``speed`` (m/s) and ``radius``
        (m, 0 = straight). ``success`` false with the reason in ``message`` when the point
        cannot be analysed; a failed solve never stops the node.
        """
        try:
            res = self.linearize(req.current_state, req.speed, req.radius)
            fields = operating_point.modal_analysis_fields(
                res, vehicle=self.cfg['vehicle'], variant=self.cfg['model'],
                stamp_ns=self._stamp_ns() if req.current_state else 0)
        except (InputError, ValueError, RuntimeError, np.linalg.LinAlgError) as exc:
            resp.success, resp.message = False, str(exc)
            return resp
        resp.analysis = modal_analysis_message(fields)
        if req.with_matrices:
            if not (np.all(np.isfinite(res.a)) and np.all(np.isfinite(res.b))):
                resp.success, resp.message = False, 'A or B is not finite here'
                return resp
            resp.state_names, resp.input_names = list(res.state_names), list(res.input_names)
            resp.a = [float(v) for v in res.a.ravel()]
            resp.b = [float(v) for v in res.b.ravel()]
        resp.success, resp.message = True, f'{res.note} (simulator {self.core.status})'
        return resp

    def linearize(self, current_state: bool = True, speed: float = 0.0,
                  radius: float = 0.0) -> OperatingPointAnalysis:
        """Return the :class:`mp3_sim.operating_point.OperatingPointAnalysis` asked for.

        At the current state, or (``current_state`` false) at the steady state of ``speed``
        (m/s) and ``radius`` (m, 0 = straight) of the simulated model.
        """
        if current_state:
            return operating_point.at_current_state(self.core, name_roots)
        return operating_point.at_steady_state(
            self.core.model, float(speed), math.inf if radius == 0 else float(radius),
            name_roots)

    # --- status ---------------------------------------------------------------------------
    def run_state(self) -> str:
        """Return 'stopped' (capsized or diverged), 'paused' or 'running'."""
        return self.run.phase.value

    def publish_status(self) -> None:
        """Publish ``sim_status`` (latched): run state, sim time, reason, resets."""
        self.status_pub.publish(status_array(self.core, self.run.phase.value, self.resets,
                                             self.stamp()))

    def _measure_rtf(self) -> float:
        """Achieved real-time factor since the last call (NaN when not measurable)."""
        now = (time.monotonic(), self.core.t)
        mark, self._rtf_mark = self._rtf_mark, now
        if self.run.phase is not Phase.RUNNING or mark is None or now[0] - mark[0] < 0.05:
            return math.nan
        return (now[1] - mark[1]) / (now[0] - mark[0])

    def status(self) -> tuple[int, str, dict[str, str]]:
        """(level, message, values) of the vehicle status (values are strings)."""
        return vehicle_status(self.core, self.run, received=self.received, lost=self.lost,
                              achieved_rtf=self.achieved_rtf)

    def publish_diagnostics(self) -> DiagnosticStatus:
        """Publish the vehicle status on /diagnostics; return the DiagnosticStatus."""
        rtf = self._measure_rtf()
        if not math.isnan(rtf) or self.run.phase is not Phase.RUNNING:
            self.achieved_rtf = rtf
        arr = diagnostic_array(f'{self.get_fully_qualified_name()}: vehicle',
                               self.core.model.name, *self.status(), self.stamp())
        self.diag_pub.publish(arr)
        return arr.status[0]

    def close(self) -> None:
        """Stop the timers (called before the node is destroyed)."""
        for timer in [*self._run_timers.values(), self._diag_timer]:
            self.destroy_timer(timer)
        self._run_timers = {}


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``ros2 run mp3_stability simulator``."""
    return run(SimulatorNode, argv)


if __name__ == '__main__':
    raise SystemExit(main())
