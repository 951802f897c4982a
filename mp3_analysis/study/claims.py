# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The paper's conclusions as data: one row per check.

Each row: ``id``, ``claim`` (the paper, in our words), ``quantity`` (what we compute),
``speed_range`` (where it is judged), ``threshold`` (the test), ``ours`` (our value),
``holds`` (bool) and ``verdict`` ('holds', 'does not hold'). Markdown, HTML, JSON and MCAP
are rendered from these rows (mp3_analysis.study.report). A conclusion whose first test is
vacuous for our vehicles (no wobble ever goes unstable) is judged on a quantity that exists
(damping ratios), and the row says so.
"""

import math
from collections.abc import Mapping, Sequence
from typing import TypedDict

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.study.sweeps import Overrides, Study

DAMPED = ('steering_damping=2x',)
C1_RANGE = (15.0, 50.0)      # m/s: above the low-speed weave of town speeds
ZETA_RANGE = (30.0, 40.0)    # m/s: where the paper's tests saw no wobble


class ClaimRow(TypedDict):
    """One check of the claims table (the module docstring says what each field holds)."""

    id: str
    claim: str
    quantity: str
    speed_range: str
    threshold: str
    ours: str
    holds: bool
    verdict: str
    note: str


def _row(cid: str, claim: str, quantity: str, speed_range: Sequence[float], threshold: str,
         ours: str, holds: bool | np.bool_, note: str = '') -> ClaimRow:
    verdict = 'holds' if holds else 'does not hold'
    return ClaimRow(id=cid, claim=claim, quantity=quantity,
                    speed_range=f'{speed_range[0]:.3g}-{speed_range[1]:.3g} m/s',
                    threshold=threshold, ours=ours, holds=bool(holds), verdict=verdict,
                    note=note)


def _in(speeds: NDArray[np.float64], lo: float, hi: float) -> NDArray[np.bool_]:
    return (speeds >= lo - 1e-9) & (speeds <= hi + 1e-9)


def _first(crossings: Mapping[str, Sequence[tuple[float, str]]], mode: str,
           direction: str = 'destabilising') -> float | None:
    return next((v for v, d in crossings.get(mode, []) if d == direction), None)


def _fmt(v: float | None, top: float) -> str:
    return f'none up to {top:g} m/s' if v is None else f'{v:.2f} m/s'


def _zeta(st: Study, name: str, mode: str, lo: float, hi: float, overrides: Overrides = None,
          variant: str = 'simplified') -> float:
    """Mean damping ratio of a mode over [lo, hi] m/s (nan when absent)."""
    v, z = st.series(name, variant, mode, overrides=overrides)
    if v is None or z is None:
        return float('nan')
    sel = _in(v, lo, hi)
    return float(np.nanmean(-z.real[sel] / np.abs(z[sel])))


def _present(st: Study, name: str, variant: str, mode: str, overrides: Overrides = None
             ) -> tuple[NDArray[np.float64], NDArray[np.complex128]]:
    """(speeds, eigenvalues) of a mode a check needs; ValueError when the sweep never has it.

    (The robustness study counts a sample whose check raises ValueError as not evaluable.)
    """
    v, z = st.series(name, variant, mode, overrides=overrides)
    if v is None or z is None:
        raise ValueError(f'{name} {variant}: no {mode} at any speed of the sweep; the check '
                         'needs it')
    return v, z


def c1_weave_3w(st: Study, variant: str) -> ClaimRow:
    """C1: the three-wheeler weave is stable over the examined range (stated), low speed apart."""
    v, z = _present(st, 'mp3', variant, 'weave')
    lo, hi = C1_RANGE
    sel = _in(v, lo, hi)
    worst = float(np.nanmax(z.real[sel]))
    below = _first(st.crossings('mp3', variant), 'weave', 'stabilising')
    low = float(np.nanmax(z.real[v < lo])) if np.any(v < lo) else float('nan')
    return _row('C1', 'Three-wheeler weave is stable over the whole examined speed range.',
                'largest real part of the mp3 weave', C1_RANGE, '< 0 1/s',
                f'{worst:+.3f} 1/s', worst < 0,
                note=f'Low-speed weave reported separately: below {lo:g} m/s its largest real '
                     f'part is {low:+.2f} 1/s; it becomes stable at '
                     f'{_fmt(below, v[-1])} (a free-steering vehicle ridden hands-off).')


def c2_weave_2w(st: Study, variant: str) -> ClaimRow:
    """C2: the two-wheeler weave becomes unstable at about 40 m/s.

    Examples
    --------
    One row of the table, on the quick study's grid (1-49 m/s every 2 m/s):

    >>> import tempfile
    >>> tmp = tempfile.TemporaryDirectory()
    >>> st = Study(tmp.name, quick=True, compiled=False, log=lambda msg: None)
    >>> row = c2_weave_2w(st, 'simplified')
    >>> row['quantity'], row['speed_range'], row['threshold']
    ('speed where the scooter_2w weave destabilises', '1-49 m/s', '30-50 m/s')
    >>> row['ours'], row['holds'], row['verdict']
    ('none up to 49 m/s', False, 'does not hold')
    >>> tmp.cleanup()
    """
    v2 = _first(st.crossings('scooter_2w', variant), 'weave')
    top = st.speeds(math.inf)[-1]
    return _row('C2', 'The two-wheeler weave becomes unstable at about 40 m/s.',
                'speed where the scooter_2w weave destabilises',
                (1.0, top), '30-50 m/s', _fmt(v2, top), v2 is not None and 30 <= v2 <= 50)


def c3_wobble_lower(st: Study, variant: str) -> ClaimRow:
    """C3: the three-wheeler wobble destabilises at a lower speed (or is less damped)."""
    top = st.speeds(math.inf)[-1]
    v3 = _first(st.crossings('mp3', variant), 'wobble')
    v2 = _first(st.crossings('scooter_2w', variant), 'wobble')
    claim = "Three-wheeler wobble becomes unstable at a lower speed than the two-wheeler's."
    if v3 is not None or v2 is not None:
        return _row('C3', claim, 'speed where each wobble destabilises', (1.0, top),
                    'mp3 < scooter_2w', f'mp3 {_fmt(v3, top)}, scooter_2w {_fmt(v2, top)}',
                    v3 is not None and (v2 is None or v3 < v2))
    z3, z2 = (_zeta(st, n, 'wobble', *ZETA_RANGE, variant=variant)
              for n in ('mp3', 'scooter_2w'))
    return _row('C3', claim, 'mean wobble damping ratio (neither wobble goes unstable)',
                ZETA_RANGE, 'mp3 < scooter_2w', f'mp3 {z3:.3f}, scooter_2w {z2:.3f}', z3 < z2)


def c4_wobble_frequency(st: Study, variant: str) -> ClaimRow:
    """C4: above 20 m/s the three-wheeler wobble has a somewhat higher frequency."""
    v, z3 = _present(st, 'mp3', variant, 'wobble')
    _v, z2 = _present(st, 'scooter_2w', variant, 'wobble')
    sel = _in(v, 20.0, v[-1])
    diff = (z3.imag[sel] - z2.imag[sel]) / (2 * math.pi)
    return _row('C4', 'Above 20 m/s the three-wheeler wobble has a somewhat higher frequency.',
                'smallest wobble frequency difference mp3 - scooter_2w', (20.0, v[-1]),
                '> 0 Hz', f'{np.nanmin(diff):+.2f} Hz (median {np.nanmedian(diff):+.2f} Hz)',
                np.nanmin(diff) > 0)


def c5_damped_wobble(st: Study, variant: str) -> ClaimRow:
    """C5: with doubled steering damping the three-wheeler wobble is like the two-wheeler's."""
    top = st.speeds(math.inf)[-1]
    claim = ("With doubled steering damping the three-wheeler wobble becomes like the "
             "two-wheeler's (no wobble seen in tests at 30-40 m/s).")
    c1x, c2x = st.crossings('mp3', variant), st.crossings('mp3', variant, overrides=DAMPED)
    v1, v2x = _first(c1x, 'wobble'), _first(c2x, 'wobble')
    vs = _first(st.crossings('scooter_2w', variant), 'wobble')
    if v1 is not None and v2x is not None and vs is not None:    # speeds exist for all three
        return _row('C5', claim, 'speed where each wobble destabilises', (1.0, top),
                    'mp3 2x later than mp3 1x, and beyond 40 m/s',
                    f'mp3 1x {_fmt(v1, top)}, 2x {_fmt(v2x, top)}; scooter_2w {_fmt(vs, top)}',
                    v2x > 40 and v2x > v1)
    z1, z2, zs = (_zeta(st, n, 'wobble', *ZETA_RANGE, overrides=o, variant=variant)
                  for n, o in (('mp3', None), ('mp3', DAMPED), ('scooter_2w', None)))
    return _row('C5', claim, 'mean wobble damping ratio (not every wobble goes unstable up '
                f'to {top:g} m/s: mp3 1x {_fmt(v1, top)}, 2x {_fmt(v2x, top)}, scooter_2w '
                f'{_fmt(vs, top)})', ZETA_RANGE,
                '|mp3 2x - scooter_2w| < |mp3 1x - scooter_2w|',
                f'mp3 1x {z1:.3f}, mp3 2x {z2:.3f}, scooter_2w {zs:.3f}',
                abs(z2 - zs) < abs(z1 - zs))


def c6_damping_weave(st: Study, variant: str) -> ClaimRow:
    """C6: steering damping barely changes weave; it mainly affects wobble."""
    out = {}
    for mode in ('weave', 'wobble'):
        v, a = _present(st, 'mp3', variant, mode)
        _v, b = _present(st, 'mp3', variant, mode, overrides=DAMPED)
        sel = _in(v, *C1_RANGE)
        out[mode] = float(np.nanmax(np.abs(a[sel] - b[sel])))
    return _row('C6', 'Steering damping barely changes weave; it mainly affects wobble.',
                'largest eigenvalue change of the mp3 mode with 2x steering damping',
                C1_RANGE, 'weave < wobble', f'weave {out["weave"]:.3f} 1/s, wobble '
                f'{out["wobble"]:.3f} 1/s', out['weave'] < out['wobble'])


def c7_damped_frequencies(st: Study, variant: str) -> ClaimRow:
    """C7: with doubled damping the wobble frequencies of the two vehicles become similar."""
    diffs = []
    for ov in (None, DAMPED):
        v, a = _present(st, 'mp3', variant, 'wobble', overrides=ov)
        _v, b = _present(st, 'scooter_2w', variant, 'wobble')
        sel = _in(v, *ZETA_RANGE)
        diffs.append(float(np.nanmean(np.abs(a.imag[sel] - b.imag[sel]))) / (2 * math.pi))
    return _row('C7', 'With doubled steering damping the wobble frequencies of the two vehicles '
                'become very similar.', 'mean |wobble frequency mp3 - scooter_2w|', ZETA_RANGE,
                '2x below half of 1x', f'1x {diffs[0]:.3f} Hz, 2x {diffs[1]:.3f} Hz',
                diffs[1] < 0.5 * diffs[0])


def c_turns(st: Study, variant: str, radius: float, close: bool) -> ClaimRow:
    """C8/C9: in turns the two vehicles' eigenvalues are close (R = 13 m) or differ (100 m)."""
    a, b = st.eigen('mp3', variant, radius), st.eigen('scooter_2w', variant, radius)
    dist: list[float] = []
    for mode in ('capsize', 'weave', 'wobble'):
        sa, sb = a.mode_series(mode), b.mode_series(mode)
        both = np.isfinite(sa) & np.isfinite(sb)     # where both vehicles have the mode
        dist.extend(np.abs(sa - sb)[both] / np.maximum(1.0, np.abs(sb[both])))
    d = float(np.median(dist)) if dist else float('nan')
    claim = (f'At R = {radius:g} m the eigenvalues of the two vehicles are '
             + ('close (low speed).' if close else 'different (high speed, gyroscopic '
                'effects).'))
    return _row('C8' if close else 'C9', claim,
                'median relative distance of the capsize, weave and wobble modes',
                (a.speeds[0], a.speeds[-1]), '< 0.25' if close else '>= 0.1', f'{d:.2f}',
                d < 0.25 if close else d >= 0.1)


def conclusions(st: Study, variant: str = 'simplified') -> list[ClaimRow]:
    """All checks, in the paper's order."""
    return [c1_weave_3w(st, variant), c2_weave_2w(st, variant), c3_wobble_lower(st, variant),
            c4_wobble_frequency(st, variant), c5_damped_wobble(st, variant),
            c6_damping_weave(st, variant), c7_damped_frequencies(st, variant),
            c_turns(st, variant, 13.0, True), c_turns(st, variant, 100.0, False)]
