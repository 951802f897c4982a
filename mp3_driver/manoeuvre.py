# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Open-loop rider manoeuvres: steering torque (N m) and drive force (N) as functions of time.

A manoeuvre has the channels ``steering_torque``, ``drive_force`` and optionally
``rider_lean_torque`` (N m, for a model with a rider lean joint); each is the sum of
segments. Time ``t`` (s) counts from the start of the manoeuvre. Outside its window a segment
contributes zero. ``Manoeuvre.value(t)`` returns ``(steering_torque, drive_force)``.

YAML format (``config/manoeuvres/*.yaml``)::

    duration: 12.0            # s, optional: end of the manoeuvre (default: last segment end)
    steering_torque:          # N m; a list of segments, summed
      - {type: step, t0: 1.0, amplitude: 2.0}               # A for t >= t0 (until t0+duration)
      - {type: impulse, t0: 2.0, amplitude: 30.0, width: 0.05}  # A on [t0, t0+width)
      - {type: sine, t0: 3.0, duration: 4.0, amplitude: 1.5, frequency: 2.0}
        #   A sin(2 pi f (t - t0) + phase) on [t0, t0+duration)
      - {type: chirp, t0: 0.0, duration: 20.0, amplitude: 1.0, f0: 0.5, f1: 12.0,
         sweep: linear}        # or logarithmic; frequency f0 -> f1 over the duration
      - {type: lane_change, t0: 5.0, duration: 2.0, amplitude: 8.0}
        #   one full period A sin(2 pi (t - t0) / duration): the counter-steer torque doublet
        #   of a single lane change (open loop; the path itself depends on the vehicle)
      - {type: series, t: [0, 1, 2], value: [0, 5, 0], interpolation: linear}  # or hold
    drive_force:              # N
      - {type: step, t0: 0.0, amplitude: 150.0}
    rider_lean_torque:        # N m, optional: models with a rider lean joint only
      - {type: impulse, t0: 1.0, amplitude: 50.0, width: 0.1}

Keys not listed for a type are refused; every number must be finite, durations and widths
positive, frequencies positive. An optional ``phase`` (rad) is accepted by sine and chirp.

CSV format (a raw time series, linearly interpolated, zero outside its time range): a header
line ``time,steering_torque,drive_force[,rider_lean_torque]`` (value columns may be omitted),
then one row
per sample with strictly increasing time in seconds. ``#`` starts a comment line.

No rclpy here.
"""

import bisect
import csv
import math
import os
from collections.abc import Mapping, Sequence
from typing import Any

import yaml

from mp3_sim.errors import InputError

#: Input channels; the third (N m, + = upper body leaning right) drives a model with a rider
#: lean joint and is left out of ``value(t)`` when the manoeuvre has no segment on it.
CHANNELS = ('steering_torque', 'drive_force', 'rider_lean_torque')
LEAN_CHANNEL = CHANNELS[2]
_KEYS = {
    'step': ({'t0', 'amplitude'}, {'duration'}),
    'impulse': ({'t0', 'amplitude', 'width'}, set()),
    'sine': ({'t0', 'duration', 'amplitude', 'frequency'}, {'phase'}),
    'chirp': ({'t0', 'duration', 'amplitude', 'f0', 'f1'}, {'sweep', 'phase'}),
    'lane_change': ({'t0', 'duration', 'amplitude'}, set()),
    'series': ({'t', 'value'}, {'interpolation'}),
}


class Segment:
    """One term of a channel: ``value(t)`` in the channel's unit, zero outside [start, end)."""

    def __init__(self, kind: str, spec: Mapping[str, Any], where: str) -> None:
        """Check ``spec`` (a mapping of the keys above) for ``kind``; ``where`` names it."""
        if kind not in _KEYS:
            raise InputError(f'unknown type {kind!r} (accepted: {", ".join(_KEYS)})', where)
        need, opt = _KEYS[kind]
        keys = set(spec) - {'type'}
        if need - keys:
            raise InputError(f'{kind} needs {sorted(need - keys)}', where)
        if keys - need - opt:
            raise InputError(f'unknown keys {sorted(keys - need - opt)} for {kind} '
                             f'(accepted: {sorted(need | opt)})', where)
        self.kind = kind
        self.where = where
        if kind == 'series':
            self._series(spec)
            return
        num = {k: self._num(spec, k) for k in keys if k not in ('sweep',)}
        self.t0, self.amp = num['t0'], num['amplitude']
        self.phase = num.get('phase', 0.0)
        if kind == 'step':
            self.dur = num.get('duration', math.inf)
        elif kind == 'impulse':
            self.dur = num['width']
        else:
            self.dur = num['duration']
        if not self.dur > 0:
            raise InputError(f'{"width" if kind == "impulse" else "duration"} must be > 0', where)
        if kind == 'sine':
            self.f = num['frequency']
            if not self.f > 0:
                raise InputError('frequency must be > 0 Hz', where)
        if kind == 'chirp':
            self.f0, self.f1 = num['f0'], num['f1']
            self.sweep = spec.get('sweep', 'linear')
            if self.sweep not in ('linear', 'logarithmic'):
                raise InputError(f'sweep {self.sweep!r} (accepted: linear, logarithmic)', where)
            if not (self.f0 > 0 and self.f1 > 0):
                raise InputError('f0 and f1 must be > 0 Hz', where)
        self.start, self.end = self.t0, self.t0 + self.dur

    def _num(self, spec: Mapping[str, Any], key: str) -> float:
        v = spec[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise InputError(f'{key} = {v!r} is not a finite number', self.where)
        return float(v)

    def _series(self, spec: Mapping[str, Any]) -> None:
        t, v = spec['t'], spec['value']
        if not isinstance(t, list) or not isinstance(v, list) or len(t) != len(v) or not t:
            raise InputError('t and value must be lists of the same, non-zero length',
                             self.where)
        self.ts = [self._num({'t': x}, 't') for x in t]
        self.vs = [self._num({'value': x}, 'value') for x in v]
        if any(b <= a for a, b in zip(self.ts, self.ts[1:])):
            raise InputError('t must increase strictly', self.where)
        self.interp = spec.get('interpolation', 'linear')
        if self.interp not in ('linear', 'hold'):
            raise InputError(f'interpolation {self.interp!r} (accepted: linear, hold)',
                             self.where)
        self.start = self.ts[0]
        # A held series lasts to its last sample; give that sample one nominal interval.
        last = self.ts[-1] - self.ts[-2] if len(self.ts) > 1 else 0.0
        self.end = self.ts[-1] + (last if self.interp == 'hold' else 0.0)

    def value(self, t: float) -> float:
        """Return the segment's value at time ``t`` (s)."""
        if self.kind == 'series':
            return self._series_value(t)
        if not self.start <= t < self.end:
            return 0.0
        tau = t - self.t0
        if self.kind in ('step', 'impulse'):
            return self.amp
        if self.kind == 'sine':
            return self.amp * math.sin(2 * math.pi * self.f * tau + self.phase)
        if self.kind == 'lane_change':
            return self.amp * math.sin(2 * math.pi * tau / self.dur)
        return self.amp * math.sin(self.chirp_phase(tau) + self.phase)

    def chirp_phase(self, tau: float) -> float:
        """Phase (rad) of the chirp at ``tau`` s from its start (instantaneous f0 -> f1)."""
        T, f0, f1 = self.dur, self.f0, self.f1
        if self.sweep == 'linear' or f1 == f0:
            return 2 * math.pi * (f0 * tau + (f1 - f0) * tau * tau / (2 * T))
        k = f1 / f0
        return 2 * math.pi * f0 * T / math.log(k) * (k ** (tau / T) - 1.0)

    def _series_value(self, t: float) -> float:
        ts, vs = self.ts, self.vs
        if t < ts[0] or t > self.end or (self.interp == 'hold' and t >= self.end):
            return 0.0
        i = bisect.bisect_right(ts, t) - 1
        if self.interp == 'hold' or i >= len(ts) - 1:
            return vs[i]
        w = (t - ts[i]) / (ts[i + 1] - ts[i])
        return vs[i] + w * (vs[i + 1] - vs[i])


class Manoeuvre:
    """A manoeuvre: {channel: [Segment]} and an optional duration (s)."""

    def __init__(self, channels: Mapping[str, Sequence[Segment]], duration: float | None = None,
                 name: str = 'manoeuvre') -> None:
        """Build from ``channels`` ({'steering_torque': [Segment], ...})."""
        self.name = name
        self.channels = {c: list(channels.get(c, [])) for c in CHANNELS}
        ends = [s.end for segs in self.channels.values() for s in segs]
        finite = [e for e in ends if math.isfinite(e)]
        self.duration = float(duration) if duration is not None else (
            math.inf if any(not math.isfinite(e) for e in ends) else max(finite, default=0.0))

    @property
    def leans(self) -> bool:
        """True when the manoeuvre drives the rider lean torque (a third input)."""
        return bool(self.channels[LEAN_CHANNEL])

    def value(self, t: float) -> tuple[float, ...]:
        """Return (steering torque N m, drive force N[, rider lean torque N m]) at ``t`` s.

        The lean torque is there only when the manoeuvre has segments on it (:attr:`leans`).
        """
        used = CHANNELS if self.leans else CHANNELS[:2]
        return tuple(sum(s.value(t) for s in self.channels[c]) for c in used)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = 'manoeuvre') -> 'Manoeuvre':
        """Build from a parsed YAML mapping (see the module docstring).

        Examples
        --------
        A 2 N m steering-torque step at 1 s on a constant 150 N drive force:

        >>> m = Manoeuvre.from_dict({'duration': 5.0,
        ...                          'steering_torque': [{'type': 'step', 't0': 1.0,
        ...                                               'amplitude': 2.0}],
        ...                          'drive_force': [{'type': 'step', 't0': 0.0,
        ...                                           'amplitude': 150.0}]})
        >>> m.value(0.5), m.value(1.5), m.leans
        ((0.0, 150.0), (2.0, 150.0), False)
        >>> Manoeuvre.from_dict({'steering_torque': [{'type': 'ramp'}]})
        Traceback (most recent call last):
        ...
        mp3_sim.errors.InputError: manoeuvre: steering_torque[0]: ...
        """
        if not isinstance(data, dict):
            raise InputError('a manoeuvre must be a mapping', where)
        unknown = set(data) - set(CHANNELS) - {'duration', 'name', 'description'}
        if unknown:
            raise InputError(f'unknown keys {sorted(unknown)} (accepted: duration, '
                             f'{", ".join(CHANNELS)})', where)
        channels = {}
        for c in CHANNELS:
            segs = data.get(c) or []
            if not isinstance(segs, list):
                raise InputError(f'{c} must be a list of segments', where)
            out = []
            for i, spec in enumerate(segs):
                w = f'{where}: {c}[{i}]'
                if not isinstance(spec, dict) or 'type' not in spec:
                    raise InputError('a segment is a mapping with a type', w)
                out.append(Segment(spec['type'], spec, w))
            channels[c] = out
        duration = data.get('duration')
        if duration is not None and (isinstance(duration, bool)
                                     or not isinstance(duration, (int, float))
                                     or not duration > 0 or not math.isfinite(duration)):
            raise InputError(f'duration = {duration!r} must be a finite number > 0 s', where)
        return cls(channels, duration, str(data.get('name', where)))

    @classmethod
    def from_series(cls, times: Sequence[float], torque: Sequence[float] | None = None,
                    force: Sequence[float] | None = None, *, interpolation: str = 'linear',
                    name: str = 'series',
                    lean_torque: Sequence[float] | None = None) -> 'Manoeuvre':
        """Build from sampled channels (times in s, torque N m, force N, lean torque N m).

        Examples
        --------
        >>> ramp = Manoeuvre.from_series([0.0, 1.0, 2.0], torque=[0.0, 4.0, 0.0],
        ...                              force=[100.0, 100.0, 100.0])
        >>> ramp.value(0.5), ramp.value(3.0), ramp.duration
        ((2.0, 100.0), (0.0, 0.0), 2.0)
        """
        channels = {}
        for c, vals in zip(CHANNELS, (torque, force, lean_torque)):
            if vals is not None and len(times):
                channels[c] = [Segment('series', {'t': list(times), 'value': list(vals),
                                                  'interpolation': interpolation}, name)]
        return cls(channels, name=name)


def _load_csv(path: str) -> 'Manoeuvre':
    with open(path, newline='', encoding='utf-8') as fh:
        rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith('#')]
    if not rows:
        raise InputError('empty CSV manoeuvre', path)
    head = [h.strip() for h in rows[0]]
    if head[0] != 'time' or not set(head[1:]) <= set(CHANNELS) or len(head) < 2:
        raise InputError(f'header {",".join(head)!r}: expected time,steering_torque,'
                         'drive_force[,rider_lean_torque] (value columns may be left out)',
                         path)
    cols: dict[str, list[float]] = {h: [] for h in head}
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(head):
            raise InputError(f'{len(row)} columns, expected {len(head)}', f'{path}:{n}')
        for h, cell in zip(head, row):
            try:
                x = float(cell)
            except ValueError:
                raise InputError(f'{h} = {cell!r} is not a number', f'{path}:{n}') from None
            if not math.isfinite(x):
                raise InputError(f'{h} = {cell!r} is not finite', f'{path}:{n}')
            cols[h].append(x)
    try:
        return Manoeuvre.from_series(cols['time'], cols.get('steering_torque'),
                                     cols.get('drive_force'), name=os.path.basename(path),
                                     lean_torque=cols.get(LEAN_CHANNEL))
    except InputError as exc:
        raise InputError(str(exc).split(': ', 1)[-1], path) from None


def load(path: str) -> 'Manoeuvre':
    """Load a manoeuvre file (``.yaml``/``.yml`` or ``.csv``); ``InputError`` names the key."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise InputError('no such manoeuvre file', path)
    if path.lower().endswith('.csv'):
        return _load_csv(path)

    try:
        with open(path, encoding='utf-8') as fh:
            data = yaml.safe_load(fh)
    except yaml.YAMLError as exc:
        raise InputError(f'malformed YAML: {str(exc).splitlines()[0]}', path) from None
    return Manoeuvre.from_dict(data, path)
