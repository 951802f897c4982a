# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""``replay`` node: publish the messages of an MCAP recording with their original timing.

Parameters (``config/ros/replay.yaml``):

- ``file`` (string): the MCAP recording;
- ``rate`` (double, > 0): speed factor (2.0 plays twice as fast);
- ``loop`` (bool): start again at the end; otherwise the node exits once everything is out;
- ``topics`` (string array): recorded topics to replay; empty means all ROS topics but the
  JSON result channels and those whose message type is not installed (tf2_msgs where only
  the PyPI wheels are; a warning names them);
- ``remap`` (string array of ``from:=to``): publish recorded topic ``from`` on ``to``. Standard
  ROS remapping (``-r from:=to``) applies on top, to the published names;
- ``publish_clock`` (bool): publish ``/clock`` (rosgraph_msgs/Clock) from the recorded log
  times, so that nodes with ``use_sim_time`` follow the ride;
- ``wait_for_subscribers`` (integer >= 0): hold the start until each publisher has that many
  subscribers (0: start at once), so that nothing is sent before the graph is connected;
- ``tick_period`` (double, s): how often the node looks for due messages before the start
  and, with ``publish_clock``, how often ``/clock`` is sent; while playing, the next tick is
  set for the moment the next message falls due (so a message goes out when due, within the
  machine's wake-up latency, not up to a tick late, and an idle gap costs no CPU);
- ``qos_depth`` (integer > 0): publisher history depth (reliable, volatile).

The recording is opened and its first message read before the clock starts, the objects
alive after start-up are frozen out of the garbage collector (``gc.freeze``), and each tick
is set for the next message's due time: on a quiet machine the spacing of the replayed
messages follows the recorded log times within a millisecond (``test/test_replay.py``
checks 5 ms at every gap of /clock).

Publishers get the recorded types (``pkg/msg/Type`` imported from the schema name) and send
the recorded CDR bytes unchanged. Timing runs on the steady clock, never on ``/clock``, which
this node may itself be publishing.
"""

import gc
import time
from typing import Any

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.publisher import Publisher
from rosgraph_msgs.msg import Clock as ClockMsg

from mp3_driver.replay import parse_remaps, Player
from mp3_sim.errors import InputError
from mp3_sim.ros.node_common import (DEFAULT_NAMESPACE, message_class, non_negative, Params,
                                     positive, run)


def _installed(type_name: str) -> bool:
    """Return True when the Python class of ``pkg/msg/Type`` can be imported."""
    try:
        message_class(type_name)
    except InputError:
        return False
    return True


class ReplayNode(Node):
    """Publish an MCAP recording; ``finished`` turns True at its end (unless looping)."""

    NODE_NAME = 'replay'

    def __init__(self, **kwargs: Any) -> None:
        """Create the node (``kwargs`` go to rclpy's Node: context, parameter_overrides...)."""
        kwargs.setdefault('namespace', DEFAULT_NAMESPACE)
        super().__init__(self.NODE_NAME, **kwargs)
        p = Params(self)
        path = p.get('file', '', str, description='MCAP recording to replay')
        rate = p.get('rate', 1.0, float, positive, '> 0', 'speed factor')
        loop = p.get('loop', False, bool, description='replay forever')
        topics = p.get('topics', [], 'str_list', description='recorded topics; empty = all')
        remap = parse_remaps(p.get('remap', [], 'str_list', description='from:=to pairs'))
        self.publish_clock = p.get('publish_clock', False, bool,
                                   description='publish /clock from the log times')
        self.wait_for = p.get('wait_for_subscribers', 0, int, non_negative, '>= 0')
        period = p.get('tick_period', 0.001, float, lambda x: 1e-4 <= x <= 1.0,
                       '1e-4 .. 1 s', 'send period (s)')
        depth = p.get('qos_depth', 1000, int, positive, '> 0')
        p.check_unknown()
        self.player = Player(path, topics, remap=remap, rate=rate, loop=loop)
        self._period_ns = int(round(period * 1e9))
        if not topics:       # all topics: leave out those whose type is not installed here
            missing = [t for t in self.player.topics
                       if not _installed(self.player.publications[remap.get(t, t)])]
            if missing:
                self.get_logger().warn(f'not replaying {missing}: their message types are '
                                       'not installed (select them to get an error)')
                self.player = Player(path, [t for t in self.player.topics if t not in missing],
                                     remap=remap, rate=rate, loop=loop)
        self.player.prepare()        # the file opened and read before the clock starts
        self.pubs: dict[str, Publisher] = {}
        for topic, type_name in sorted(self.player.publications.items()):
            self.pubs[topic] = self.create_publisher(message_class(type_name), topic, depth)
        self.clock_pub: Publisher | None = None
        if self.publish_clock:
            self._clock_msg = ClockMsg
            self.clock_pub = self.create_publisher(ClockMsg, '/clock', 10)
        self.finished = False
        self._finished_at: int | None = None     # steady time (ns) the player finished at
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self._timer = self.create_timer(period, self.tick, clock=self._steady)
        # Whatever is alive now (modules, the node, rclpy) lives to the end: frozen out of the
        # collector, a full collection during the ride walks only the few objects made since;
        # a full walk of everything took 3-10 ms, a late message the size of the tolerance.
        gc.collect()
        gc.freeze()
        self.get_logger().info(
            f'replaying {path} ({len(self.pubs)} topics, rate {rate:g}'
            f'{", looping" if loop else ""})')

    def ready(self) -> bool:
        """Return True when every publisher has ``wait_for_subscribers`` subscribers."""
        return all(pub.get_subscription_count() >= self.wait_for for pub in self.pubs.values())

    def tick(self, now_ns: int | None = None) -> int:
        """Send what is due at steady time ``now_ns`` (default: now); return how many."""
        if now_ns is None:
            now_ns = time.monotonic_ns()
        if self.player.finished:
            # Linger half a second after the last message so reliable delivery completes
            # before the process exits.
            if self._finished_at is None:      # nothing to send at all: finished at once
                self._finished_at = now_ns
            self.finished = now_ns >= self._finished_at + 500_000_000
            return 0
        if not self.player.started and not self.ready():
            return 0
        due = self.player.due(now_ns)
        if self.clock_pub is not None:
            msg = self._clock_msg()
            t = self.player.log_time(now_ns)
            if due:
                t = max(t, due[-1][1])
            msg.clock.sec, msg.clock.nanosec = divmod(t, 1_000_000_000)
            self.clock_pub.publish(msg)
        for topic, _log_time, data in due:
            self.pubs[topic].publish(data)
        if self.player.finished:
            self._finished_at = now_ns
            self.get_logger().info(f'replay finished: {self.player.published} messages')
        self._reschedule()
        return len(due)

    MAX_TICK_NS = 100_000_000     # a tick at least every 0.1 s (the end, a parameter change)

    def _reschedule(self) -> None:
        """Set the next tick for when the next message falls due (``tick_period`` with /clock)."""
        nxt = self.player.next_due_wall()
        if nxt is None:
            period = self._period_ns if not self.player.finished else self.MAX_TICK_NS
        else:
            period = min(max(nxt - time.monotonic_ns(), 1_000), self.MAX_TICK_NS)
            if self.clock_pub is not None:
                period = min(period, self._period_ns)
        if period != self._timer.timer_period_ns:
            self._timer.timer_period_ns = period
        self._timer.reset()

    def close(self) -> None:
        """Stop the timer (called before the node is destroyed)."""
        self.destroy_timer(self._timer)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``ros2 run mp3_stability replay``."""
    return run(ReplayNode, argv)


if __name__ == '__main__':
    raise SystemExit(main())
