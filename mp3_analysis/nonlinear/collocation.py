# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Periodic orbits of a semi-explicit DAE by Gauss-Legendre collocation on finite elements.

The system is ``y' = f(y, w, a)``, ``0 = h(y, w, a)`` (:mod:`.forms`), the period T an unknown:
in the time s = t / T in [0, 1], ``dy/ds = T f``. The mesh has ``n_elements`` equal elements;
in each, y is the Lagrange polynomial of degree ``degree`` through the element's start and its
``degree`` Gauss-Legendre points, where the ODE and the algebraic equations are imposed
(Ascher, Mattheij & Russell, Numerical Solution of BVPs for ODEs, 1995, ch. 5; Doedel's AUTO
uses the same scheme; superconvergent, O(h^(2 degree)) at the mesh points). The last element
ends where the first starts (periodicity).

Unknowns ``v = [Y (N, d + 1, n), W (N, d, m), T, a]``. Equations: collocation (N d n),
algebraic (N d m), continuity (N n), then two scalar rows the caller chooses (phase condition
and a parameter or arclength condition, :mod:`.continuation`). The Jacobian is sparse and
assembled from the pointwise derivatives of f and h, which one mapped CasADi call evaluates at
every collocation point (exact AD); the Newton step is one sparse LU (SuperLU).

The monodromy matrix comes from the same blocks: element by element, the linearized
collocation equations map a perturbation of the element's start to its end; the product over
the elements is the discrete monodromy, whose eigenvalues are the Floquet multipliers.
"""

from collections.abc import Callable, Sequence
from typing import Any

import casadi as ca
import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike

#: f, h and their derivatives at the collocation points, by name (:func:`pointwise_from_phi`).
Points = dict[str, Any]
#: ``(yc (n, k), wc (m, k), a) -> Points``.
PointwiseFn = Callable[[np.ndarray, np.ndarray, float], Points]


def _lagrange(nodes: np.ndarray) -> tuple[list[np.poly1d], np.ndarray, np.ndarray]:
    """Basis data on ``nodes`` (d + 1,) in [0, 1]: polynomials, derivatives at the nodes, ends."""
    polys = []
    for r, tr in enumerate(nodes):
        p = np.poly1d([1.0])
        for k, tk in enumerate(nodes):
            if k != r:
                p = p * np.poly1d([1.0, -tk]) / (tr - tk)
        polys.append(p)
    deriv = np.array([[np.polyder(p)(t) for t in nodes[1:]] for p in polys])  # (d + 1, d)
    end = np.array([p(1.0) for p in polys])
    return polys, deriv, end


def blocks(arr: Any, rows: int, cols: int, k: int) -> np.ndarray:
    """(k, rows, cols) blocks from CasADi's mapped (rows, k cols) horizontal concatenation."""
    arr = np.asarray(arr)
    return arr.reshape(rows, k, cols).transpose(1, 0, 2) if rows * cols else \
        np.zeros((k, rows, cols))


def pointwise_from_phi(phi: ca.Function, k: int,
                       consts: Sequence[ArrayLike] = ()) -> PointwiseFn:
    """Return an evaluator of f, h and their exact derivatives at k points (one CasADi call).

    Returns ``evaluate(yc (n, k), wc (m, k), a) -> dict`` with 'f' (k, n), 'h' (k, m), 'fy'
    (k, n, n), 'fw' (k, n, m), 'fa' (k, n), 'hy' (k, m, n), 'hw' (k, m, m), 'ha' (k, m).
    """
    n, m = phi.size1_in(0), phi.size1_in(1)
    y, z, a = ca.SX.sym('y', n), ca.SX.sym('w', m), ca.SX.sym('a')
    extra = [ca.SX.sym(f'c{i}', phi.sparsity_in(3 + i)) for i in range(len(consts))]
    values = [np.asarray(c, float).reshape(-1, 1) for c in consts]
    f, h = phi(y, z, a, *extra)
    point = ca.Function('pointwise', [y, z, a, *extra], [
        f, h, ca.jacobian(f, y), ca.jacobian(f, z), ca.jacobian(f, a), ca.jacobian(h, y),
        ca.jacobian(h, z), ca.jacobian(h, a)]).map(k)

    def evaluate(yc: np.ndarray, wc: np.ndarray, a_value: float) -> Points:
        out = [np.array(o) for o in point(yc, wc, np.full((1, k), a_value), *values)]
        return {'f': out[0].T, 'h': out[1].T.reshape(k, m), 'fy': blocks(out[2], n, n, k),
                'fw': blocks(out[3], n, m, k), 'fa': out[4].T.reshape(k, n),
                'hy': blocks(out[5], m, n, k), 'hw': blocks(out[6], m, m, k),
                'ha': out[7].T.reshape(k, m)}
    return evaluate


class Collocation:
    """The discretized periodic-orbit equations of ``phi(y, w, a) -> (f, h)``.

    Attributes: ``n``, ``m`` (states, algebraic variables), ``N`` (elements), ``d`` (degree),
    ``size`` (unknowns), ``weights`` (d,: Gauss weights on [0, 1]).
    """

    def __init__(self, phi: ca.Function, n_elements: int = 40, degree: int = 4,
                 consts: Sequence[ArrayLike] = (), pointwise: PointwiseFn | None = None):
        """Set up the mesh, the basis and the pointwise derivatives.

        ``consts``: values of the inputs of ``phi`` after (y, w, a), held fixed.
        ``pointwise``: optional ``(yc (n, k), wc (m, k), a) -> dict`` giving f, h and their
        derivatives at k points in the layout of :meth:`pointwise_from_phi` (a faster,
        e.g. compiled, evaluation of the same functions); by default one mapped CasADi
        function built from ``phi``.
        """
        self.n, self.m = phi.size1_in(0), phi.size1_in(1)
        self.N, self.d = int(n_elements), int(degree)
        x, w = np.polynomial.legendre.leggauss(self.d)
        self.nodes = np.concatenate([[0.0], 0.5 * (x + 1.0)])
        self.weights = 0.5 * w
        self.polys, self.deriv, self.end = _lagrange(self.nodes)
        self._pointwise = pointwise or pointwise_from_phi(phi, self.N * self.d, consts)
        self._layout()

    def _layout(self) -> None:
        """Index arrays of the unknowns and the constant part of the Jacobian."""
        n, m, N, d = self.n, self.m, self.N, self.d
        self.iY = np.arange(N * (d + 1) * n).reshape(N, d + 1, n)
        off = self.iY.size
        self.iW = off + np.arange(N * d * m).reshape(N, d, m)
        self.iT = off + self.iW.size
        self.ia = self.iT + 1
        self.size = self.ia + 1
        self.rc = np.arange(N * d * n).reshape(N, d, n)              # collocation rows
        self.rh = self.rc.size + np.arange(N * d * m).reshape(N, d, m)
        self.rk = self.rc.size + self.rh.size + np.arange(N * n).reshape(N, n)
        rows, cols, vals = [], [], []
        eye = np.arange(n)
        for r in range(d + 1):                  # sum_r deriv[r, j] Y[e, r] in collocation
            for j in range(d):
                rows.append(self.rc[:, j, :].ravel())
                cols.append(self.iY[:, r, :].ravel())
                vals.append(np.full(N * n, self.deriv[r, j]))
            rows.append(self.rk.ravel())        # continuity: sum_r end[r] Y[e, r] - Y[e+1, 0]
            cols.append(self.iY[:, r, :].ravel())
            vals.append(np.full(N * n, self.end[r]))
        rows.append(self.rk.ravel())
        cols.append(self.iY[np.roll(np.arange(N), -1), 0][:, eye].ravel())
        vals.append(np.full(N * n, -1.0))
        self._const = (np.concatenate(rows), np.concatenate(cols), np.concatenate(vals))

    # ---- unknown vector ---------------------------------------------------------------
    def pack(self, Y: ArrayLike, W: ArrayLike, T: float, a: float) -> np.ndarray:
        """Unknown vector from Y (N, d + 1, n), W (N, d, m), period T and parameter a."""
        return np.concatenate([np.ravel(Y), np.ravel(W), [T, a]])

    def unpack(self, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
        """(Y, W, T, a) views of an unknown vector."""
        Y = v[self.iY]
        W = v[self.iW]
        return Y, W, float(v[self.iT]), float(v[self.ia])

    def times(self) -> np.ndarray:
        """Return the normalized times s (N, d + 1) of the nodes of every element."""
        return (np.arange(self.N)[:, None] + self.nodes[None, :]) / self.N

    def guess(self, orbit: Callable[[np.ndarray], np.ndarray],
              algebraic: Callable[[np.ndarray], np.ndarray], T: float, a: float) -> np.ndarray:
        """Unknowns from callables ``orbit(s) -> (k, n)`` and ``algebraic(y (k, n)) -> (k, m)``."""
        s = self.times()
        Y = orbit(s.ravel()).reshape(self.N, self.d + 1, self.n)
        W = algebraic(Y[:, 1:, :].reshape(-1, self.n)).reshape(self.N, self.d, self.m)
        return self.pack(Y, W, T, a)

    # ---- residual and Jacobian ----------------------------------------------------------
    def evaluate(self, v: np.ndarray) -> Points:
        """Pointwise f, h and their derivatives at the collocation points (dict of arrays)."""
        Y, W, T, a = self.unpack(v)
        k = self.N * self.d
        out = self._pointwise(Y[:, 1:, :].reshape(k, self.n).T, W.reshape(k, self.m).T, a)
        return dict(out, T=T)

    def residual(self, v: np.ndarray, pts: Points | None = None) -> np.ndarray:
        """Collocation, algebraic and continuity residuals (the caller adds two rows)."""
        pts = pts or self.evaluate(v)
        Y, _W, T, _a = self.unpack(v)
        N, d, n = self.N, self.d, self.n
        dY = np.einsum('rj,erk->ejk', self.deriv, Y)
        coll = dY - (T / N) * pts['f'].reshape(N, d, n)
        cont = np.einsum('r,erk->ek', self.end, Y) - Y[np.roll(np.arange(N), -1), 0]
        return np.concatenate([coll.ravel(), pts['h'].ravel(), cont.ravel()])

    def jacobian(self, v: np.ndarray, pts: Points | None = None) -> sp.csr_matrix:
        """Sparse Jacobian (rows: residual, columns: all unknowns), CSR."""
        pts = pts or self.evaluate(v)
        N, d, n, m = self.N, self.d, self.n, self.m
        T = pts['T']
        rows, cols, vals = [list(a) for a in ([self._const[0]], [self._const[1]],
                                              [self._const[2]])]
        rc = self.rc.reshape(N * d, n)
        rh = self.rh.reshape(N * d, m)
        yc = self.iY[:, 1:, :].reshape(N * d, n)
        wc = self.iW.reshape(N * d, m)

        def add(r_idx: np.ndarray, c_idx: np.ndarray, block: np.ndarray) -> None:
            rows.append(np.broadcast_to(r_idx[:, :, None], block.shape).ravel())
            cols.append(np.broadcast_to(c_idx[:, None, :], block.shape).ravel())
            vals.append(block.ravel())
        add(rc, yc, -(T / N) * pts['fy'])
        add(rc, wc, -(T / N) * pts['fw'])
        add(rh, yc, pts['hy'])
        add(rh, wc, pts['hw'])
        add(rc, np.full((N * d, 1), self.iT), -(1.0 / N) * pts['f'][:, :, None])
        add(rc, np.full((N * d, 1), self.ia), -(T / N) * pts['fa'][:, :, None])
        add(rh, np.full((N * d, 1), self.ia), pts['ha'][:, :, None])
        n_rows = self.rc.size + self.rh.size + self.rk.size
        return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows),
                                                     np.concatenate(cols))),
                             shape=(n_rows, self.size))

    def phase_row(self, v_ref: np.ndarray, pts_ref: Points | None = None) -> np.ndarray:
        """Integral phase condition row: sum_e,j b_j / N <Y_ej, f_ref(e, j)> = 0 (linear)."""
        pts_ref = pts_ref or self.evaluate(v_ref)
        row = np.zeros(self.size)
        w = np.repeat(self.weights[None, :], self.N, 0).reshape(-1, 1) / self.N
        row[self.iY[:, 1:, :].reshape(-1, self.n)] = w * pts_ref['f']
        return row

    # ---- results ---------------------------------------------------------------------
    def monodromy(self, v: np.ndarray, pts: Points | None = None) -> np.ndarray:
        """Discrete monodromy matrix (n, n) of the orbit ``v`` (T and a held)."""
        pts = pts or self.evaluate(v)
        N, d, n, m = self.N, self.d, self.n, self.m
        T = pts['T']
        total = np.eye(n)
        size = d * (n + m)
        for e in range(N):
            G = np.zeros((size, size))
            H = np.zeros((size, n))
            for j in range(d):
                k = e * d + j
                r = slice(j * n, (j + 1) * n)
                H[r] = self.deriv[0, j] * np.eye(n)
                for i in range(d):
                    G[r, i * n:(i + 1) * n] = self.deriv[i + 1, j] * np.eye(n)
                G[r, j * n:(j + 1) * n] -= (T / N) * pts['fy'][k]
                G[r, d * n + j * m:d * n + (j + 1) * m] = -(T / N) * pts['fw'][k]
                ra = slice(d * n + j * m, d * n + (j + 1) * m)
                G[ra, j * n:(j + 1) * n] = pts['hy'][k]
                G[ra, d * n + j * m:d * n + (j + 1) * m] = pts['hw'][k]
            inner = -np.linalg.solve(G, H)[:d * n].reshape(d, n, n)
            step = self.end[0] * np.eye(n) + np.einsum('r,rij->ij', self.end[1:], inner)
            total = step @ total
        return total

    def sample(self, v: np.ndarray, per_element: int = 16) -> np.ndarray:
        """States on a fine grid of the orbit: (N per_element, n), s = k / (N per_element)."""
        Y = self.unpack(v)[0]
        t = np.arange(per_element) / per_element
        basis = np.array([[p(tt) for p in self.polys] for tt in t])      # (k, d + 1)
        return np.einsum('tr,erk->etk', basis, Y).reshape(-1, self.n)

    def amplitude(self, v: np.ndarray, k: int) -> float:
        """Half the peak-to-peak excursion of state k over the orbit (polynomial extrema)."""
        Y = self.unpack(v)[0][:, :, k]
        return 0.5 * (self._extreme(Y, 1.0) - self._extreme(Y, -1.0))

    def _extreme(self, Yk: np.ndarray, sign: float) -> float:
        """Return max of sign * y_k over the orbit (each element's polynomial extrema)."""
        best = -np.inf
        for coef in Yk:
            poly = sum((c * p for c, p in zip(coef, self.polys)), np.poly1d([0.0]))
            roots = np.roots(np.polyder(poly).coeffs) if poly.order > 0 else np.zeros(0)
            cand = np.concatenate([[0.0, 1.0], roots[(np.abs(roots.imag) < 1e-12)
                                                     & (roots.real >= 0)
                                                     & (roots.real <= 1)].real])
            best = max(best, float(np.max(sign * poly(cand))))
        return sign * best
