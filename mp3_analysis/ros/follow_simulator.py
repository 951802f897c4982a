# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Follow the running simulator's vehicle, overrides and model (for the ``foxglove`` bridge).

:class:`SimulatorFollower` asks the simulator node for its parameters ``vehicle``,
``overrides`` and ``model`` (rclpy's public :class:`~rclpy.parameter_client.AsyncParameterClient`)
as soon as its parameter services are up, and again whenever it is told the configuration may
have changed: a new ``/robot_description`` (every simulator start publishes its URDF, latched)
or a ``model_state`` whose names do not fit (:meth:`SimulatorFollower.request`). Each new
configuration goes to ``on_config(vehicle, overrides, model)``.

A request that has no answer after :data:`ANSWER_TIMEOUT` is given up and asked again: the
simulator may have gone (a restart) with the request, or the answer may be lost (a service
seen in the graph before its reply path has matched the client: the request is served, the
reply never arrives, and the future would wait forever).
"""

from __future__ import annotations

import time
from typing import Callable

from rclpy.parameter import parameter_value_to_python
from rclpy.node import Node
from rclpy.parameter_client import AsyncParameterClient
from rclpy.task import Future
from std_msgs.msg import String

from mp3_sim.ros.node_common import LATCHED_QOS

#: s of wall time after which an unanswered parameter request is dropped and asked again
ANSWER_TIMEOUT = 2.0


class SimulatorFollower:
    """The simulator's (vehicle, overrides, model), fetched again when they may change."""

    def __init__(self, node: Node, simulator: str,
                 on_config: Callable[[str, list[str], str], None],
                 period: float = 0.5) -> None:
        """Watch the simulator node ``simulator`` (relative names: the node's namespace)."""
        self.node = node
        self.on_config = on_config
        self.client = AsyncParameterClient(node, simulator)
        # the last (vehicle, overrides, model) handed on
        self.config: tuple[str, list[str], str] | None = None
        self._wanted = True
        self._pending: Future | None = None
        self._sent_at = 0.0              # time.monotonic() of the pending request
        self._urdf: str | None = None
        node.create_subscription(String, '/robot_description', self._on_description,
                                 LATCHED_QOS)
        self._timer = node.create_timer(period, self.poll)

    def request(self) -> None:
        """Fetch the parameters again at the next poll (the model may have changed)."""
        self._wanted = True

    def poll(self) -> None:
        """Ask the simulator when a fetch is wanted and its parameter services are up."""
        if (self._pending is not None
                and time.monotonic() - self._sent_at > ANSWER_TIMEOUT):
            stale, self._pending = self._pending, None
            stale.cancel()               # its callback sees that it is no longer the pending one
            self._wanted = True
        if self._wanted and self._pending is None and self.client.services_are_ready():
            self._ask(['vehicle', 'model'], self._on_vehicle_and_model)

    def _ask(self, names: list[str], then: Callable[[Future], None]) -> None:
        self._pending = future = self.client.get_parameters(names)
        self._sent_at = time.monotonic()

        def answered(f: Future) -> None:
            if f is self._pending:       # not a request given up since
                then(f)
        future.add_done_callback(answered)

    def _on_vehicle_and_model(self, future: Future) -> None:
        resp = future.result()
        values = [parameter_value_to_python(v) for v in resp.values] if resp else []
        if len(values) != 2 or not all(values):
            self._pending = None         # not (yet) a simulator of ours: ask again
            return
        # apart: an empty string array is declared without a value, and a request naming it
        # gets no values at all (rclpy's parameter service)
        vehicle, model = str(values[0]), str(values[1])

        def then(f: Future) -> None:
            self._on_overrides(f, vehicle, model)
        self._ask(['overrides'], then)

    def _on_overrides(self, future: Future, vehicle: str, model: str) -> None:
        self._pending = None
        resp = future.result()
        values = [parameter_value_to_python(v) for v in resp.values] if resp else []
        overrides = [str(o) for o in (values[0] or []) if str(o)] if values else []
        self._wanted = False
        config = (vehicle, overrides, model)
        if config != self.config:
            self.config = config
            self.on_config(*config)

    def _on_description(self, msg: String) -> None:
        if msg.data != self._urdf:       # a (re)started simulator: maybe another model
            self._urdf = msg.data
            self._wanted = True

    def close(self) -> None:
        """Stop polling."""
        self.node.destroy_timer(self._timer)
