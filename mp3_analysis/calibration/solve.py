# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Find the nearest pair obeying the claims: SLSQP on exact gradients, then the study's verdict.

minimise |u - u0|^2 subject to margin_i(u) >= buffer_i, 0 <= u <= 1 (scipy's SLSQP: a
sequential quadratic program, gradient-based; the objective's gradient is 2 (u - u0), the
margins' are exact, :mod:`.problem`). Multi-start: further starts from random points of the
box (seeded), on Dask when a client is given. The result is judged by the study's own checks
(:func:`mp3_analysis.robustness.metrics.evaluate` on the study's grid), not by the margins.

Where a claim cannot be met, the report names the bounds that bind (variables at a bound whose
margin gradient points outward) and, to first order, how far past them (in range units) the
margin would reach zero: |margin| / |gradient over the binding variables|.
"""

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize

from mp3_analysis.calibration.margins import MARGINS
from mp3_analysis.calibration.problem import Problem
from mp3_analysis.robustness import metrics
from mp3_sim.codegen import compiler

BOUND_TOL = 1e-6
#: A variable that moved less than this (range units) is reset to its nominal.
SNAP = 1e-4
#: Share of a gradient's largest component below which a component does not count.
SIGNIFICANT = 1e-3


class _Cached:
    """One evaluation per point for SLSQP's separate objective/constraint calls."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        self.u: NDArray[np.float64] | None = None
        self.out: Any = None

    def __call__(self, u: ArrayLike) -> tuple[dict[str, float], dict[str, NDArray[np.float64]]]:
        if self.u is None or not np.array_equal(u, self.u):
            self.u, self.out = np.array(u, float), self.problem.evaluate(u)
        out: tuple[dict[str, float], dict[str, NDArray[np.float64]]] = self.out
        return out


def _constraints(problem: Problem, cached: _Cached) -> list[dict[str, Any]]:
    cons = []
    for cid in problem.claims:
        for name, _fn, _unit, buffer in MARGINS[cid]:
            cons.append({'type': 'ineq',
                         'fun': lambda u, n=name, b=buffer: cached(u)[0][n] - b,
                         'jac': lambda u, n=name: cached(u)[1][n]})
    return cons


def solve_from(problem: Problem, start: ArrayLike, max_iter: int = 30,
               box: tuple[float, float] = (0.0, 1.0)) -> dict[str, Any]:
    """SLSQP from ``start`` (normalised); return a dict with the point and its margins.

    ``box``: the bounds of every normalised variable, (0, 1) = the ranges; a wider box (e.g.
    (-0.5, 1.5)) finds the nearest point past the ranges where they bind.
    """
    cached = _Cached(problem)
    before = problem.evaluations
    res = minimize(lambda u: float(np.sum((u - problem.u0) ** 2)), np.asarray(start, float),
                   jac=lambda u: 2 * (u - problem.u0), method='SLSQP',
                   bounds=[box] * len(problem.u0),
                   constraints=_constraints(problem, cached),
                   options={'maxiter': max_iter, 'ftol': 1e-6})
    u = np.clip(res.x, *box)
    # moves below SNAP of a range are the optimiser's noise: those numbers stay as they were
    u = np.where(np.abs(u - problem.u0) <= SNAP, problem.u0, u)
    margins, grads = cached(u)
    return {'u': u, 'margins': margins, 'gradients': grads, 'success': bool(res.success),
            'message': str(res.message), 'iterations': int(res.nit),
            'evaluations': problem.evaluations - before,
            'distance': problem.distance(u)}


def binding(problem: Problem, result: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """Per violated margin: the bounds that bind, and whether free directions remain.

    A variable binds when it sits at a bound and the margin's gradient there points out of
    the box (by more than SIGNIFICANT of the gradient's largest component). When the rest of
    the gradient (the free directions) is still significant, the optimiser stopped before the
    margin was exhausted (``free``: the claim is not shown infeasible); otherwise the margin
    would reach zero, to first order, |margin| / |gradient over the binding variables| range
    units past the bounds (``past_bounds``).
    """
    out: dict[str, dict[str, Any]] = {}
    u = result['u']
    at_low, at_high = u <= BOUND_TOL, u >= 1 - BOUND_TOL
    for name, value in result['margins'].items():
        if value >= 0:
            continue
        g = result['gradients'][name]
        big = np.abs(g) >= SIGNIFICANT * max(np.abs(g).max(), 1e-300)
        # raising the margin needs u_j to grow where g_j > 0, to shrink where g_j < 0
        outward = ((at_high & (g > 0)) | (at_low & (g < 0))) & big
        blocked = norm = float(np.linalg.norm(g[outward]))
        free = float(np.linalg.norm(g[~outward & big]))
        order = np.flatnonzero(outward)[np.argsort(-np.abs(g[outward]))]
        out[name] = {'bounds': [(problem.params[j].name, 'high' if at_high[j] else 'low',
                                 float(g[j])) for j in order],
                     'free': free > SIGNIFICANT * max(blocked, free),
                     'past_bounds': (-value / norm) if norm > 0 and free <= SIGNIFICANT * norm
                     else None}
    return out


def study_verdict(problem: Problem, u: ArrayLike, variant: str = 'simplified',
                  ) -> tuple[dict[str, bool | None], dict[str, Any]]:
    """Return the study checks C1-C9 at ``u`` (its grid): {claim: holds or None}."""
    compiled = problem.compiled is True or (problem.compiled == 'auto'
                                            and compiler() is not None)
    found = metrics.evaluate(problem.overrides(u), variant, metrics.Grid(), compiled=compiled)
    return {cid: found.get(f'holds_{cid}') for cid, _c, _n in metrics.CLAIMS}, found


def starts(problem: Problem, count: int, seed: int) -> list[NDArray[np.float64]]:
    """Return the nominal, then ``count - 1`` uniform random points of the box (seeded)."""
    rng = np.random.default_rng(seed)
    return [problem.u0] + [rng.random(problem.u0.size) for _ in range(count - 1)]


def _margin_callbacks(problem: Problem, cached: _Cached) -> Any:
    """Return the margins minus their buffers as a CasADi Callback with the exact Jacobian."""
    import casadi as ca
    names = [(n, b) for cid in problem.claims for n, _fn, _u, b in MARGINS[cid]]
    size = len(problem.u0)

    class Jacobian(ca.Callback):
        def __init__(self) -> None:
            ca.Callback.__init__(self)
            self.construct('margin_jacobian', {})

        def get_n_in(self) -> int:
            return 2

        def get_sparsity_in(self, i: int) -> Any:
            return ca.Sparsity.dense(size, 1) if i == 0 else ca.Sparsity.dense(len(names), 1)

        def get_sparsity_out(self, i: int) -> Any:
            return ca.Sparsity.dense(len(names), size)

        def eval(self, arg: Any) -> list[Any]:
            grads = cached(np.asarray(arg[0]).ravel())[1]
            return [ca.DM(np.array([grads[n] for n, _b in names]))]

    class Margins(ca.Callback):
        def __init__(self) -> None:
            ca.Callback.__init__(self)
            self.jac: Any = None
            self.construct('margins', {})

        def get_sparsity_in(self, i: int) -> Any:
            return ca.Sparsity.dense(size, 1)

        def get_sparsity_out(self, i: int) -> Any:
            return ca.Sparsity.dense(len(names), 1)

        def eval(self, arg: Any) -> list[Any]:
            values = cached(np.asarray(arg[0]).ravel())[0]
            return [ca.DM([values[n] - b for n, b in names])]

        def has_jacobian(self) -> bool:
            return True

        def get_jacobian(self, name: str, inames: Any, onames: Any, opts: Any) -> Any:
            self.jac = Jacobian()
            u, out = ca.MX.sym('u', size), ca.MX.sym('out', len(names))
            return ca.Function(name, [u, out], [self.jac(u, out)], inames, onames, opts)
    return Margins()


def solve_ipopt(problem: Problem, start: ArrayLike, max_iter: int = 30) -> dict[str, Any]:
    """IPOPT (CasADi's nlpsol) on the same problem as :func:`solve_from`, for comparison.

    The margins enter as a Callback with the exact Jacobian; the Hessian of the Lagrangian is
    IPOPT's limited-memory (L-BFGS) approximation, as the margins have no second derivatives
    here. Returns the same dict as :func:`solve_from`.
    """
    import casadi as ca
    cached = _Cached(problem)
    before = problem.evaluations
    margins = _margin_callbacks(problem, cached)
    u = ca.MX.sym('u', len(problem.u0))
    nlp = {'x': u, 'f': ca.sumsqr(u - problem.u0), 'g': margins(u)}
    solver = ca.nlpsol('calibrate', 'ipopt', nlp, {
        'ipopt.hessian_approximation': 'limited-memory', 'ipopt.max_iter': max_iter,
        'ipopt.print_level': 0, 'print_time': False, 'ipopt.tol': 1e-6})
    sol = solver(x0=np.asarray(start, float), lbx=0.0, ubx=1.0, lbg=0.0, ubg=np.inf)
    stats = solver.stats()
    x = np.clip(np.asarray(sol['x']).ravel(), 0.0, 1.0)
    x = np.where(np.abs(x - problem.u0) <= SNAP, problem.u0, x)
    values, grads = cached(x)
    return {'u': x, 'margins': values, 'gradients': grads, 'success': bool(stats['success']),
            'message': str(stats['return_status']), 'iterations': int(stats['iter_count']),
            'evaluations': problem.evaluations - before, 'distance': problem.distance(x)}
