# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The 3D channels of a recorded run, so that Foxglove (or RViz via ``ros2 bag play``) replays it.

:class:`VisualRecorder` writes, into a :class:`mp3_analysis.recording.mcap_log.McapLogger`, ROS 2
messages only (CDR, standard types Foxglove draws):

- ``/robot_description`` (std_msgs/String, once, transient-local QoS): the URDF
  (:func:`mp3_sim.urdf.vehicle_urdf`);
- ``/tf_static`` (tf2_msgs/TFMessage, once, transient local): the links fixed to the main body;
- ``/tf`` (tf2_msgs/TFMessage, every sample): ``odom -> main_body -> bodies``, the model's body
  poses (:func:`mp3_sim.visual.body_transforms`);
- ``/mp3/scene`` (visualization_msgs/MarkerArray, at the first sample and then every
  ``scene_period`` s): a frame-locked marker per body in its own frame (wheels as cylinders,
  bodies as boxes; :func:`mp3_sim.visual.body_shapes`);
- the plots' topics (std_msgs/Float64, every sample; :data:`PLOTS`): ``/mp3/plot/roll``
  (rad), ``/mp3/plot/steer`` (rad), ``/mp3/plot/speed`` (m/s), the same topics the ``foxglove``
  bridge serves live, so one layout (``config/foxglove/mp3.json``) shows both.
"""

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_sim.integrators import Layout
from mp3_sim.urdf import vehicle_urdf
from mp3_sim.visual import body_shapes, body_transforms, fixed_bodies
from mp3_sim.visual import Shape, Transform

if TYPE_CHECKING:
    from mp3_analysis.recording.mcap_log import McapLogger
    from mp3_sim.model import Model

# rosbag2's QoS text for a latched (transient local, keep last 1) publisher
LATCHED_QOS_YAML = (
    '- history: 1\n  depth: 1\n  reliability: 1\n  durability: 1\n'
    '  deadline:\n    sec: 9223372036\n    nsec: 854775807\n'
    '  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n'
    '  liveliness: 1\n'
    '  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n'
    '  avoid_ros_namespace_conventions: false\n'
)
TF_TYPE = 'tf2_msgs/msg/TFMessage'
MARKERS_TYPE = 'visualization_msgs/msg/MarkerArray'
CUBE, CYLINDER = 1, 3            # visualization_msgs/Marker types
# plot topic -> its value from the augmented state (names of Layout.names())
PLOTS = {
    '/mp3/plot/roll': lambda s: s['phi'],
    '/mp3/plot/steer': lambda s: s['delta'],
    '/mp3/plot/speed': lambda s: float(np.hypot(s['u'], s['v'])),
}
COLORS = {'box': {'r': 0.55, 'g': 0.6, 'b': 0.7, 'a': 0.85},
          'cylinder': {'r': 0.12, 'g': 0.12, 'b': 0.12, 'a': 1.0}}


def stamp(ns: int) -> dict[str, int]:
    """``builtin_interfaces/Time`` fields of a time in ns."""
    sec, nanosec = divmod(int(ns), 1_000_000_000)
    return {'sec': sec, 'nanosec': nanosec}


def _vector(v: Sequence[float] | NDArray[np.float64], keys: str = 'xyz') -> dict[str, float]:
    return {k: float(x) for k, x in zip(keys, v)}


def transform_fields(tf: Transform, ns: int) -> dict[str, Any]:
    """geometry_msgs/TransformStamped fields of a :class:`mp3_sim.visual.Transform`."""
    return {'header': {'stamp': stamp(ns), 'frame_id': tf.parent},
            'child_frame_id': tf.child,
            'transform': {'translation': _vector(tf.translation),
                          'rotation': _vector(tf.rotation, 'xyzw')}}


def marker_fields(shapes: Sequence[Shape], ns: int) -> dict[str, Any]:
    """visualization_msgs/MarkerArray fields: a frame-locked marker per shape."""
    markers = []
    for i, shape in enumerate(shapes):
        markers.append({
            'header': {'stamp': stamp(ns), 'frame_id': shape.body}, 'ns': shape.body, 'id': i,
            'type': CYLINDER if shape.kind == 'cylinder' else CUBE, 'action': 0,
            'pose': {'position': _vector(shape.translation),
                     'orientation': _vector(shape.rotation, 'xyzw')},
            'scale': _vector(shape.size), 'color': COLORS[shape.kind], 'frame_locked': True})
    return {'markers': markers}


class VisualRecorder:
    """Write the 3D channels of one model's run (see the module docstring)."""

    def __init__(self, log: 'McapLogger', model: 'Model', *, scene_period: float = 1.0) -> None:
        """Bind to ``log`` (an open McapLogger) and ``model``; ``scene_period`` in s."""
        self.log, self.model = log, model
        self.names = Layout(model).names()
        self.shapes = body_shapes(model)
        self.fixed = set(fixed_bodies(model))
        self.scene_period_ns = int(scene_period * 1e9)
        self._next_scene: int | None = None
        self.log.ros_channel('/robot_description', 'std_msgs/msg/String', LATCHED_QOS_YAML)
        self.log.ros_channel('/tf_static', TF_TYPE, LATCHED_QOS_YAML)

    def write(self, state: ArrayLike, log_time_ns: int) -> bool:
        """Write ``/tf`` (and the once-only and periodic channels) at an augmented ``state``."""
        if not np.all(np.isfinite(state)):
            return False
        frames = body_transforms(self.model, state)
        if self._next_scene is None:
            self.log.write_ros_fields('/robot_description', 'std_msgs/msg/String',
                                      {'data': vehicle_urdf(self.model)}, log_time_ns)
            self.log.write_ros_fields('/tf_static', TF_TYPE, {'transforms': [
                transform_fields(tf, log_time_ns) for tf in frames if tf.child in self.fixed]},
                log_time_ns)
            self._next_scene = log_time_ns
        self.log.write_ros_fields('/tf', TF_TYPE, {'transforms': [
            transform_fields(tf, log_time_ns) for tf in frames if tf.child not in self.fixed]},
            log_time_ns)
        if log_time_ns >= self._next_scene:
            self.log.write_ros_fields('/mp3/scene', MARKERS_TYPE,
                                      marker_fields(self.shapes, log_time_ns), log_time_ns)
            self._next_scene = log_time_ns + self.scene_period_ns
        named = dict(zip(self.names, (float(v) for v in np.ravel(state))))
        for topic, value in PLOTS.items():
            self.log.write_ros_fields(topic, 'std_msgs/msg/Float64', {'data': value(named)},
                                      log_time_ns)
        return True
