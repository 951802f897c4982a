# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""``foxglove`` node: the live simulation in Foxglove, over a foxglove-sdk WebSocket server.

A bridge: it subscribes to a running simulator's ``model_state`` (std_msgs/Float64MultiArray,
the augmented state with its names in ``layout.dim[0].label``) and ``steering_torque``, and
serves on ``ws://host:port`` (default ``ws://127.0.0.1:8765``; open it in Foxglove with "Open
connection" -> Foxglove WebSocket):

- ``/tf`` (foxglove.FrameTransforms): ``odom -> main_body -> every body``, the model's own
  body poses (:func:`mp3_sim.visual.body_transforms` of the received state, with the
  simulator's vehicle file, overrides and variant: see "Configuration"; a state whose names do
  not match the model is not drawn);
- ``/scene`` (foxglove.SceneUpdate, once a second: the entities are frame-locked and never
  expire, so the repetition only serves clients that join later): an entity per body, the
  shapes of :func:`mp3_sim.visual.body_shapes` (wheels as cylinders, bodies as boxes of their
  inertia);
- the plots' topics (JSON ``{"data": value}``, the fields of std_msgs/Float64, so that the
  layout ``config/foxglove/mp3.json`` plots live data and a recorded MCAP alike):
  ``/mp3/plot/roll`` (rad), ``/mp3/plot/steer`` (rad), ``/mp3/plot/speed`` (m/s) and
  ``/mp3/steering_torque`` (N m, the simulator's input as received).

At most ``rate`` messages a second each (the latest state); a non-finite state is not sent.

Configuration: with no parameters the bridge takes ``vehicle``, ``overrides`` and ``model``
from the running simulator (its parameters, :class:`~mp3_analysis.ros.follow_simulator.
SimulatorFollower`, node ``simulator`` in the bridge's namespace), and fetches them again when
the simulator restarts (a new ``/robot_description``) or ``model_state`` stops fitting, so it
follows a restart with another model. Explicit parameters win: a given ``vehicle`` (with its
``overrides``) or ``model`` is kept whatever the simulator runs.

Parameters: ``vehicle`` ('' = the simulator's), ``overrides`` (with an explicit ``vehicle``),
``model`` ('' = the simulator's, full, simplified), ``simulator`` (the node followed),
``host``, ``port`` (0: any free port; the one chosen is logged and kept in ``self.port``),
``rate`` (Hz).
"""

import math
from typing import Any, Sequence, TypedDict

import foxglove
from foxglove.channels import FrameTransformsChannel, SceneUpdateChannel
from foxglove.messages import (Color, CubePrimitive, CylinderPrimitive, FrameTransform,
                               FrameTransforms, Pose, Quaternion, SceneEntity, SceneUpdate,
                               Timestamp, Vector3)
import numpy as np
from numpy.typing import NDArray
from rclpy.node import Node
from std_msgs.msg import Float64, Float64MultiArray

from mp3_analysis.recording.visual import PLOTS
from mp3_analysis.ros.follow_simulator import SimulatorFollower
from mp3_sim.integrators import Layout
from mp3_sim.model import Model, VARIANTS
from mp3_sim.net import wide_bind_warning
from mp3_sim.ros.node_common import (DEFAULT_NAMESPACE, INPUT_QOS, one_of, Params, positive,
                                     run, STATE_QOS)
from mp3_sim.vehicle_params import load_vehicle
from mp3_sim.visual import body_shapes, body_transforms, Shape

FLOAT64_SCHEMA = {'title': 'std_msgs/msg/Float64', 'type': 'object',
                  'properties': {'data': {'type': 'number'}}}
TORQUE_TOPIC = '/mp3/steering_torque'
BODY_COLOR = Color(r=0.55, g=0.6, b=0.7, a=0.85)
WHEEL_COLOR = Color(r=0.12, g=0.12, b=0.12, a=1.0)


class ExplicitConfig(TypedDict):
    """The bridge's own ``vehicle``, ``overrides`` and ``model`` ('' and []: the simulator's)."""

    vehicle: str
    overrides: list[str]
    model: str


def _timestamp(t: float) -> Timestamp:
    ns = int(round(t * 1e9))
    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


def _vector(v: Sequence[float] | NDArray[np.float64]) -> Vector3:
    return Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _quat(q: Sequence[float] | NDArray[np.float64]) -> Quaternion:
    return Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3]))


def scene_entities(shapes: Sequence[Shape], stamp: Timestamp) -> list[SceneEntity]:
    """Return one frame-locked :class:`SceneEntity` per :class:`mp3_sim.visual.Shape`."""
    out = []
    for shape in shapes:
        pose = Pose(position=_vector(shape.translation), orientation=_quat(shape.rotation))
        cylinders: list[CylinderPrimitive] | None = None
        cubes: list[CubePrimitive] | None = None
        if shape.kind == 'cylinder':
            cylinders = [CylinderPrimitive(pose=pose, size=_vector(shape.size),
                                           bottom_scale=1.0, top_scale=1.0,
                                           color=WHEEL_COLOR)]
        else:
            cubes = [CubePrimitive(pose=pose, size=_vector(shape.size), color=BODY_COLOR)]
        out.append(SceneEntity(timestamp=stamp, frame_id=shape.body, id=shape.body,
                               frame_locked=True, cylinders=cylinders, cubes=cubes))
    return out


class FoxgloveNode(Node):
    """Bridge from the simulator's topics to a Foxglove WebSocket server (module docstring)."""

    NODE_NAME = 'foxglove'

    def __init__(self, **kwargs: Any) -> None:
        """Create the node and start the server (``kwargs`` go to rclpy's Node)."""
        kwargs.setdefault('namespace', DEFAULT_NAMESPACE)
        super().__init__(self.NODE_NAME, **kwargs)
        p = Params(self)
        self.explicit: ExplicitConfig = {
            'vehicle': p.get('vehicle', '', str, accepted="'' (the simulator's), a vehicle name "
                             'or path'),
            'overrides': p.get('overrides', [], 'str_list'),
            'model': p.get('model', '', str, one_of('', *VARIANTS),
                           "'' (the simulator's), " + ', '.join(VARIANTS))}
        simulator = p.get('simulator', 'simulator', str, lambda s: bool(s), 'a node name')
        host = p.get('host', '127.0.0.1', str, lambda s: bool(s), 'an interface address')
        port = p.get('port', 8765, int, lambda x: 0 <= x <= 65535, '0 .. 65535')
        rate = p.get('rate', 30.0, float, positive, '> 0 Hz')
        p.check_unknown()
        self.model: Model | None = None
        self._names: list[str] | None = None
        self.follower: SimulatorFollower | None = None
        self.state: NDArray[np.float64] | None = None
        if self.explicit['vehicle'] and self.explicit['model']:
            self.configure(self.explicit['vehicle'], [], self.explicit['model'])
        else:
            self.follower = SimulatorFollower(self, simulator, self.configure)
        warning = wide_bind_warning('the foxglove bridge', host)
        if warning:
            self.get_logger().warn(warning)
        self.server = foxglove.start_server(name='mp3_stability', host=host, port=port)
        self.port = self.server.port
        self.tf_channel = FrameTransformsChannel('/tf')
        self.scene_channel = SceneUpdateChannel('/scene')
        self.plot_channels = {topic: foxglove.Channel(topic, schema=FLOAT64_SCHEMA)
                              for topic in list(PLOTS) + [TORQUE_TOPIC]}
        self.state = None
        self.torque, self.sent = 0.0, 0
        self._scene_every = max(1, int(round(rate)))     # ticks between scene updates
        self.create_subscription(Float64MultiArray, 'model_state', self.on_state, STATE_QOS)
        self.create_subscription(Float64, 'steering_torque', self.on_torque, INPUT_QOS)
        self._timer = self.create_timer(1.0 / rate, self.tick)
        self.get_logger().info(f'foxglove: ws://{host}:{self.port}, {rate:g} Hz, for '
                               + (self.model.name if self.model is not None else
                                  f"the model of '{simulator}' (when it runs)"))

    def configure(self, vehicle: str, overrides: list[str], variant: str) -> None:
        """Build the model drawn from the simulator's configuration (explicit parameters win).

        ``vehicle``, ``overrides`` and ``variant`` are the simulator's; the bridge's own
        ``vehicle`` (with its ``overrides``) and ``model`` replace them where given.
        """
        if self.explicit['vehicle']:
            vehicle, overrides = self.explicit['vehicle'], self.explicit['overrides']
        variant = self.explicit['model'] or variant
        self.model = Model(load_vehicle(vehicle, overrides or None), variant, compiled=False)
        self.layout = Layout(self.model)
        self._names = self.layout.names()
        self.shapes = body_shapes(self.model)
        self.state = None
        self.get_logger().info(f'foxglove: drawing {vehicle} {self.model.name}'
                               + (f' ({", ".join(overrides)})' if overrides else ''))

    def on_state(self, msg: Float64MultiArray) -> None:
        """Keep the latest augmented state (refused when its names are not the model's)."""
        label = msg.layout.dim[0].label if msg.layout.dim else ''
        if self._names is None:
            return                        # not configured yet (the simulator is asked)
        if label.split(',') != self._names or len(msg.data) != len(self._names):
            if self.follower is not None:
                self.follower.request()   # a restarted simulator with another model
                return
            self.get_logger().warn(
                'model_state does not match this model (set vehicle, overrides and model as '
                f'on the simulator); expected {len(self._names)} states',
                throttle_duration_sec=5.0)
            return
        self.state = np.array(msg.data, float)

    def on_torque(self, msg: Float64) -> None:
        """Keep the latest steering torque (N m)."""
        if math.isfinite(msg.data):
            self.torque = float(msg.data)

    def tick(self) -> None:
        """Send the transforms, the scene and the plot values of the latest state."""
        state, self.state = self.state, None
        names = self._names         # set with the model (configure)
        if (state is None or self.model is None or names is None
                or not np.all(np.isfinite(state))):
            return
        t = self.get_clock().now().nanoseconds * 1e-9
        stamp = _timestamp(t)
        frames = [FrameTransform(timestamp=stamp, parent_frame_id=tf.parent,
                                 child_frame_id=tf.child, translation=_vector(tf.translation),
                                 rotation=_quat(tf.rotation))
                  for tf in body_transforms(self.model, state)]
        self.tf_channel.log(FrameTransforms(transforms=frames))
        if self.sent % self._scene_every == 0:
            self.scene_channel.log(SceneUpdate(entities=scene_entities(self.shapes, stamp)))
        named = dict(zip(names, (float(v) for v in state)))
        for topic, value in PLOTS.items():
            self.plot_channels[topic].log({'data': value(named)})
        self.plot_channels[TORQUE_TOPIC].log({'data': self.torque})
        self.sent += 1

    def close(self) -> None:
        """Stop the timer, the channels and the server."""
        self.destroy_timer(self._timer)
        if self.follower is not None:
            self.follower.close()
        channels: list[FrameTransformsChannel | SceneUpdateChannel | foxglove.Channel] = [
            self.tf_channel, self.scene_channel, *self.plot_channels.values()]
        for channel in channels:
            channel.close()
        self.server.stop()


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``ros2 run mp3_stability foxglove``."""
    return run(FoxgloveNode, argv)


if __name__ == '__main__':
    raise SystemExit(main())
