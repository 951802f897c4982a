# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Pseudo-arclength continuation of periodic orbits in the parameter, with fold detection.

Each point solves one sparse Newton system: the collocation equations (:mod:`.collocation`),
Doedel's integral phase condition against the previous orbit, ``int <Y - Y_prev, f_prev> ds =
0``, and either the parameter fixed (the first two points) or the pseudo-arclength condition
``<v - v_prev, t>_S = ds`` along the secant tangent t (Keller 1977; Doedel et al. AUTO), so that
the branch passes folds, where the parameter turns back. ``<.,.>_S`` scales every state by its
amplitude on the first orbit and the parameter and period by the caller's scales, so that
``ds`` measures relative change. A fold is where the parameter's increment changes sign; its
value is the vertex of the parabola through the three points around it (in arclength).
Stability: the Floquet multipliers (eigenvalues of the monodromy) besides the trivial one
nearest 1; the cycle is stable when all lie inside the unit circle.
"""

from collections.abc import Callable
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike
from scipy.sparse.linalg import splu

from mp3_analysis.nonlinear.collocation import Collocation
from mp3_analysis.nonlinear.forms import FormsAt
from mp3_analysis.nonlinear.hopf import HopfCharacter
from mp3_sim.errors import InputError


class OrbitPoint(NamedTuple):
    """One periodic orbit of the branch."""

    a: float                    #: parameter
    period: float               #: period T
    v: np.ndarray               #: collocation unknowns (:class:`.collocation.Collocation`)
    multipliers: np.ndarray     #: nontrivial Floquet multipliers (n - 1,), by modulus
    stable: bool                #: all nontrivial multipliers inside the unit circle
    iterations: int             #: Newton iterations of this point
    residual: float             #: max |residual| at convergence


class Fold(NamedTuple):
    """A fold (limit point) of the branch: where the parameter turns back."""

    a: float                    #: parameter at the fold (parabola vertex)
    nearest: int                #: index of the branch point nearest the fold
    v: np.ndarray               #: unknowns at the vertex (the same parabola, for any output)


def floquet(monodromy: np.ndarray) -> tuple[np.ndarray, complex]:
    """Nontrivial Floquet multipliers (sorted by decreasing modulus) and the trivial one."""
    mu = np.linalg.eigvals(monodromy)
    k = int(np.argmin(np.abs(mu - 1.0)))
    rest = np.delete(mu, k)
    return rest[np.argsort(-np.abs(rest))], mu[k]


class Continuation:
    """Newton corrections and the pseudo-arclength walk of one collocation problem.

    ``scales`` (n,): state scales of the arclength metric; ``a_scale``, ``T_scale``: those of
    the parameter and the period. Newton converges when the scaled step is below ``tol`` and
    the largest residual below ``res_tol`` (in the units of the equations).
    """

    def __init__(self, col: Collocation, scales: ArrayLike, a_scale: float = 1.0,
                 T_scale: float = 1.0, tol: float = 1e-10, res_tol: float = 1e-10,
                 max_iter: int = 12):
        """Fix the problem and the metric."""
        self.col = col
        self.tol, self.res_tol, self.max_iter = tol, res_tol, max_iter
        metric = np.zeros(col.size)
        per_state = 1.0 / np.maximum(np.asarray(scales, float), 1e-12)
        metric[col.iY] = per_state[None, None, :] / np.sqrt(col.iY.size / col.n)
        metric[col.iT] = 1.0 / T_scale
        metric[col.ia] = 1.0 / a_scale
        self.metric = metric

    def correct(self, v: np.ndarray, v_prev: np.ndarray, last_row: np.ndarray,
                last_value: float) -> tuple[np.ndarray, int, float] | None:
        """Newton on [collocation; phase; last_row . v = last_value] from v: (v, its, res)."""
        col = self.col
        pts_prev = col.evaluate(v_prev)
        phase = col.phase_row(v_prev, pts_prev)
        phase_value = float(phase @ v_prev)
        for it in range(1, self.max_iter + 1):
            pts = col.evaluate(v)
            res = np.concatenate([col.residual(v, pts), [phase @ v - phase_value,
                                                         last_row @ v - last_value]])
            if not np.all(np.isfinite(res)):
                return None
            jac = sp.vstack([col.jacobian(v, pts), sp.csr_matrix(phase),
                             sp.csr_matrix(last_row)]).tocsc()
            try:
                step = splu(jac).solve(-res)
            except RuntimeError:               # singular: SuperLU's 'exactly singular'
                return None
            v = v + step
            scaled = np.max(np.abs(step * self.metric))
            if scaled < self.tol and np.max(np.abs(res)) < self.res_tol:
                res = self.col.residual(v)
                return v, it, float(np.max(np.abs(res)))
        return None

    def at_parameter(self, v_guess: np.ndarray, a: float) -> OrbitPoint | None:
        """Solve the orbit at fixed parameter a from v_guess (phase against the guess)."""
        row = np.zeros(self.col.size)
        row[self.col.ia] = 1.0
        v_guess = v_guess.copy()
        v_guess[self.col.ia] = a
        out = self.correct(v_guess, v_guess, row, a)
        return self._point(*out) if out else None

    def _point(self, v: np.ndarray, its: int, res: float) -> OrbitPoint:
        mu, _trivial = floquet(self.col.monodromy(v))
        _Y, _W, T, a = self.col.unpack(v)
        return OrbitPoint(a, T, v, mu, bool(np.all(np.abs(mu) < 1.0)), its, res)

    def walk(self, first: OrbitPoint, second: OrbitPoint, n_points: int, ds_max: float,
             keep_going: Callable[[OrbitPoint], bool] = lambda p: True,
             ds: float | None = None) -> list[OrbitPoint]:
        """Pseudo-arclength continuation from two orbits; up to n_points in all.

        The step starts at the distance of the two orbits, grows 1.5x after an easy point
        (<= 4 iterations) up to ``ds_max``, and halves after a failure (at most 8 times in a
        row). ``keep_going(point)`` False stops the walk after that point. ``ds`` overrides
        the first step.
        """
        out = [first, second]
        ds = ds or self._distance(first.v, second.v)
        if ds == 0:
            raise InputError('continuation: the two starting orbits are identical')
        ds_max = max(ds_max, ds)
        failures = 0
        while len(out) < n_points and keep_going(out[-1]):
            v0, v1 = out[-2].v, out[-1].v
            tangent = (v1 - v0) / self._distance(v0, v1)
            row = tangent * self.metric ** 2
            pred = v1 + ds * tangent
            got = self.correct(pred, v1, row, float(row @ v1) + ds)
            if got is None:
                failures += 1
                ds *= 0.5
                if failures > 8:
                    break
                continue
            failures = 0
            out.append(self._point(*got))
            if got[1] <= 4:
                ds = min(1.5 * ds, ds_max)
        return out

    def _distance(self, v0: np.ndarray, v1: np.ndarray) -> float:
        return float(np.linalg.norm((v1 - v0) * self.metric))


def _turns(points: list[OrbitPoint]) -> list[int]:
    """Return the indices k where the parameter increment changes sign at point k."""
    da = np.diff([p.a for p in points])
    return [k for k in range(1, len(da)) if da[k - 1] * da[k] < 0]


def _vertex(points: list[OrbitPoint], k: int,
            metric: np.ndarray) -> tuple[float, np.ndarray]:
    """Return (a, v) at the vertex of the parabola a(s) through points k - 1, k, k + 1.

    v: the unknowns interpolated on the same parabola in s (for outputs at the fold).
    """
    trio = points[k - 1:k + 2]
    s = np.array([0.0, np.linalg.norm((trio[1].v - trio[0].v) * metric), 0.0])
    s[2] = s[1] + np.linalg.norm((trio[2].v - trio[1].v) * metric)
    coef = np.polyfit(s - s[1], [p.a for p in trio], 2)
    top = -coef[1] / (2 * coef[0])
    weights = [np.prod([(top - (s[j] - s[1])) / (s[i] - s[j]) for j in range(3) if j != i])
               for i in range(3)]
    v = sum(w * p.v for w, p in zip(weights, trio))
    return float(np.polyval(coef, top)), v


def folds(points: list[OrbitPoint], metric: np.ndarray,
          cont: Continuation | None = None, levels: int = 2) -> list[Fold]:
    """Folds of a branch: sign changes of the parameter increment, refined by a parabola.

    The parabola's error is O(ds^2); with ``cont`` each fold is walked again from the point
    before it with steps 8x shorter, ``levels`` times (64x shorter steps: error 4000x smaller).
    """
    out = []
    for k in _turns(points):
        local, j = points, k
        for _ in range(levels if cont is not None and k >= 2 else 0):
            # from the point before the turn, along the secant that led to it, 8x shorter
            step = float(np.linalg.norm((local[j].v - local[j - 1].v) * metric)) / 8
            assert cont is not None
            fine = cont.walk(local[j - 2], local[j - 1], 40, step, ds=step,
                             keep_going=_stop_after_turn())
            turns = [i for i in _turns(fine) if i >= 2]
            if not turns:
                break
            local, j = fine, turns[0]
        a, v = _vertex(local, j, metric)
        out.append(Fold(a, k, v))
    return out


def _stop_after_turn(extra: int = 2) -> Callable[[OrbitPoint], bool]:
    """keep_going for :func:`folds`: False ``extra`` points after the parameter turns."""
    seen: list[OrbitPoint] = []

    def keep_going(point: OrbitPoint) -> bool:
        if not seen or seen[-1] is not point:      # a failed step shows the same point again
            seen.append(point)
        turned = _turns(seen)
        return not (turned and len(seen) - 1 - turned[0] >= extra)
    return keep_going


class HopfStart(NamedTuple):
    """The Hopf point a cycle branch starts from (see :mod:`.hopf`)."""

    y0: np.ndarray      #: equilibrium states (n,)
    w0: np.ndarray      #: its algebraic variables (m,)
    a0: float           #: parameter at the Hopf point
    at: FormsAt         #: the derivative forms there
    hopf: HopfCharacter  #: l1, dmu/da and the eigenvectors there


def predicted_orbit(col: Collocation, start: HopfStart, a: float) -> np.ndarray:
    """Collocation unknowns of the cycle the l1 law predicts at parameter a (first order).

    ``y(s) = y*(a) + 2 Re(z q e^{2 pi i s})`` with ``|z|^2 = -mu' (a - a0) / (omega l1)``,
    the equilibrium shifted by ``y*' (a - a0)`` and the algebraic variables by their lift.
    """
    h, at = start.hopf, start.at
    da = a - start.a0
    z2 = -h.dmu_da * da / (h.omega * h.l1)
    if not z2 > 0:
        raise InputError(f'no cycle is predicted at {a:g}: the l1 law puts it on the other '
                         'side of the Hopf point')
    dy = -np.linalg.solve(at.A, at.F_a) * da
    y_eq = start.y0 + dy
    w_eq = start.w0 + at.algebraic_shift(np.concatenate([dy, [da]])).real
    z = np.sqrt(z2)

    def orbit(s: np.ndarray) -> np.ndarray:
        return y_eq[None, :] + 2.0 * np.real(z * np.exp(2j * np.pi * s)[:, None] * h.q[None, :])

    def algebraic(y: np.ndarray) -> np.ndarray:
        if col.m == 0:
            return np.zeros((y.shape[0], 0))
        shift = np.array([at.algebraic_shift(np.concatenate([row - y_eq, [0.0]])).real
                          for row in y])
        return w_eq[None, :] + shift
    return col.guess(orbit, algebraic, 2 * np.pi / h.omega, a)


def branch_from_hopf(cont: Continuation, start: HopfStart, da: float, n_points: int,
                     ds_max: float, keep_going: Callable[[OrbitPoint], bool] = lambda p: True,
                     ) -> list[OrbitPoint]:
    """Cycles from the Hopf point: two at a0 + da and a0 + 2 da, then arclength.

    ``da`` must be on the side where the l1 law puts the cycle (:meth:`cycle_side`); it sets
    the first amplitude, so keep it small enough for the law to hold.
    """
    points = []
    for a in (start.a0 + da, start.a0 + 2 * da):
        got = cont.at_parameter(predicted_orbit(cont.col, start, a), a)
        if got is None:
            raise InputError(f'the cycle at {a:g} did not converge from the l1 prediction')
        points.append(got)
    return cont.walk(points[0], points[1], n_points, ds_max, keep_going)
