# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Counting lost input messages from their publishers' sequence numbers (no ROS).

Every ROS 2 publisher numbers its messages 1, 2, 3, ... (the ``publication_sequence_number``
of a subscription's message info). A queue that overflows during a burst drops messages, and
the ones that arrive then skip numbers: each gap is that many lost messages. The middleware's
own "message lost" event stays silent for a reliable keep-last reader whose history replaces
samples, so the simulator counts the gaps instead.

rclpy's message info carries no publisher identity, so the messages of several publishers on
one topic are told apart by continuity: a number goes to the publisher stream whose last number
is the largest one below it (a new stream when there is none, or when the number does not
follow on and fewer streams are known than the topic has publishers). The first number
received from a publisher is its start: messages it sent before the subscription matched were
not meant for this node and are not counted, so losses before the first received message of
a publisher are not seen.
"""

from __future__ import annotations

import bisect
from typing import Callable, Union


class SequenceLossCounter:
    """Lost messages of one topic, from the publication sequence numbers that arrive.

    >>> c = SequenceLossCounter()
    >>> [c.add(n) for n in (1, 2, 5, 6, 1, 3)]    # two publishers; 3, 4 of the first lost
    [0, 0, 2, 0, 0, 1]
    >>> c.lost
    3
    """

    def __init__(self) -> None:
        """Start with no publisher seen."""
        self._last: list[int] = []   # the last number of each stream, sorted
        self.lost = 0

    def add(self, number: int | None,
            publishers: Union[int, Callable[[], int]] = 1) -> int:
        """Take one message's sequence number; return how many it shows lost (0 or more).

        ``publishers``: how many publishers the topic has now (the graph's count), or a
        function giving it, called only when a number does not follow on. ``None`` (a
        middleware that does not number messages) counts nothing.

        >>> c = SequenceLossCounter()
        >>> c.add(7), c.add(40, publishers=2), c.add(9, publishers=2)   # a late joiner at 40
        (0, 0, 1)
        """
        if number is None or number <= 0:
            return 0
        number = int(number)
        k = bisect.bisect_left(self._last, number) - 1     # largest last number < number
        gap = number - self._last[k] - 1 if k >= 0 else 0
        count = 0      # publishers now: asked for only when the number does not follow on
        if gap > 0:
            count = publishers() if callable(publishers) else publishers
        if k < 0 or (gap > 0 and len(self._last) < count):
            bisect.insort(self._last, number)             # a new publisher stream
            return 0
        del self._last[k]
        bisect.insort(self._last, number)
        self.lost += gap
        return gap
