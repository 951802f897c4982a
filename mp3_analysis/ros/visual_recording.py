# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The 3D channels of a live recording, from the simulator's ``model_state``.

:class:`ModelStateVisuals` subscribes to ``model_state`` (std_msgs/Float64MultiArray, the
augmented state with its names in ``layout.dim[0].label``) and writes, through
:class:`mp3_analysis.recording.visual.VisualRecorder`, ``/robot_description``, ``/tf_static``,
``/tf`` and ``/mp3/scene`` at most ``rate`` times a second of the node clock (log time = the
node clock, as for the recorded topics). A state whose names are not the model's is skipped
with a warning (the recording node's ``vehicle`` and ``model`` must be the simulator's).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from rclpy.node import Node
from std_msgs.msg import Float64MultiArray

from mp3_analysis.recording.visual import VisualRecorder
from mp3_sim.integrators import Layout
from mp3_sim.ros.node_common import STATE_QOS

if TYPE_CHECKING:
    from mp3_analysis.recording.mcap_log import McapLogger
    from mp3_sim.model import Model


class ModelStateVisuals:
    """Write the 3D channels of ``model`` into ``logger`` from a node's ``model_state``."""

    def __init__(self, node: Node, logger: McapLogger, model: Model,
                 rate: float = 50.0) -> None:
        """Subscribe on ``node``; ``rate`` in Hz of the node clock."""
        self.node, self.logger = node, logger
        self.recorder = VisualRecorder(logger, model)
        self.names = Layout(model).names()
        self.period_ns = int(1e9 / rate)
        self._next_ns: int | None = None
        self.written = 0
        self.subscription = node.create_subscription(Float64MultiArray, 'model_state',
                                                     self.on_state, STATE_QOS)

    def on_state(self, msg: Float64MultiArray) -> None:
        """Write the 3D channels of one state when their period has passed."""
        if self.logger.closed:
            return
        now = self.node.get_clock().now().nanoseconds
        if self._next_ns is not None and now < self._next_ns:
            return
        label = msg.layout.dim[0].label if msg.layout.dim else ''
        if label.split(',') != self.names:
            self.node.get_logger().warn('model_state does not match the recording model '
                                        '(vehicle, model): no 3D channels',
                                        throttle_duration_sec=5.0)
            return
        if self.recorder.write(np.array(msg.data, float), max(0, now)):
            self.written += 1
            self._next_ns = now + self.period_ns
