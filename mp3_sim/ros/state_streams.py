# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator's state streams, published at every publish period (100 Hz by default).

``/clock``, ``joint_states``, ``model_state``, ``odom`` and ``tyre/<wheel>`` (the interface is
in :mod:`mp3_sim.ros.simulator_node`), each a
:class:`mp3_sim.ros.serialized.SerializedTemplate` built at the first publish: the names,
frame ids and sizes are fixed for a model, so only the doubles and the stamp are written.
Nothing non-finite is published: a non-finite state sends nothing, non-finite joint values
send only ``/clock``, a wheel whose forces are not finite is skipped. The values (and the
indices they are read at) are computed once here rather than by name at every publish.
"""

from __future__ import annotations

import math
from typing import Any, Sequence, TYPE_CHECKING, TypedDict

from builtin_interfaces.msg import Time
import casadi as ca
from geometry_msgs.msg import WrenchStamped
import numpy as np
from nav_msgs.msg import Odometry
from rclpy.publisher import Publisher
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray, MultiArrayDimension

from mp3_sim.buffered import BufferedFunction
from mp3_sim.ros.serialized import SerializedTemplate

if TYPE_CHECKING:
    from mp3_sim.model import Model
    from mp3_sim.ros.visual import VisualPublisher
    from mp3_sim.stepper import Stepper

WRENCH_KEYS = ('fx', 'fy', 'fz', 'mx', 'my', 'mz')
ODOM_STATES = ('phi', 'u', 'v', 'phi_dot', 'r')


class StreamPublishers(TypedDict):
    """The publishers of the state streams, by stream (``tyres``: by wheel)."""

    clock: Publisher
    joint_states: Publisher
    model_state: Publisher
    odom: Publisher
    tyres: dict[str, Publisher]


def _quaternion(roll: float, yaw: float) -> tuple[float, float, float, float]:
    """Quaternion (x, y, z, w) of yaw about z then roll about the rolled x axis."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return sr * cy, sr * sy, cr * sy, cr * cy


class PublishedOutputs:
    """The model outputs the streams need, by one pruned function.

    ``q_full``, ``qd_full`` and the tyre forces and moments. The model's ``outputs``
    (:meth:`mp3_sim.model.Model.outputs`) also builds the mass matrix, the energies, strokes
    and slips: three quarters of its ~27k virtual-machine instructions for the full
    three-wheeler (6.8k are left), unused at 100 Hz. The same expressions, the unused ones
    left out, at the same arguments (``diss`` 1 as :meth:`mp3_sim.stepper.Stepper.outputs`)
    give the same numbers bit for bit (``test/test_serialized.py``). With the outputs
    compiled (``compiled_model``) the model's own function is used.
    """

    def __init__(self, model: Model, wheels: Sequence[str]) -> None:
        """Build the pruned function of ``model`` (an SX virtual-machine outputs function)."""
        self.model = model
        d = model.definition
        full = model.functions()['outputs']
        self.keys = ['q_full', 'qd_full'] + [f'{w}.{k}' for w in wheels for k in WRENCH_KEYS
                                             if f'{w}.{k}' in d.output_names]
        starts = dict(zip(d.output_names, np.cumsum([0, *d.output_sizes[:-1]]).tolist()))
        sizes = dict(zip(d.output_names, d.output_sizes))
        self._slices: dict[str, slice] = {}
        rows: list[int] = []
        at = 0
        for key in self.keys:
            self._slices[key] = slice(at, at + sizes[key])
            rows += range(starts[key], starts[key] + sizes[key])
            at += sizes[key]
        self._fn: BufferedFunction | None = None
        if full.is_a('SXFunction'):
            args = full.sx_in()
            stacked = full.call(args)[0]
            self._fn = BufferedFunction(ca.Function('published_outputs', args,
                                                    [stacked[rows]]))

    def __call__(self, core: Stepper) -> dict[str, Any]:
        """Return ``{key: value}`` at the stepper ``core``'s state and inputs."""
        if self._fn is None:
            return core.outputs()
        _pose, x, z = core.parts()
        model = self.model
        args = (x, z if model.nz else np.zeros(0), model.full_input(core.u), model.p, 1.0)
        res = self._fn.evaluate(*args)
        if res is None:        # an argument of another size: the ordinary call reports it
            res = [np.asarray(self._fn.function(*args))]
        vals = res[0].ravel()
        return {key: (vals[sl] if sl.stop - sl.start > 1 else vals[sl.start])
                for key, sl in self._slices.items()}


class StateStreams:
    """Publish the state streams of a :class:`mp3_sim.stepper.Stepper` (``core``).

    ``pubs``: the rclpy publishers by stream (``clock``, ``joint_states``, ``model_state``,
    ``odom``, and ``tyres`` a dict wheel -> publisher); ``visual`` the node's
    :class:`mp3_sim.ros.visual.VisualPublisher` (``/tf``, sent between joint_states and
    model_state as before).
    """

    def __init__(self, core: Stepper, pubs: StreamPublishers, visual: VisualPublisher) -> None:
        """Keep the publishers; the templates are built at the first :meth:`publish`."""
        self.core, self.pubs, self.visual = core, pubs, visual
        self._ix = [core.model.index(n) for n in ODOM_STATES]
        self.outputs = PublishedOutputs(core.model, list(pubs['tyres']))
        self._t: dict[str, SerializedTemplate] | None = None   # by stream
        self._tyres: dict[str, list[str]] = {}          # wheel -> its output keys

    def _templates(self, names: Sequence[str]) -> dict[str, SerializedTemplate]:
        """Build the templates (``names``: the joint names of joint_states)."""
        core = self.core
        clock = Clock()
        js = JointState(name=list(names))
        n = len(core.state)
        arr = Float64MultiArray()
        arr.layout.dim = [MultiArrayDimension(label=','.join(core.layout.names()), size=n,
                                              stride=n)]
        od = Odometry(child_frame_id='base_link')
        od.header.frame_id = 'odom'
        p, o, tw = od.pose.pose.position, od.pose.pose.orientation, od.twist.twist
        t = {'clock': SerializedTemplate(clock, [], [clock.clock]),
             'joint_states': SerializedTemplate(
                 js, [(js, 'position', len(names)), (js, 'velocity', len(names))],
                 [js.header.stamp]),
             'model_state': SerializedTemplate(arr, [(arr, 'data', n)]),
             'odom': SerializedTemplate(
                 od, [(p, 'x', None), (p, 'y', None)] + [(o, c, None) for c in 'xyzw']
                 + [(tw.linear, 'x', None), (tw.linear, 'y', None),
                    (tw.angular, 'x', None), (tw.angular, 'z', None)],
                 [od.header.stamp])}
        self._tyres = {}
        for w in self.pubs['tyres']:
            msg = WrenchStamped()
            msg.header.frame_id = f'{w}_contact'
            f, m = msg.wrench.force, msg.wrench.torque
            t[w] = SerializedTemplate(msg, [(f, c, None) for c in 'xyz']
                                      + [(m, c, None) for c in 'xyz'], [msg.header.stamp])
            self._tyres[w] = [f'{w}.{k}' for k in WRENCH_KEYS]
        self._t = t
        return t

    def _odom_values(self) -> tuple[float, ...]:
        """Odometry of the rear contact: x, y, quaternion (yaw, roll), u, v, roll and yaw rate."""
        pose, x, _z = self.core.parts()
        phi, u, v, phi_dot, r = (float(x[i]) for i in self._ix)
        return (float(pose[0]), float(pose[1]), *_quaternion(phi, float(pose[2])), u, v,
                phi_dot, r)

    def odometry(self, sec: int, nanosec: int) -> Odometry:
        """Return the nav_msgs/Odometry that ``odom`` would carry now (the bytes, decoded)."""
        t = self._t
        if t is None:
            t = self._templates(self.core.joints(self.core.outputs(), floating_base=False)[0])
        return deserialize_message(t['odom'].serialize(self._odom_values(), sec, nanosec),
                                   Odometry)

    def publish(self, sec: int, nanosec: int, stamp: Time) -> None:
        """Publish every stream at the current state, stamped ``sec``, ``nanosec``.

        ``stamp``: the same stamp as a builtin_interfaces/Time (for /tf's first publish).
        """
        core = self.core
        if not np.all(np.isfinite(core.state)):
            return
        out = self.outputs(core)
        names, q, qd = core.joints(out, floating_base=False)
        t = self._t if self._t is not None else self._templates(names)
        pubs = self.pubs
        pubs['clock'].publish(t['clock'].serialize((), sec, nanosec))
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(qd))):
            return
        pubs['joint_states'].publish(t['joint_states'].serialize(np.r_[q, qd], sec, nanosec))
        self.visual.publish(core.state, stamp, out['q_full'])
        pubs['model_state'].publish(t['model_state'].serialize(core.state))
        pubs['odom'].publish(t['odom'].serialize(self._odom_values(), sec, nanosec))
        for w, keys in self._tyres.items():
            vals = [float(out.get(k, 0.0)) for k in keys]
            if all(math.isfinite(v) for v in vals):
                pubs['tyres'][w].publish(t[w].serialize(vals, sec, nanosec))
