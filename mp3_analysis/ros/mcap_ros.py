# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""MCAP logging from a live ROS graph: rclpy message objects and raw topic recording.

:class:`RosMcapLogger` is :class:`mp3_analysis.recording.mcap_log.McapLogger` plus
``write_ros`` (an rclpy message, serialized by ``rclpy.serialization``); :class:`TopicRecorder`
records topics of a running graph without deserializing. Both need rclpy, so they live in the
outer layer.
"""

import functools
import struct
from typing import Iterable, Mapping

from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from rclpy.subscription import Subscription
from rclpy.timer import Timer

from mp3_analysis.recording.mcap_log import McapLogger, message_definition
from mp3_sim.ros.node_common import message_class


def ros_type_name(msg_or_class: object) -> str:
    """Return the ROS type name ``pkg/msg/Type`` of a generated message instance or class."""
    cls = msg_or_class if isinstance(msg_or_class, type) else type(msg_or_class)
    parts = cls.__module__.split('.')
    if len(parts) < 2 or parts[1] not in ('msg', 'srv', 'action'):
        raise TypeError(f'{cls.__module__}.{cls.__name__} is not a generated ROS message type')
    return f'{parts[0]}/{parts[1]}/{cls.__name__}'


#: A stamp further than this from the recorder's clock is on another clock (a node without
#: use_sim_time, or an unset stamp): the reception time is the log time then.
STAMP_WINDOW_NS = 10_000_000_000


@functools.lru_cache(maxsize=None)
def starts_with_stamp(type_name: str) -> bool:
    """Return True when the first field of ``pkg/msg/Type`` is a Header or a Time.

    Such a message's CDR bytes hold the stamp (int32 sec, uint32 nanosec) right after the
    4-byte encapsulation header, so it is read without deserializing.
    """
    for raw in message_definition(type_name).splitlines():
        line = raw.split('#', 1)[0].strip()
        if line:
            field_type = line.split()[0]
            return field_type in ('Header', 'std_msgs/Header', 'std_msgs/msg/Header',
                                  'builtin_interfaces/Time', 'builtin_interfaces/msg/Time')
    return False


def log_time_ns(type_name: str, data: bytes, now_ns: int) -> int:
    """Log time (ns) of CDR bytes ``data`` received at ``now_ns`` on the recorder's clock.

    The message's stamp where :func:`starts_with_stamp` and the stamp is within
    ``STAMP_WINDOW_NS`` of ``now_ns``; ``now_ns`` otherwise.
    """
    if len(data) >= 12 and starts_with_stamp(type_name):
        order = '<' if data[1] & 1 else '>'       # encapsulation: CDR_LE or CDR_BE
        sec, nanosec = struct.unpack_from(order + 'iI', data, 4)
        stamp = sec * 1_000_000_000 + nanosec
        if stamp > 0 and abs(stamp - now_ns) <= STAMP_WINDOW_NS:
            return stamp
    return now_ns


class RosMcapLogger(McapLogger):
    """A :class:`~mp3_analysis.recording.mcap_log.McapLogger` that also writes rclpy messages."""

    def write_ros(self, topic: str, msg: object, log_time_ns: int,
                  publish_time_ns: int | None = None) -> None:
        """Serialize the rclpy message ``msg`` (CDR) and write it on ``topic`` (time in ns)."""
        self.write_ros_raw(topic, ros_type_name(msg), serialize_message(msg), log_time_ns,
                           publish_time_ns)


class TopicRecorder:
    """Record topics of a live rclpy graph into an ``McapLogger``, without deserializing.

    ``TopicRecorder(node, logger, topics)`` subscribes with ``raw=True`` to each topic of
    ``topics`` (names, resolved against the node's namespace) as soon as the graph shows its
    type, and writes every message with its log time (ns) from :func:`log_time_ns`: the
    message's own stamp where its type starts with one (a Header or a Time: ``/clock``,
    joint_states, odom, ...) and that stamp is on the node's clock, else the node clock at
    reception. So a recorder that stalls (a batch of messages taken at once) keeps the
    original spacing of the stamped topics, and a replay keeps their timing. Topic types are
    looked up every ``discovery_period`` seconds, so topics may appear later. ``types`` may map
    a name to a ``pkg/msg/Type`` to subscribe at once.
    """

    def __init__(self, node: Node, logger: McapLogger, topics: Iterable[str],
                 types: Mapping[str, str] | None = None, qos_depth: int = 100,
                 discovery_period: float = 1.0) -> None:
        """Start recording; ``discovery_period`` in s (0 disables the graph polling)."""
        self.node = node
        self.logger = logger
        self.qos_depth = int(qos_depth)
        self.counts: dict[str, int] = {}
        self._subs: dict[str, Subscription] = {}
        self._wanted = [node.resolve_topic_name(t) for t in topics]
        self._types = {node.resolve_topic_name(k): v for k, v in (types or {}).items()}
        for topic, type_name in list(self._types.items()):
            self._subscribe(topic, type_name)
        self._timer: Timer | None = None
        if discovery_period and discovery_period > 0:
            self._timer = node.create_timer(float(discovery_period), self.discover)
        self.discover()

    def discover(self) -> int:
        """Subscribe to every wanted topic whose type the graph now knows; return how many."""
        known = dict(self.node.get_topic_names_and_types())
        for topic in self._wanted:
            if topic not in self._subs and known.get(topic):
                self._subscribe(topic, known[topic][0])
        return len(self._subs)

    def _subscribe(self, topic: str, type_name: str) -> None:
        if topic in self._subs:
            return
        cls = message_class(type_name)
        full = ros_type_name(cls)
        self.logger.ros_channel(topic, full)
        self.counts[topic] = 0

        def callback(data: bytes, topic: str = topic, full: str = full) -> None:
            if self.logger.closed:
                return
            now = self.node.get_clock().now().nanoseconds
            self.logger.write_ros_raw(topic, full, data, log_time_ns(full, data, now))
            self.counts[topic] += 1

        self._subs[topic] = self.node.create_subscription(cls, topic, callback,
                                                          self._qos(topic), raw=True)

    def _qos(self, topic: str) -> QoSProfile:
        """Return keep-last ``qos_depth``: reliable when every publisher is, else best effort.

        Best effort matches reliable and best-effort publishers alike, so a topic whose
        publishers are not known yet (or mixed) is still recorded; transient local when every
        publisher is (a latched status is then recorded too).
        """
        pubs = self.node.get_publishers_info_by_topic(topic)
        best_effort = not pubs or any(
            info.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for info in pubs)
        latched = bool(pubs) and all(
            info.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for info in pubs)
        return QoSProfile(depth=self.qos_depth, reliability=ReliabilityPolicy.BEST_EFFORT
                          if best_effort else ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL if latched
                          else DurabilityPolicy.VOLATILE)

    @property
    def topics(self) -> list[str]:
        """The topics subscribed so far."""
        return sorted(self._subs)

    def stop(self) -> None:
        """Destroy the subscriptions and the discovery timer (the logger stays open)."""
        for sub in self._subs.values():
            self.node.destroy_subscription(sub)
        self._subs.clear()
        if self._timer is not None:
            self.node.destroy_timer(self._timer)
            self._timer = None
