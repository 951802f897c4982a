# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The conclusions as margins of the eigenvalue series (>= 0 where the conclusion holds).

Each margin is an explicit function of the named branches' eigenvalues on the calibration grid
(``series[(model, mode)]``: complex, im >= 0, one per grid speed): the quantity of the claims
table (:mod:`mp3_analysis.study.claims`) with its test moved to zero. C2 (the two-wheeler weave
destabilises in 30-50 m/s) is two smooth margins: stable at 30, unstable at 50 m/s. C8 and C9
(steady turns) are not margins here: calibrate checks them with the study's own test at the
result. ``BUFFER`` keeps the optimum slightly inside each margin, so that the study's finer
grid agrees.
"""

import math
from collections.abc import Callable, Mapping, Sequence

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.study import claims as study

Speeds = NDArray[np.float64]
#: (calibration model, mode) -> eigenvalue (im >= 0) per grid speed
Series = Mapping[tuple[str, str], NDArray[np.complex128]]
Margin = Callable[[Speeds, Series], float]

MODELS = ('mp3', 'mp3_2x', 'scooter_2w')
C1, ZETA = study.C1_RANGE, study.ZETA_RANGE
#: Claims calibrate can constrain; C8, C9 are verified at the result only.
CONSTRAINED = ('C1', 'C2', 'C3', 'C4', 'C5', 'C6', 'C7')
ALL_CLAIMS = CONSTRAINED + ('C8', 'C9')


def _sel(speeds: Speeds, lo: float, hi: float) -> NDArray[np.bool_]:
    return (speeds >= lo - 1e-9) & (speeds <= hi + 1e-9)


def _zeta(z: NDArray[np.complex128]) -> NDArray[np.float64]:
    out: NDArray[np.float64] = -z.real / np.abs(z)
    return out


def _at(speeds: Speeds, z: NDArray[np.complex128], v: float) -> complex:
    return complex(z[int(np.argmin(np.abs(speeds - v)))])


def _c2_stable(v: Speeds, s: Series) -> float:
    return -_at(v, s[('scooter_2w', 'weave')], 30.0).real


def _c2_unstable(v: Speeds, s: Series) -> float:
    return _at(v, s[('scooter_2w', 'weave')], 50.0).real


def _c3(v: Speeds, s: Series) -> float:
    k = _sel(v, *ZETA)
    return float(np.mean(_zeta(s[('scooter_2w', 'wobble')][k]))
                 - np.mean(_zeta(s[('mp3', 'wobble')][k])))


def _c4(v: Speeds, s: Series) -> float:
    k = _sel(v, 20.0, v[-1])
    return float(np.min(s[('mp3', 'wobble')][k].imag - s[('scooter_2w', 'wobble')][k].imag)
                 / (2 * math.pi))


def _c5(v: Speeds, s: Series) -> float:
    k = _sel(v, *ZETA)
    z1, z2, zs = (float(np.mean(_zeta(s[(m, 'wobble')][k]))) for m in MODELS)
    return abs(z1 - zs) - abs(z2 - zs)


def _c6(v: Speeds, s: Series) -> float:
    k = _sel(v, *C1)
    change = {mode: float(np.max(np.abs(s[('mp3', mode)][k] - s[('mp3_2x', mode)][k])))
              for mode in ('weave', 'wobble')}
    return change['wobble'] - change['weave']


def _c7(v: Speeds, s: Series) -> float:
    k = _sel(v, *ZETA)
    gap = [float(np.mean(np.abs(s[(m, 'wobble')][k].imag - s[('scooter_2w', 'wobble')][k].imag)))
           / (2 * math.pi) for m in ('mp3', 'mp3_2x')]
    return 0.5 * gap[0] - gap[1]


#: claim -> [(margin name, function(speeds, series), unit, buffer)]
MARGINS: dict[str, list[tuple[str, Margin, str, float]]] = {
    'C1': [('C1', lambda v, s: -float(np.max(s[('mp3', 'weave')][_sel(v, *C1)].real)),
            '1/s', 0.05)],
    'C2': [('C2.stable_at_30', _c2_stable, '1/s', 0.05),
           ('C2.unstable_at_50', _c2_unstable, '1/s', 0.05)],
    'C3': [('C3', _c3, '-', 0.002)],
    'C4': [('C4', _c4, 'Hz', 0.05)],
    'C5': [('C5', _c5, '-', 0.002)],
    'C6': [('C6', _c6, '1/s', 0.05)],
    'C7': [('C7', _c7, 'Hz', 0.02)],
}


def margin_partials(fn: Margin, speeds: Speeds, series: Series,
                    keys: Sequence[tuple[str, str]],
                    ) -> tuple[float, dict[tuple[str, str], tuple[NDArray[np.float64],
                                                                 NDArray[np.float64]]]]:
    """Value of margin ``fn`` and its partials d/d Re, d/d Im of every series element.

    The margin is an explicit, piecewise smooth formula of a few hundred numbers; its partials
    are central differences of that formula (not of the model), at the active branch of
    every max, min and |.|. Returns (value, {(model, mode): (d_re (n,), d_im (n,))}).
    """
    value = fn(speeds, series)
    out: dict[tuple[str, str], tuple[NDArray[np.float64], NDArray[np.float64]]] = {}
    for key in keys:
        z = series[key]
        d_re, d_im = np.zeros(z.size), np.zeros(z.size)
        for k in range(z.size):
            h = 1e-6 * max(1.0, abs(z[k]))
            for part, unit in ((d_re, 1.0), (d_im, 1j)):
                moved = dict(series)
                up, down = z.copy(), z.copy()
                up[k] += h * unit
                down[k] -= h * unit
                moved[key] = up
                f_up = fn(speeds, moved)
                moved[key] = down
                part[k] = (f_up - fn(speeds, moved)) / (2 * h)
        out[key] = (d_re, d_im)
    return value, out
