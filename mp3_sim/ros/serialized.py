# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Messages serialized once, then published as bytes with their numbers written in place.

A state stream at 100 Hz (joint_states, model_state, odom, tyre wrenches, ``/tf``,
``/clock``) keeps its strings, its sizes and so its serialized layout from one publish to
the next; only the doubles and the stamps change. :class:`SerializedTemplate` serializes a
message once (``rclpy.serialization.serialize_message``, the middleware's own CDR), finds
where each changing double and stamp sits by writing unique sentinel values first, and at
every publish writes the new values' bytes there and hands the bytes to
``Publisher.publish`` (which takes a serialized message as well as a message object). The
subscribers receive exactly the message the object path would send (the same IEEE doubles,
bit for bit; ``test/test_serialized.py`` deserializes and compares), without building and
converting a tree of Python message objects at every publish: that conversion was most of
the simulator's CPU at its default rate (``bench/bench_nodes.py``).
"""

from __future__ import annotations

import struct
from typing import Sequence

from builtin_interfaces.msg import Time
import numpy as np
from numpy.typing import ArrayLike
from rclpy.serialization import serialize_message

_SEC0, _NSEC0 = 0x5EC00000, 0x2A2A0000        # sentinel stamps (sec int32, nanosec uint32)


def _sentinel(k: int) -> float:
    """Return a double no message field holds by chance, distinct for each ``k``."""
    return -float.fromhex('0x1.5a5a5p+997') * (1.0 + k * 2.0 ** -30)


class SerializedTemplate:
    """A message of fixed layout whose doubles and stamps are written in place.

    ``msg``: the message with every constant field (frame ids, names, sizes, covariances)
    already set; ``slots``: ``[(holder, field, n)]``, the double fields that change, in the
    order of the values given to :meth:`serialize` (``n`` None for a scalar field, else the
    length of a ``float64[]`` field); ``stamps``: the builtin_interfaces/Time objects in
    ``msg`` that carry the publish stamp. ``msg`` is left holding sentinel values.
    """

    def __init__(self, msg: object, slots: Sequence[tuple[object, str, int | None]],
                 stamps: Sequence[Time] = ()) -> None:
        """Serialize ``msg`` with sentinels in the slots and find their offsets."""
        k = 0
        for holder, name, n in slots:
            if n is None:
                setattr(holder, name, _sentinel(k))
                k += 1
            else:
                setattr(holder, name, [_sentinel(k + i) for i in range(n)])
                k += n
        for i, stamp in enumerate(stamps):
            stamp.sec, stamp.nanosec = _SEC0 + i, _NSEC0 + i
        self._buf = bytearray(serialize_message(msg))
        self.size = k                      # number of doubles serialize() takes
        doubles = [self._find(struct.pack('<d', _sentinel(i))) for i in range(k)]
        stamps_at: list[int] = []
        for i in range(len(stamps)):
            at = self._find(struct.pack('<iI', _SEC0 + i, _NSEC0 + i))   # sec, then nanosec
            stamps_at.append(at)
        self._bytes = np.frombuffer(self._buf, dtype=np.uint8)
        self._double_at = (np.asarray(doubles, dtype=np.intp)[:, None]
                           + np.arange(8)).ravel()
        self._stamp_at = np.asarray(stamps_at, dtype=np.intp)[:, None] + np.arange(8)

    def _find(self, pattern: bytes) -> int:
        at = self._buf.find(pattern)
        if at < 0 or self._buf.find(pattern, at + 1) >= 0:
            raise RuntimeError('serialized template: a sentinel is missing or not unique')
        return at

    def serialize(self, values: ArrayLike, sec: int = 0, nanosec: int = 0) -> bytes:
        """Return the serialized message with ``values`` (``size`` doubles) and the stamp.

        ``values`` in slot order (float64, little-endian as the template's CDR); ``sec``
        and ``nanosec`` the stamp of every stamp slot. Returns ``bytes`` for
        ``Publisher.publish``.
        """
        if self.size:
            vals = np.ascontiguousarray(values, dtype='<f8')
            if vals.size != self.size:
                raise ValueError(f'serialized template: {vals.size} values, {self.size} slots')
            self._bytes[self._double_at] = vals.view(np.uint8)
        if self._stamp_at.size:        # every stamp slot at once (broadcast over the rows)
            self._bytes[self._stamp_at] = np.frombuffer(struct.pack('<iI', sec, nanosec),
                                                        np.uint8)
        return bytes(self._buf)
