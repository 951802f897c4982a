# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The calibration problem: variables, data maps, and one evaluation of margins and gradients.

Variables are the study's parameter columns (:func:`mp3_analysis.robustness.space.build_space`:
a part the two vehicles share is one column, so the pair moves together), range-normalised
u = (x - low) / (high - low) in [0, 1]. Plausibility is the distance |u - u0| from the nominal.
One evaluation runs the three straight-running sweeps (mp3, mp3 with 2x steering damping,
scooter_2w) on the calibration grid, the margins (:mod:`.margins`), and the margins' exact
gradients: d margin / du = sum over the series elements of the margin's partials times
d lambda / dp (:mod:`mp3_analysis.sensitivity.exact`) times dp / du (the data map, affine,
computed once).
"""

import math
from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_analysis.calibration.margins import MARGINS, MODELS, margin_partials
from mp3_analysis.robustness import space
from mp3_analysis.sensitivity.exact import eigenpair, eigenvalue_derivatives, trim_derivatives
from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.errors import InputError
from mp3_sim.model import Model
from mp3_sim.tyre_adapter import load_vehicle_tyres
from mp3_sim.trim import TrimResult
from mp3_sim.vehicle_params import Vehicle, load_vehicle

Vector = NDArray[np.float64]
#: The series a margin reads: (calibration model, mode) -> eigenvalue per grid speed.
Series = dict[tuple[str, str], NDArray[np.complex128]]

VEHICLES = ('mp3', 'scooter_2w')
GRID = tuple(float(v) for v in np.arange(6.0, 50.0 + 1e-9, 2.0))
MODES = ('weave', 'wobble')
DAMPED = ['steering_damping=2x']


class Problem:
    """Margins and gradients of the chosen claims over the chosen parameter columns."""

    def __init__(self, claims: Sequence[str], names: Sequence[str] | None = None,
                 compiled: bool | Literal['auto'] = 'auto',
                 grid: Sequence[float] = GRID) -> None:
        """Set up the variables (``names``: columns or keys, default every ranged one)."""
        unknown = [c for c in claims if c not in MARGINS]
        if unknown:
            raise InputError(f'--claims: cannot constrain {unknown[0]} (known: '
                             f'{", ".join(MARGINS)}; C8, C9 are checked at the result)')
        self.claims = list(claims)
        self.base = {n: load_vehicle(n) for n in VEHICLES}
        self.params = space.build_space(list(self.base.values()), names)
        self.low = np.array([p.low for p in self.params])
        self.width = np.array([p.high - p.low for p in self.params])
        self.u0 = (np.array([p.nominal for p in self.params]) - self.low) / self.width
        self.compiled = compiled
        self.grid = np.array(grid)
        self.evaluations = 0
        self._dp = {m: self._data_map(m) for m in MODELS}

    # ---- variables and vehicles ----------------------------------------------------------
    def values(self, u: ArrayLike) -> Vector:
        """Physical parameter values of the normalised point ``u``."""
        return self.low + self.width * np.asarray(u, float)

    def overrides(self, u: ArrayLike) -> dict[str, dict[str, float]]:
        """{vehicle: {key: value}} of the point ``u``."""
        return space.overrides(self.params, self.values(u), list(VEHICLES))

    def vehicle(self, model: str, u: ArrayLike) -> Vehicle:
        """Return the loaded vehicle of calibration model ``model`` at ``u``."""
        name = 'mp3' if model.startswith('mp3') else model
        vehicle = self.base[name].with_overrides(self.overrides(u)[name])
        return vehicle.with_overrides(DAMPED) if model == 'mp3_2x' else vehicle

    def _p(self, model: str, u: ArrayLike) -> Vector:
        vehicle = self.vehicle(model, u)
        probe = Model(vehicle, 'simplified', compiled=False)
        return np.asarray(probe.definition.param.values(vehicle, load_vehicle_tyres(vehicle)),
                          float)

    def _data_map(self, model: str, h: float = 1e-3) -> Vector:
        """dp/du (np, D) at the nominal: central differences of the affine data map."""
        cols = []
        for j in range(len(self.params)):
            up, down = self.u0.copy(), self.u0.copy()
            up[j] += h
            down[j] -= h
            cols.append((self._p(model, up) - self._p(model, down)) / (2 * h))
        return np.array(cols).T

    # ---- one evaluation ------------------------------------------------------------------
    def sweeps(self, u: ArrayLike) -> dict[str, EigenSweep]:
        """EigenSweep of each calibration model at ``u`` (straight running)."""
        return {m: EigenSweep(Model(self.vehicle(m, u), 'simplified', compiled=self.compiled),
                              self.grid) for m in MODELS}

    def evaluate(self, u: ArrayLike) -> tuple[dict[str, float], dict[str, Vector]]:
        """Margins (name -> value) and gradients (name -> (D,)) of the claims at ``u``."""
        self.evaluations += 1
        sweeps = self.sweeps(u)
        series: Series = {}
        for m, sw in sweeps.items():
            for mode in MODES:
                s = sw.mode_series(mode)
                if s is None:
                    raise InputError(f'calibration: no {mode} branch for {m} at this point')
                series[(m, mode)] = s
        values: dict[str, float] = {}
        grads: dict[str, Vector] = {}
        cache: dict[tuple[Any, ...], Any] = {}
        for cid in self.claims:
            for name, fn, _unit, _buffer in MARGINS[cid]:
                value, partials = margin_partials(fn, self.grid, series, list(series))
                values[name] = float(value)
                grads[name] = self._gradient(sweeps, series, partials, cache)
        return values, grads

    def _gradient(self, sweeps: dict[str, EigenSweep], series: Series,
                  partials: dict[tuple[str, str], tuple[Vector, Vector]],
                  cache: dict[tuple[Any, ...], Any]) -> Vector:
        grad = np.zeros(len(self.params))
        for (m, mode), (d_re, d_im) in partials.items():
            for k in np.flatnonzero(np.abs(d_re) + np.abs(d_im) > 0):
                d_lam = self._d_lambda(sweeps[m], m, series[(m, mode)][k], int(k), cache)
                grad += d_re[k] * d_lam.real + d_im[k] * d_lam.imag
        return grad

    def _d_lambda(self, sweep: EigenSweep, m: str, value: complex, k: int,
                  cache: dict[tuple[Any, ...], Any]) -> NDArray[np.complex128]:
        """Return d lambda/du (D,), complex, of eigenvalue ``value`` at grid speed k of ``m``."""
        key = (m, k, complex(value))
        if key not in cache:
            trim: TrimResult = sweep.trims[k]
            if (m, k) not in cache:
                cache[(m, k)] = (trim.linearize()[0], trim_derivatives(trim))
            a, moves = cache[(m, k)]
            pair = eigenpair(a, value)
            d_p = eigenvalue_derivatives(trim, pair, moves)[0]
            cache[key] = d_p @ self._dp[m]
        out: NDArray[np.complex128] = cache[key]
        return out

    def distance(self, u: ArrayLike) -> float:
        """Range-normalised distance |u - u0| of ``u`` from the nominal pair."""
        return float(math.sqrt(np.sum((np.asarray(u) - self.u0) ** 2)))
