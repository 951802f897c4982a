# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Replay of an MCAP recording with its original timing (core of the ``replay`` node).

``Player`` reads the ROS channels of an MCAP file (message encoding ``cdr``; result
channels, std_msgs/String holding JSON with a ``json_schema`` in their channel metadata, are
replayed only when selected by name), keeps a topic selection, renames topics by
``from:=to`` pairs, and says which messages are due at a given wall time (ns):

- playback maps wall time to recorded log time: ``L(now) = t_first + (now - t_start) * rate``;
  a message is due once its log time is at most ``L(now)``. So with ``rate = 2`` the ride goes
  twice as fast, and late ticks catch up without reordering;
- messages go out in log-time order (ties keep file order), so a replay is deterministic;
- with ``loop``, each pass is shifted by the recording's span plus one mean message interval,
  so the recorded time (and the ``/clock`` built from it) keeps increasing across passes.

Data stays serialized (CDR bytes), so any message type replays without being decoded.
This module imports no rclpy.
"""

import os
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

from mcap.reader import make_reader

from mp3_sim.errors import InputError

# The channel-metadata key that marks a JSON result channel (written by
# mp3_analysis.recording.mcap_log).
RESULT_MARK = 'json_schema'


def parse_remaps(pairs: Sequence[str], where: str = 'parameter remap') -> dict[str, str]:
    """Return {from: to} from ``['from:=to', ...]``; refuse malformed pairs naming ``where``."""
    out = {}
    for pair in pairs or []:
        src, sep, dst = str(pair).partition(':=')
        src, dst = src.strip(), dst.strip()
        if not sep or not src or not dst or ':=' in dst:
            raise InputError(f'{pair!r} is not a from:=to pair', where=where)
        out[src] = dst
    return out


def _open_reader(path: str) -> Any:
    fh = open(path, 'rb')
    try:
        return fh, make_reader(fh)
    except Exception:
        fh.close()
        raise


class Player:
    """Schedule the messages of the MCAP file ``path`` for replay.

    ``topics`` selects recorded topics (empty: all ROS topics but the JSON result channels,
    which hold computed results rather than the ride); ``remap`` maps a recorded topic
    to the topic to publish on; ``rate`` is the speed factor (> 0); ``loop`` replays forever.
    """

    def __init__(self, path: str, topics: Sequence[str] = (), *,
                 remap: Mapping[str, str] | None = None, rate: float = 1.0,
                 loop: bool = False) -> None:
        """Open and index ``path``; raise ``InputError`` for a bad file or selection."""
        if not path:
            raise InputError('no recording given', where='parameter file')
        if not os.path.isfile(path):
            raise InputError(f'no such file {path!r}', where='parameter file')
        if not rate > 0:
            raise InputError(f'{rate!r} must be > 0', where='parameter rate')
        self.path, self.rate, self.loop = path, float(rate), bool(loop)
        self.remap = dict(remap or {})
        recorded = self._scan()
        wanted = list(topics or [])
        missing = [t for t in wanted if t not in recorded]
        if missing:
            raise InputError(f'{missing} not in {path} (recorded ROS topics: '
                             f'{sorted(recorded)})', where='parameter topics')
        self.topics = sorted(wanted or [t for t in recorded if t not in self.result_topics])
        unknown = [t for t in self.remap if t not in recorded]
        if unknown:
            raise InputError(f'remapped topics {unknown} not in {path}', where='parameter remap')
        # Output topic -> ROS type name ('pkg/msg/Type').
        self.publications: dict[str, str] = {}
        for topic in self.topics:
            out = self.remap.get(topic, topic)
            if self.publications.get(out, recorded[topic]) != recorded[topic]:
                raise InputError(f'{out!r} would carry two types', where='parameter remap')
            self.publications[out] = recorded[topic]
        self._start_wall: int | None = None
        self._offset = 0
        self._iter: Iterator[tuple[str, int, bytes]] | None = None
        #: the next message to publish: (output topic, shifted log time ns, CDR bytes)
        self._next: tuple[str, int, bytes] | None = None
        self.loops = 0
        self.published = 0
        self.finished = False

    def _scan(self) -> dict[str, str]:
        """Return {topic: type} of the cdr channels; set first/last log times and the count."""
        fh = None
        try:
            fh, reader = _open_reader(self.path)
            summary = reader.get_summary()
            if summary is None:
                # No summary (e.g. a killed writer): scan the whole file once.
                channels, first, last, count = {}, None, None, 0
                results = set()
                for schema, channel, msg in reader.iter_messages(log_time_order=False):
                    if channel.message_encoding != 'cdr' or schema is None:
                        continue
                    channels[channel.topic] = schema.name
                    if RESULT_MARK in channel.metadata:
                        results.add(channel.topic)
                    first = msg.log_time if first is None else min(first, msg.log_time)
                    last = msg.log_time if last is None else max(last, msg.log_time)
                    count += 1
                types = channels
            else:
                schemas = summary.schemas
                types = {c.topic: schemas[c.schema_id].name
                         for c in summary.channels.values()
                         if c.message_encoding == 'cdr' and c.schema_id in schemas}
                results = {c.topic for c in summary.channels.values() if RESULT_MARK in c.metadata}
                stats = summary.statistics
                first = stats.message_start_time if stats else None
                last = stats.message_end_time if stats else None
                count = stats.message_count if stats else 0
        except InputError:
            raise
        except Exception as exc:
            raise InputError(f'not a readable MCAP file: {exc}', where=self.path) from None
        finally:
            if fh is not None:
                fh.close()
        if not types:
            raise InputError('holds no ROS (cdr) messages', where=self.path)
        self.result_topics = results
        self.first_ns = int(first or 0)
        self.last_ns = int(last or 0)
        span = self.last_ns - self.first_ns
        self.loop_shift_ns = span + max(1, span // max(1, count - 1))
        return types

    # --- the schedule ---------------------------------------------------------------------
    def _messages(self) -> Iterator[tuple[str, int, bytes]]:
        fh, reader = _open_reader(self.path)
        try:
            for _schema, channel, msg in reader.iter_messages(topics=self.topics,
                                                              log_time_order=True):
                yield channel.topic, msg.log_time, msg.data
        finally:
            fh.close()

    def _advance(self) -> None:
        """Load the next message into ``self._next`` (starting the next pass when looping)."""
        while True:
            if self._iter is None:
                self._iter = self._messages()
            item = next(self._iter, None)
            if item is not None:
                topic, log_time, data = item
                self._next = (self.remap.get(topic, topic), log_time + self._offset, data)
                return
            self._iter = None
            if not self.loop:
                self._next = None
                self.finished = True
                return
            self.loops += 1
            self._offset += self.loop_shift_ns

    def prepare(self) -> None:
        """Open the recording and load its first message, before the clock starts.

        Opening the reader and reading the first chunk takes milliseconds; done after
        :meth:`start` anchored the wall time, it made the first message late and the first
        recorded gap short by as much.
        """
        if not self.started and self._next is None and not self.finished:
            self._advance()

    def start(self, now_ns: int) -> None:
        """Start playback at wall (monotonic) time ``now_ns`` (:meth:`prepare` first)."""
        self.prepare()
        self._start_wall = int(now_ns)

    @property
    def started(self) -> bool:
        """True once ``start`` has run."""
        return self._start_wall is not None

    def log_time(self, now_ns: int) -> int:
        """Return the recorded time (ns) that wall time ``now_ns`` maps to."""
        if self._start_wall is None:
            return self.first_ns
        return self.first_ns + int((int(now_ns) - self._start_wall) * self.rate)

    def due(self, now_ns: int, limit: int | None = None) -> list[tuple[str, int, bytes]]:
        """Return the [(topic, log_time_ns, cdr bytes)] due at wall time ``now_ns``, in order.

        ``limit`` caps how many are returned per call (the rest stay due for the next call).
        """
        if self._start_wall is None:
            self.start(now_ns)
        horizon = self.log_time(now_ns)
        out: list[tuple[str, int, bytes]] = []
        while self._next is not None and self._next[1] <= horizon:
            if limit is not None and len(out) >= limit:
                break
            out.append(self._next)
            self._advance()
        self.published += len(out)
        return out

    def next_due_wall(self) -> int | None:
        """Return the wall time (ns) at which the next message falls due, or None."""
        if self._next is None or self._start_wall is None:
            return None
        return self._start_wall + int((self._next[1] - self.first_ns) / self.rate)
