# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's metrics for one parameter set: the one place that knows the study's API.

Everything the robustness study asks of the eigen sweeps and of the paper's conclusion checks
goes through this module, so that a change of the study is one edit here. It drives
:class:`mp3_analysis.study.sweeps.Study` with the sample's overrides and the chosen speed grid:
critical speeds come from its modes (:meth:`Study.crossings`), each conclusion's
verdict from the study's claims table (:func:`mp3_analysis.study.claims.conclusions`, by id),
and the number behind each verdict from the same cached branches (:data:`CLAIMS`: the table
holds it as text only).

Speed grids (m/s): straight running on ``straight`` (default the study's, 1-50 m/s by
0.5 m/s); steady turns on ``turn_points`` speeds (default the study's 40) from min(3, 0.4 v_max)
to v_max, where the point-mass steady lean reaches the 40 deg lean limit.
"""

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.modes.sweep import EigenSweep, steady_states
from mp3_analysis.study import claims as study_claims
from mp3_analysis.study.sweeps import STRAIGHT_TOP, Study, turn_speed_limit
from mp3_sim.model import Compiled, Model
from mp3_sim.trim import TrimResult
from mp3_sim.vehicle_params import load_vehicle

#: Where the critical speeds are computed: (column tag, turn radius in m; inf = straight).
CONDITIONS = (('straight', math.inf), ('R100', 100.0), ('R13', 13.0))
MODES = ('capsize', 'weave', 'wobble')
#: A turn sweep may end early only where its steady state ceases above this share of its top.
TURN_TAIL = 0.85
#: The two kinds of crossing: the mode turns unstable / turns stable as speed rises.
DIRECTIONS = (('unstable', 'destabilising'), ('stable', 'stabilising'))
#: Vehicles the paper's conclusion checks compare (three-wheeler, two-wheeler).
CLAIM_VEHICLES = ('mp3', 'scooter_2w')
DAMPING_2X = ('steering_damping=2x',)

#: The study's conclusion checks: (id, the paper's claim, the number behind the verdict).
#: For a comparison the number is the margin "left side - right side" of the study's test.
CLAIMS = (
    ('C1', 'three-wheeler weave stable over the examined speed range',
     'largest real part of the mp3 weave, 15-50 m/s (1/s; holds if < 0)'),
    ('C2', 'two-wheeler weave unstable from about 40 m/s',
     'scooter_2w weave destabilising speed (m/s; holds in 30-50)'),
    ('C3', "three-wheeler wobble unstable at a lower speed than the two-wheeler's",
     'mp3 - scooter_2w mean wobble damping ratio, 30-40 m/s (-)'),
    ('C4', 'three-wheeler wobble frequency higher above 20 m/s',
     'smallest wobble frequency difference mp3 - scooter_2w above 20 m/s (Hz; holds if > 0)'),
    ('C5', "with 2x steering damping the three-wheeler wobble is like the two-wheeler's",
     '|mp3 2x - scooter_2w| - |mp3 1x - scooter_2w| wobble damping ratio, 30-40 m/s (-)'),
    ('C6', 'steering damping barely changes weave, mainly wobble',
     'largest change with 2x damping, weave - wobble, 15-50 m/s (1/s; holds if < 0)'),
    ('C7', 'with 2x steering damping the wobble frequencies become very similar',
     'mean |wobble frequency difference|, 2x - half of 1x, 30-40 m/s (Hz; holds if < 0)'),
    ('C8', 'at R = 13 m the two vehicles have close eigenvalues',
     'median relative distance of the main branches at R = 13 m (-; holds if < 0.25)'),
    ('C9', 'at R = 100 m the two vehicles have different eigenvalues',
     'median relative distance of the main branches at R = 100 m (-; holds if >= 0.1)'),
)


#: Numbers behind a verdict that exist in every sample where the verdict's own number may be
#: absent: C2's destabilising speed is absent where the weave stays stable up to the grid's
#: top, so its Sobol indices would be too; this margin always exists.
EXTRA_VALUES: dict[str, str] = {
    'value_C2_re50': 'real part of the scooter_2w weave at the straight speed nearest 50 m/s '
                     '(1/s; C2 needs > 0: unstable by 50 m/s)',
}


@dataclass(frozen=True)
class Grid:
    """Speed grid of every sweep: straight speeds (m/s) and the number of turn speeds."""

    straight: tuple[float, ...] = tuple(float(v) for v in np.arange(1.0, STRAIGHT_TOP + 1e-9, 0.5))
    turn_points: int = 40

    def speeds(self, radius: float, gravity: float) -> list[float]:
        """Speeds (m/s) of the sweep at ``radius`` (m; inf = straight), gravity in m/s^2."""
        if math.isinf(radius):
            return list(self.straight)
        top = turn_speed_limit(radius, gravity)
        return [float(v) for v in np.linspace(min(3.0, 0.4 * top), top, self.turn_points)]


def critical_columns(vehicles: Sequence[str]) -> list[str]:
    """Names of the critical-speed columns, e.g. ``v_unstable_wobble_straight_mp3`` (m/s).

    Then ``v_top_<where>_<vehicle>`` per turn: the highest speed of that sweep (m/s), below
    the grid's top where the sample's steady turn ceased near the lean limit.
    """
    return ([f'v_{kind}_{mode}_{where}_{veh}' for veh in vehicles for where, _r in CONDITIONS
             for mode in MODES for kind, _d in DIRECTIONS]
            + [f'v_top_{where}_{veh}' for veh in vehicles for where, r in CONDITIONS
               if not math.isinf(r)])


def claim_columns(vehicles: Sequence[str]) -> list[str]:
    """Names of the conclusion columns (``holds_<id>``, ``value_<id>``).

    None unless both vehicles the checks compare are in the study.
    """
    if not all(v in vehicles for v in CLAIM_VEHICLES):
        return []
    cols = [f'{p}_{cid}' for cid, _c, _u in CLAIMS for p in ('holds', 'value')]
    at = cols.index('value_C2') + 1
    return cols[:at] + list(EXTRA_VALUES) + cols[at:]


class _SampleStudy(Study):
    """The study with a sample's values under every model, on a chosen grid, no files."""

    def __init__(self, overrides: Mapping[str, Mapping[str, float]], variant: str, grid: Grid,
                 compiled: Compiled, files: Mapping[str, str] | None = None) -> None:
        self.out, self.quick = '', False       # no files: the checks never write
        self.files = dict(files or {})         # vehicle name -> the file it is loaded from
        self.log: Callable[[str], None] = lambda msg: None
        self.figures: list[tuple[str, str]] = []
        self.results: dict[tuple[Any, ...], Any] = {}
        self.models: dict[tuple[Any, ...], Model] = {}
        self.base = {name: dict(ov) for name, ov in overrides.items()}
        self.variant = variant
        self.grid = grid
        self.compiled = compiled
        self.turn_tops: dict[float, float] = {}    # radius -> top of cut turn sweeps (m/s)
        #: (name, variant, radius, overrides) -> the turn's steady states, in speed order
        self._trims: dict[tuple[Any, ...], list[TrimResult]] = {}

    def model(self, name: str, variant: str, overrides: Sequence[str] | None = None) -> Model:
        # the sample's values first, so a '2x' of the same key scales the sampled value
        key = (name, variant, tuple(overrides or ()))
        if key not in self.models:
            source = self.files.get(name, name)
            vehicle = load_vehicle(source).with_overrides(self.base.get(name, {}))
            self.models[key] = Model(vehicle.with_overrides(list(overrides or ())), variant,
                                     compiled=self.compiled)
        return self.models[key]

    def speeds(self, radius: float, name: str = 'mp3') -> list[float]:
        speeds = self.grid.speeds(radius, self.gravity(name))
        top = self.turn_tops.get(radius)
        return speeds if top is None else [v for v in speeds if v <= top]

    def eigen(self, name: str, variant: str, radius: float,
              overrides: Sequence[str] | None = None) -> EigenSweep:
        """Return the sweep; a turn whose steady state ceases near its top speed is cut there.

        Near the 40 deg lean limit a sampled vehicle may have no steady turn (too little
        grip or too much lean for the circle), or the continuation loses it: trims above
        TURN_TAIL of the grid's top speed then do not converge. Every sweep at that radius is
        redone on the speeds below the first of them (both vehicles: the comparisons stay
        paired) and the cut is recorded (``v_top_<where>_<vehicle>``).

        The steady states come first and stop at the first one that does not converge, so
        the cut is known before any eigenvalue is tracked (tracking roots through trims that
        did not converge cost most of a sample before); a sweep redone on fewer speeds reuses
        the steady states it has (they are computed in speed order from the same start).
        """
        if math.isinf(radius):
            return super().eigen(name, variant, radius, overrides)
        key = ('eigen', name, variant, radius, tuple(overrides or ()))
        if key in self.results:
            return self.results[key]
        speeds = self.speeds(radius, name)
        trims = self._turn_trims(name, variant, radius, overrides, speeds)
        if trims[-1].converged:         # (the hook keeps the first lost one, last)
            model = self.model(name, variant, overrides)
            self.results[key] = EigenSweep(model, speeds, radius, trims=trims)
            return self.results[key]
        full_top = self.grid.speeds(radius, self.gravity(name))[-1]
        bad = len(trims) - 1            # the first steady state that did not converge
        if bad >= 3 and speeds[bad] >= TURN_TAIL * full_top:
            self.turn_tops[radius] = float(speeds[bad - 1])
            for old in [k for k in self.results if k[0] == 'eigen' and k[3] == radius]:
                del self.results[old]
            return self.eigen(name, variant, radius, overrides)
        # a steady state lost below the tail: the sweep as it is (the sample fails on it)
        return super().eigen(name, variant, radius, overrides)

    def _turn_trims(self, name: str, variant: str, radius: float,
                    overrides: Sequence[str] | None, speeds: Sequence[float]) -> list[TrimResult]:
        """Steady states on ``speeds`` up to and with the first one that did not converge."""
        key = (name, variant, radius, tuple(overrides or ()))
        known = self._trims.get(key, [])
        if len(known) >= len(speeds) and all(
                t.speed == v for t, v in zip(known, speeds)):
            return known[:len(speeds)]
        found: list[TrimResult] = []

        def keep(trim: TrimResult) -> None:
            found.append(trim)
            if not trim.converged:
                raise _TrimLost
        try:
            steady_states(self.model(name, variant, overrides), speeds, radius, progress=keep)
        except _TrimLost:
            pass
        self._trims[key] = found
        return found


class _TrimLost(Exception):
    """Raised from the steady-state sweep's progress hook: the rest of the sweep is not needed."""


class SweepFailure(RuntimeError):
    """A sweep of a sample could not be trusted (its message is the row's failure reason)."""


def evaluate(overrides: Mapping[str, Mapping[str, float]], variant: str = 'simplified',
             grid: Grid | None = None, compiled: Compiled = False, *,
             files: Mapping[str, str] | None = None) -> dict[str, Any]:
    """All metrics of one parameter set.

    Parameters
    ----------
    overrides : dict
        vehicle name -> {override key: value} (every vehicle to evaluate, in order).
    variant : str
        'simplified' (the paper's) or 'full'.
    grid : Grid
        speed grids; default the study's.
    compiled : bool or 'auto'
        False: the CasADi virtual machine (as the study; the same bits on every machine).
        True: the compiled C libraries, loaded from the cache ``$MP3_STABILITY_CACHE`` (built
        once per model structure and CPU under a file lock): about 1.6x faster per sample.
        'auto': compiled where a C compiler exists.
    files : dict, optional
        vehicle name -> vehicle file to load in place of the shipped one (e.g. a calibrated
        pair written by ``calibrate``); the names still say which vehicle is which in the
        claims (mp3 the three-wheeler, scooter_2w the two-wheeler).

    Returns
    -------
    dict
        column -> value: critical speeds in m/s (None where the mode does not cross zero on
        the grid) and, with both compared vehicles, ``holds_<id>`` (bool) and ``value_<id>``.

    Raises
    ------
    SweepFailure
        a trim did not converge (eigenvalues there would be meaningless).
    """
    st = _SampleStudy(overrides, variant, grid or Grid(), compiled, files)
    out: dict[str, Any] = {}
    for veh in overrides:
        for where, radius in CONDITIONS:
            crossings = st.crossings(veh, variant, radius)
            _check_converged(st, veh, radius)
            for mode in MODES:
                for kind, direction in DIRECTIONS:
                    first = [v for v, d in crossings.get(mode, []) if d == direction]
                    out[f'v_{kind}_{mode}_{where}_{veh}'] = first[0] if first else None
            if not math.isinf(radius):
                out[f'v_top_{where}_{veh}'] = float(st.eigen(veh, variant, radius).speeds[-1])
    if claim_columns(list(overrides)):
        out.update(_claims(st, variant))
    return out


def _check_converged(st: _SampleStudy, veh: str, radius: float,
                     overrides: Sequence[str] | None = None) -> None:
    sweep = st.eigen(veh, st.variant, radius, overrides)
    bad = [t for t in sweep.trims if not t.converged]
    if bad:
        where = 'straight' if math.isinf(radius) else f'R = {radius:g} m'
        extra = f' ({" ".join(overrides)})' if overrides else ''
        raise SweepFailure(f'{veh} {where}{extra}: trim did not converge at {len(bad)} '
                           f'speed(s), first {bad[0].speed:.3g} m/s (residual '
                           f'{bad[0].residual:.2g})')


def _claims(st: _SampleStudy, variant: str) -> dict[str, Any]:
    """holds_/value_ columns of the study's conclusion checks (None where not evaluable)."""
    _check_converged(st, 'mp3', math.inf, study_claims.DAMPED)
    out: dict[str, Any] = {}
    for cid, _claim, _number in CLAIMS:
        check = _CHECKS[cid]
        try:
            holds = bool(check(st, variant)['holds'])
            value = _VALUES[cid](st, variant)
        except (TypeError, ValueError, IndexError):
            # a branch the check needs is absent in this sample (series None, empty range)
            holds, value = None, None
        out[f'holds_{cid}'] = holds
        out[f'value_{cid}'] = None if value is None or not math.isfinite(value) \
            else float(value)
    re50 = _weave_re_at(st, variant, 'scooter_2w', 50.0)
    out['value_C2_re50'] = re50 if math.isfinite(re50) else None
    return out


def _weave_re_at(st: Study, variant: str, name: str, speed: float) -> float:
    """Real part (1/s) of the weave at the straight grid speed nearest ``speed`` (nan if none)."""
    v, z = st.series(name, variant, 'weave')
    if v is None or z is None:
        return math.nan
    return float(z[int(np.argmin(np.abs(np.asarray(v) - speed)))].real)


def _series(st: Study, variant: str, name: str, mode: str, lo: float, hi: float,
            overrides: Sequence[str] | None = None) -> NDArray[np.complex128]:
    v, z = st.series(name, variant, mode, overrides=overrides)
    if v is None or z is None:          # never there: an empty series (nan-aware reductions)
        return np.zeros(0, complex)
    return z[study_claims._in(v, lo, hi)]


def _first(st: Study, name: str, variant: str, mode: str) -> float | None:
    return study_claims._first(st.crossings(name, variant), mode)


def _zeta(st: Study, variant: str, name: str, overrides: Sequence[str] | None = None) -> float:
    return study_claims._zeta(st, name, 'wobble', *study_claims.ZETA_RANGE, overrides=overrides,
                              variant=variant)


def _change(st: Study, variant: str, mode: str) -> float:
    lo, hi = study_claims.C1_RANGE
    a = _series(st, variant, 'mp3', mode, lo, hi)
    b = _series(st, variant, 'mp3', mode, lo, hi, study_claims.DAMPED)
    return float(np.nanmax(np.abs(a - b)))


def _freq_gap(st: Study, variant: str, overrides: Sequence[str] | None = None) -> float:
    lo, hi = study_claims.ZETA_RANGE
    a = _series(st, variant, 'mp3', 'wobble', lo, hi, overrides)
    b = _series(st, variant, 'scooter_2w', 'wobble', lo, hi)
    return float(np.nanmean(np.abs(a.imag - b.imag))) / (2 * math.pi)


def _c4(st: Study, variant: str) -> float:
    v, _z = st.series('mp3', variant, 'wobble')
    if v is None:
        return math.nan
    a = _series(st, variant, 'mp3', 'wobble', 20.0, v[-1])
    b = _series(st, variant, 'scooter_2w', 'wobble', 20.0, v[-1])
    return float(np.nanmin(a.imag - b.imag)) / (2 * math.pi)


def _c5(st: Study, variant: str) -> float:
    z1, z2 = _zeta(st, variant, 'mp3'), _zeta(st, variant, 'mp3', study_claims.DAMPED)
    zs = _zeta(st, variant, 'scooter_2w')
    return abs(z2 - zs) - abs(z1 - zs)


def _distance(st: Study, variant: str, radius: float) -> float | None:
    # the table prints this median to 2 decimals; the same median, unrounded, over the
    # speeds where both vehicles have the mode (as the check: nan elsewhere)
    a, b = st.eigen('mp3', variant, radius), st.eigen('scooter_2w', variant, radius)
    dist: list[float] = []
    for mode in MODES:
        sa, sb = a.mode_series(mode), b.mode_series(mode)
        both = np.isfinite(sa) & np.isfinite(sb)     # where both vehicles have the mode
        dist.extend(np.abs(sa - sb)[both] / np.maximum(1.0, np.abs(sb[both])))
    return float(np.median(dist)) if dist else None


_CHECKS: dict[str, Callable[[Study, str], study_claims.ClaimRow]] = {
    'C1': study_claims.c1_weave_3w, 'C2': study_claims.c2_weave_2w,
    'C3': study_claims.c3_wobble_lower, 'C4': study_claims.c4_wobble_frequency,
    'C5': study_claims.c5_damped_wobble, 'C6': study_claims.c6_damping_weave,
    'C7': study_claims.c7_damped_frequencies,
    'C8': lambda st, variant: study_claims.c_turns(st, variant, 13.0, True),
    'C9': lambda st, variant: study_claims.c_turns(st, variant, 100.0, False),
}
_VALUES: dict[str, Callable[[Study, str], float | None]] = {
    'C1': lambda st, variant: float(np.nanmax(_series(st, variant, 'mp3', 'weave',
                                                      *study_claims.C1_RANGE).real)),
    'C2': lambda st, variant: _first(st, 'scooter_2w', variant, 'weave'),
    'C3': lambda st, variant: _zeta(st, variant, 'mp3') - _zeta(st, variant, 'scooter_2w'),
    'C4': _c4,
    'C5': _c5,
    'C6': lambda st, variant: _change(st, variant, 'weave') - _change(st, variant, 'wobble'),
    'C7': lambda st, variant: (_freq_gap(st, variant, study_claims.DAMPED)
                               - 0.5 * _freq_gap(st, variant)),
    'C8': lambda st, variant: _distance(st, variant, 13.0),
    'C9': lambda st, variant: _distance(st, variant, 100.0),
}
