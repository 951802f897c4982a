# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""HIL rider-input injection (core of the ``rider_input`` node): shaping, watchdog, counters.

Two channels, steering torque (N m) and drive force (N), come from one source:

- ``topic``: a live handlebar sensor. Each sample is stamped with its arrival time; a
  watchdog sets the input to zero at once (bypassing the rate limit) when the source has been
  silent for longer than ``timeout`` (s), and counts each such trip;
- ``file`` or ``mcap``: a ``manoeuvre.Manoeuvre`` played from the first output on.

The injected input then goes through ``Shaper`` (per channel: saturation at +-limit, then a
rate limit in units/s), so that a sensor glitch or a step in a file never reaches the
simulator as an infinite-bandwidth jump. In mode ``add`` the shaped input is a perturbation on
top of the virtual driver's output, and the sum is clamped to the same limits again (the
driver's own loop is not rate limited: that would add lag to a closed-loop controller).

A NaN or inf sample, live or from the driver, is dropped whole, counted, and the last good
value is kept; ``output`` never returns a non-finite number. No rclpy here.
"""

import math
import os
from collections.abc import Sequence

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from mp3_driver.manoeuvre import Manoeuvre, Segment
from mp3_sim.errors import InputError

MODES = ('replace', 'add')


def _finite(*xs: float | None) -> bool:
    return all(x is None or math.isfinite(x) for x in xs)


class Shaper:
    """Saturate at +-``limit`` then rate-limit at ``rate`` (units/s) one channel; starts at 0."""

    def __init__(self, limit: float, rate: float) -> None:
        """``limit`` > 0 and ``rate`` > 0 (``math.inf`` disables either)."""
        if not limit > 0 or not rate > 0:
            raise InputError(f'limit {limit!r} and rate {rate!r} must be > 0')
        self.limit, self.rate = float(limit), float(rate)
        self.value = 0.0
        self.saturated = 0
        self.rate_limited = 0

    def step(self, target: float, dt: float) -> float:
        """Move towards ``target`` over ``dt`` s; return the new value."""
        clamped = min(max(target, -self.limit), self.limit)
        if clamped != target:
            self.saturated += 1
        max_step = self.rate * max(dt, 0.0)
        delta = clamped - self.value
        if abs(delta) > max_step:
            delta = math.copysign(max_step, delta)
            self.rate_limited += 1
        self.value += delta
        return self.value

    def reset(self) -> None:
        """Return to zero at once."""
        self.value = 0.0


class _Held:
    """Last good values of a two-channel source, with the time (s) of the last sample."""

    def __init__(self) -> None:
        self.torque = 0.0
        self.force = 0.0
        self.stamp: float | None = None
        self.messages = 0
        self.dropped = 0

    def update(self, torque: float | None, force: float | None, now: float) -> bool:
        self.messages += 1
        if not _finite(torque, force):
            self.dropped += 1
            return False
        if torque is not None:
            self.torque = float(torque)
        if force is not None:
            self.force = float(force)
        self.stamp = now
        return True

    def age(self, now: float) -> float:
        return math.inf if self.stamp is None else now - self.stamp


class RiderInput:
    """Combine source, shaping, driver and watchdog into the two published inputs.

    Times are seconds on one clock (the node's: ROS time, or simulated time). ``limits`` and
    ``rates`` are (steering torque, drive force) pairs in N m, N and N m/s, N/s.
    """

    def __init__(self, mode: str = 'replace', *,
                 limits: tuple[float, float] = (60.0, 5000.0),
                 rates: tuple[float, float] = (600.0, 50000.0), timeout: float = 0.2,
                 manoeuvre: Manoeuvre | None = None, start_delay: float = 0.0,
                 loop: bool = False) -> None:
        """Set up; ``manoeuvre`` None means a live source (``set_live``)."""
        if mode not in MODES:
            raise InputError(f'mode {mode!r} (accepted: {", ".join(MODES)})')
        if not timeout > 0:
            raise InputError(f'timeout {timeout!r} must be > 0 s')
        self.mode = mode
        self.shapers = (Shaper(limits[0], rates[0]), Shaper(limits[1], rates[1]))
        self.limits = (float(limits[0]), float(limits[1]))
        self.timeout = float(timeout)
        self.manoeuvre = manoeuvre
        self.start_delay = float(start_delay)
        self.loop = bool(loop)
        self.live = _Held()
        self.driver = _Held()
        self.start: float | None = None
        self.last_tick: float | None = None
        self.stale = manoeuvre is None
        self.watchdog_trips = 0
        self.driver_timeouts = 0
        self._driver_stale = True
        self.outputs = 0

    # --- inputs ---------------------------------------------------------------------------
    def set_live(self, torque: float | None = None, force: float | None = None, *,
                 now: float = 0.0) -> bool:
        """Take a live sample (either channel may be None: unchanged); False if dropped."""
        return self.live.update(torque, force, now)

    def set_driver(self, torque: float | None = None, force: float | None = None, *,
                   now: float = 0.0) -> bool:
        """Take the virtual driver's output (mode ``add``); False if dropped as non-finite."""
        return self.driver.update(torque, force, now)

    @property
    def dropped(self) -> int:
        """Non-finite samples dropped so far (live source and driver)."""
        return self.live.dropped + self.driver.dropped

    # --- output ---------------------------------------------------------------------------
    def target(self, now: float) -> tuple[float, ...]:
        """Return the unshaped injected input (N m, N) at ``now`` s."""
        if self.manoeuvre is not None:
            if self.start is None:
                self.start = now + self.start_delay
            t = now - self.start
            dur = self.manoeuvre.duration
            if self.loop and math.isfinite(dur) and dur > 0 and t >= 0:
                t = math.fmod(t, dur)
            return self.manoeuvre.value(t) if t >= 0 else (0.0, 0.0)
        stale = self.live.age(now) > self.timeout
        if stale and not self.stale:
            self.watchdog_trips += 1
        self.stale = stale
        return (0.0, 0.0) if stale else (self.live.torque, self.live.force)

    def output(self, now: float) -> tuple[float, float]:
        """Return the (steering torque N m, drive force N) to publish at ``now`` s."""
        dt = 0.0 if self.last_tick is None else now - self.last_tick
        if dt < 0:
            # The clock jumped back (a simulator reset or a replayed /clock): restart shaping.
            for s in self.shapers:
                s.reset()
            self.start = None
            dt = 0.0
        self.last_tick = now
        target = self.target(now)
        if self.manoeuvre is None and self.stale:
            # Watchdog: zero at once, not along the rate limit; the last value of a sensor
            # that went silent cannot be trusted. Recovery then ramps up from zero.
            for s in self.shapers:
                s.reset()
        out = [s.step(x, dt) for s, x in zip(self.shapers, target)]
        if self.mode == 'add':
            stale = self.driver.age(now) > self.timeout
            if stale and not self._driver_stale and self.driver.stamp is not None:
                self.driver_timeouts += 1
            self._driver_stale = stale
            drv = (0.0, 0.0) if stale else (self.driver.torque, self.driver.force)
            out = [min(max(o + d, -lim), lim) for o, d, lim in zip(out, drv, self.limits)]
        if not _finite(*out):
            # Unreachable by construction (inputs are checked); kept as the last guard.
            out = [0.0, 0.0]
        self.outputs += 1
        return out[0], out[1]

    def status(self) -> tuple[int, str, dict[str, object]]:
        """Return (level 0 OK | 1 WARN, message, {key: value}) for diagnostics."""
        values = {
            'mode': self.mode,
            'source': 'live' if self.manoeuvre is None else self.manoeuvre.name,
            'outputs': self.outputs,
            'live_messages': self.live.messages,
            'driver_messages': self.driver.messages,
            'nonfinite_dropped': self.dropped,
            'watchdog_trips': self.watchdog_trips,
            'driver_timeouts': self.driver_timeouts,
            'steering_torque_saturated': self.shapers[0].saturated,
            'drive_force_saturated': self.shapers[1].saturated,
            'steering_torque_rate_limited': self.shapers[0].rate_limited,
            'drive_force_rate_limited': self.shapers[1].rate_limited,
        }
        if self.manoeuvre is None and self.stale:
            return 1, 'live source silent: input held at zero', values
        if self.dropped:
            return 1, f'{self.dropped} non-finite samples dropped', values
        return 0, 'ok', values


def mcap_manoeuvre(path: str, torque_topic: str, force_topic: str) -> tuple[Manoeuvre, int]:
    """Build a zero-order-hold ``Manoeuvre`` from the recorded inputs of an MCAP file.

    ``torque_topic``/``force_topic`` carry std_msgs/Float64 (``data``) or
    geometry_msgs/WrenchStamped (``wrench.torque.z`` steering torque, ``wrench.force.x`` drive
    force); the same WrenchStamped topic may serve both. Time starts at the first sample.
    Non-finite samples are skipped. Returns (manoeuvre, number of skipped samples).
    """
    if not os.path.isfile(path):
        raise InputError(f'no such file {path!r}', where='parameter file')
    topics = (torque_topic, force_topic)
    series: tuple[tuple[list[float], list[float]], ...] = ([], []), ([], [])
    skipped = 0
    try:
        with open(path, 'rb') as fh:
            reader = make_reader(fh, decoder_factories=[DecoderFactory()])
            for schema, channel, msg, ros in reader.iter_decoded_messages(
                    topics=sorted(set(topics))):
                for channel_index, topic in enumerate(topics):
                    if channel.topic != topic:
                        continue
                    if schema is not None and schema.name.endswith('WrenchStamped'):
                        w = ros.wrench
                        v = w.torque.z if channel_index == 0 else w.force.x
                    else:
                        v = ros.data
                    if not math.isfinite(v):
                        skipped += 1
                        continue
                    series[channel_index][0].append(msg.log_time)
                    series[channel_index][1].append(float(v))
    except InputError:
        raise
    except Exception as exc:
        raise InputError(f'cannot read the inputs: {exc}', where=path) from None
    if not any(ts for ts, _v in series):
        raise InputError(f'no samples on {torque_topic} or {force_topic}', where=path)
    t0 = min(ts[0] for ts, _v in series if ts)
    chans: dict[str, tuple[list[float], list[float]]] = {}
    for key, (ts, vs) in zip(('steering_torque', 'drive_force'), series):
        chans[key] = _dedupe([(t - t0) * 1e-9 for t in ts], vs)
    # Hold each channel's last sample up to the end of the recording.
    t_end = max(ts[-1] for ts, _v in chans.values() if ts)
    for ts, vs in chans.values():
        if ts and ts[-1] < t_end:
            ts.append(t_end)
            vs.append(vs[-1])
    m = Manoeuvre.from_series([], name=os.path.basename(path))
    for key, (ts, vs) in chans.items():
        if ts:
            m.channels[key] = [Segment('series', {'t': ts, 'value': vs,
                                                  'interpolation': 'hold'}, path)]
    m.duration = max((s.end for segs in m.channels.values() for s in segs), default=0.0)
    return m, skipped


def _dedupe(ts: Sequence[float], vs: Sequence[float]) -> tuple[list[float], list[float]]:
    """Keep the last sample of equal times, so that the series time increases strictly."""
    out_t: list[float] = []
    out_v: list[float] = []
    for t, v in zip(ts, vs):
        if out_t and t <= out_t[-1]:
            out_v[-1] = v
            continue
        out_t.append(t)
        out_v.append(v)
    return out_t, out_v
