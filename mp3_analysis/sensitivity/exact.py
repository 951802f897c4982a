# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""d lambda / d p of one eigenvalue of a steady state, exact (no finite differences).

At a steady state y = [x, z, u] (state, rigid-contact loads, trimmed inputs) solving the
steady-state equations R(y, p; V) = 0 (:mod:`mp3_sim.trim`), the state matrix is
A(y, p) = f_x - f_z g_z^-1 g_x. For a simple eigenvalue lambda with right and left
eigenvectors A v = lambda v, w^H A = lambda w^H (first-order perturbation theory, e.g.
Wilkinson 1965, Sec. 2.8):

    d lambda = w^H dA v / (w^H v),   dA = A_p dp + A_y dy,   dy = -R_y^-1 R_p dp.

The scalar s(y, p) = w^H A(y, p) v (w, v held fixed) is formed symbolically from directional
derivatives of f and g (A itself never), and its gradient with respect to (y, p) is CasADi's
reverse mode: second derivatives of the model, exact to rounding. The same holds for the
speed: R depends on V only through the speed and yaw-rate rows, so d lambda / dV follows from
the same gradient, and a critical speed v* (Re lambda = 0) moves by
dv*/dp = -(d Re lambda / dp) / (d Re lambda / dV).
"""

import math
from typing import NamedTuple

import casadi as ca
import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from mp3_sim.model import Model
from mp3_sim.trim import TrimResult, steady_state_jacobian

_CACHE_KEY = 'eigen_sensitivity'


def _bilinear(f: ca.SX, g: ca.SX, x: ca.SX, z: ca.SX, a: ca.SX, c: ca.SX) -> ca.SX:
    """a^T A c with A = f_x - f_z g_z^-1 g_x, from directional derivatives (SX)."""
    value = ca.dot(a, ca.jtimes(f, x, c))
    if z.numel():
        gz = ca.jacobian(g, z)
        fz_a = ca.jtimes(f, z, a, True)          # f_z^T a
        value -= ca.dot(fz_a, ca.solve(gz, ca.jtimes(g, x, c)))
    return value


def _functions(model: Model) -> tuple[ca.Function, ca.Function]:
    """CasADi functions of the definition (built once per structure, then shared)."""
    cache = model.definition.numeric_functions
    if _CACHE_KEY in cache:
        return cache[_CACHE_KEY]
    sym = model.definition.symbols()
    nx = sym.x.numel()
    wr, wi, vr, vi = (ca.SX.sym(n, nx) for n in ('wr', 'wi', 'vr', 'vi'))
    b = [_bilinear(sym.f, sym.g, sym.x, sym.z, a, c) for a, c in
         ((wr, vr), (wi, vi), (wr, vi), (wi, vr))]
    s = ca.vertcat(b[0] + b[1], b[2] - b[3])          # Re, Im of w^H A v (w^H = conj(w)^T)
    y = ca.vertcat(sym.x, sym.z, sym.u)
    grad = ca.Function('s_grad', [*sym.args, wr, wi, vr, vi],
                       [ca.jacobian(s, y), ca.jacobian(s, sym.p)])
    res_p = ca.Function('res_p', sym.args, [ca.jacobian(ca.vertcat(sym.f, sym.g), sym.p)])
    cache[_CACHE_KEY] = (grad, res_p)
    return cache[_CACHE_KEY]


class Eigenpair(NamedTuple):
    """One eigenvalue of A with its right and left eigenvectors (A v = l v, w^H A = l w^H)."""

    value: complex
    right: NDArray[np.complex128]
    left: NDArray[np.complex128]
    separation: float     #: distance to the nearest other eigenvalue (1/s)


def eigenpair(a: NDArray[np.float64], target: complex) -> Eigenpair:
    """Return the :class:`Eigenpair` of ``a`` (n, n) whose eigenvalue is nearest ``target``."""
    lam, left, right = scipy.linalg.eig(a, left=True, right=True)
    i = int(np.argmin(np.abs(lam - target)))
    others = np.delete(lam, i)
    sep = float(np.min(np.abs(others - lam[i]))) if others.size else math.inf
    return Eigenpair(complex(lam[i]), right[:, i], left[:, i], sep)


class TrimDerivatives(NamedTuple):
    """How a steady state moves: dy/dp (ny, np) and dy/dV (ny,), y = [x, z, u]."""

    dy_dp: NDArray[np.float64]
    dy_dv: NDArray[np.float64]


def trim_derivatives(trim: TrimResult) -> TrimDerivatives:
    """Implicit-function theorem on the steady-state equations at ``trim`` (a TrimResult).

    R_y dy = -R_p dp - R_V dV; R_p is [f_p; g_p / W; 0; 0] (the contact rows are scaled by the
    weight W, which is a constant of the equations at the solution since g = 0 there).
    """
    model = trim.model
    jac, weight = steady_state_jacobian(trim)
    _grad, res_p = _functions(model)
    fg_p = np.array(res_p(trim.x, trim.z, model.full_input(trim.u), model.p, 1.0))
    nx, nz = model.nx, model.nz
    rhs = np.zeros((jac.shape[0], fg_p.shape[1] + 1))
    rhs[:nx, :-1] = fg_p[:nx]
    rhs[nx:nx + nz, :-1] = fg_p[nx:] / weight
    # speed rows: r - V/R = 0 and |(u, v)| - V = 0
    rhs[nx + nz, -1] = 0.0 if math.isinf(trim.radius) else -1.0 / trim.radius
    rhs[nx + nz + 1, -1] = -1.0
    dy = np.asarray(-np.linalg.solve(jac, rhs), dtype=np.float64)
    return TrimDerivatives(dy[:, :-1], dy[:, -1])


def eigenvalue_derivatives(trim: TrimResult, pair: Eigenpair,
                           moves: TrimDerivatives | None = None
                           ) -> tuple[NDArray[np.complex128], complex]:
    """Return d lambda/dp (np,) and d lambda/dV of the eigenvalue ``pair`` at steady ``trim``.

    Parameters
    ----------
    trim : TrimResult
        The steady state (its model holds p).
    pair : Eigenpair
        Of the state matrix at ``trim`` (:func:`eigenpair`).
    moves : TrimDerivatives, optional
        :func:`trim_derivatives` of ``trim`` (computed when None; shared by every mode).

    Returns
    -------
    (numpy.ndarray (np,) complex, complex)
        1/s per unit of each entry of p, and 1/s per m/s.

    Examples
    --------
    The benchmark bicycle's weave at 5 m/s (Meijaard et al. 2007, Table 2:
    -0.775341882 + 4.46486771j 1/s); its speed derivative against a fourth-order central
    difference of the eigenvalue itself (h = 0.1 m/s, steady states solved again; the
    difference's truncation is about 1e-5 1/s per m/s):

    >>> from mp3_sim.model import Model
    >>> from mp3_sim.trim import newton, straight
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> bike = Model(load_vehicle('benchmark_bicycle'), 'simplified', compiled=False)
    >>> trim = straight(bike, 5.0)
    >>> pair = eigenpair(trim.linearize()[0], -0.775 + 4.465j)
    >>> print(f'{pair.value:.5f}')
    -0.77534+4.46487j
    >>> d_p, d_v = eigenvalue_derivatives(trim, pair)
    >>> d_p.shape == bike.p.shape
    True
    >>> def weave(v):
    ...     t = newton(bike, v, math.inf, trim.x, trim.z, trim.u, tol=1e-14)
    ...     lam = np.linalg.eigvals(t.linearize()[0])
    ...     return lam[np.argmin(np.abs(lam - pair.value))]
    >>> lam = {s: weave(5.0 + 0.1 * s) for s in (-2, -1, 1, 2)}
    >>> fd = (8 * (lam[1] - lam[-1]) - (lam[2] - lam[-2])) / (12 * 0.1)
    >>> print(f'{d_v:.4f}', abs(fd - d_v) < 2e-5)
    -0.8911+1.4705j True
    """
    model = trim.model
    moves = moves or trim_derivatives(trim)
    grad, _res_p = _functions(model)
    w, v = pair.left, pair.right
    sy, sp = (np.array(m) for m in grad(trim.x, trim.z, model.full_input(trim.u), model.p, 1.0,
                                        w.real, w.imag, v.real, v.imag))
    ny = moves.dy_dp.shape[0]           # trimmed inputs: the first ones of u
    sy = sy[:, :ny]
    scale = complex(np.vdot(w, v))      # w^H v
    d_p = sp + sy @ moves.dy_dp
    d_v = sy @ moves.dy_dv
    return (d_p[0] + 1j * d_p[1]) / scale, complex(d_v[0] + 1j * d_v[1]) / scale
