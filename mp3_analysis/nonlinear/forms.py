# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Exact derivatives of the reduced vector field of a semi-explicit index-1 DAE.

The system is ``y' = f(y, w, a)``, ``0 = h(y, w, a)`` with states y (n,), algebraic variables
w (m,; may be empty: an ODE) and one parameter a, given as one CasADi function
``phi(y, w, a) -> (f, h)``. With ``h_w`` regular, the algebraic variables are functions
w(y, a) and the reduced ODE is ``y' = F(y, a) = f(y, w(y, a), a)``.

The parameter is treated as a frozen extra state (``a' = 0``), so mixed parameter derivatives
are ordinary second derivatives of the extended field. In the stacked variable
xi = (y, a, w) the derivative forms of Phi = (f, h) come from CasADi (nested forward-mode AD,
exact); those of F follow from differentiating ``h(y, a, w(y, a)) = 0`` (Kuznetsov 2004,
section 5.4 does the same for centre manifolds):

* lift of a direction v (in (y, a)): ``xi_v = (v, -h_w^-1 h_(y,a) v)``;
* ``B(u, v) = P(D2 Phi[xi_u, xi_v])``, ``P(r) = r_f - f_w h_w^-1 r_h``;
* ``C(u, v, s) = P(D3 Phi[xi_u, xi_v, xi_s] + D2 Phi[xi_uv, xi_s] + D2 Phi[xi_us, xi_v]
  + D2 Phi[xi_vs, xi_u])`` with ``xi_uv = (0, -h_w^-1 (D2 Phi[xi_u, xi_v])_h)``.

The forms are real multilinear; complex arguments are expanded into real and imaginary parts.
"""

import itertools
from collections.abc import Callable, Sequence
from typing import Any, cast

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike


class ReducedForms:
    """Derivative forms of the reduced field F(y, a) of ``phi(y, w, a) -> (f, h)``.

    >>> import casadi as ca
    >>> y = ca.SX.sym('y', 2); w = ca.SX.sym('w', 0); a = ca.SX.sym('a')
    >>> phi = ca.Function('phi', [y, w, a], [ca.vertcat(a * y[0] - y[1] - y[0] ** 3,
    ...                                                 y[0] + a * y[1]), ca.SX(0, 1)])
    >>> forms = ReducedForms(phi)
    >>> at = forms.at([0.0, 0.0], [], 0.0)
    >>> float(at.B([1.0, 0.0], [1.0, 0.0])[0]), float(at.C([1, 0], [1, 0], [1, 0])[0])
    (0.0, -6.0)
    """

    def __init__(self, phi: ca.Function, consts: Sequence[ArrayLike] = ()):
        """Build the CasADi functions of the first, second and third derivative forms.

        ``consts``: values of any further inputs of ``phi`` after (y, w, a), held fixed.
        """
        self.n = phi.size1_in(0)
        self.m = phi.size1_in(1)
        n, m = self.n, self.m
        xi = ca.SX.sym('xi', n + 1 + m)
        d1, d2, d3 = (ca.SX.sym(f'd{k}', n + 1 + m) for k in (1, 2, 3))
        values = [ca.DM(cast(Any, np.asarray(c, float))) for c in consts]
        f, h = phi(xi[:n], xi[n + 1:], xi[n], *values)
        # the parameter's own equation a' = 0 keeps the extended field square
        field = ca.vertcat(f, ca.SX(1, 1), h)
        first = ca.jtimes(field, xi, d1)
        second = ca.jtimes(first, xi, d2)
        third = ca.jtimes(second, xi, d3)
        self._value = ca.Function('value', [xi], [field])
        self._jac = ca.Function('jacobian_field', [xi], [ca.jacobian(field, xi)])
        self._d2 = ca.Function('d2', [xi, d1, d2], [second])
        self._d3 = ca.Function('d3', [xi, d1, d2, d3], [third])

    def at(self, y: ArrayLike, w: ArrayLike, a: float) -> 'FormsAt':
        """Evaluate the forms at the point (y, w, a), an equilibrium (``h`` vanishes there)."""
        xi = np.concatenate([np.asarray(y, float).ravel(), [float(a)],
                             np.asarray(w, float).ravel()])
        return FormsAt(self, xi)


class FormsAt:
    """:class:`ReducedForms` evaluated at one point xi = (y, a, w).

    ``A`` (n, n) is the reduced Jacobian dF/dy, ``F_a`` (n,) dF/da; :meth:`B` and :meth:`C`
    take directions in y (n,) or in (y, a) (n + 1,), real or complex.
    """

    def __init__(self, forms: ReducedForms, xi: np.ndarray):
        """Evaluate the Jacobian and factor the algebraic block."""
        self.forms, self.xi = forms, xi
        n, m = forms.n, forms.m
        jac = np.array(forms._jac(xi))
        self._ny = n + 1
        self._fw = jac[:self._ny, self._ny:]
        self._hw = jac[self._ny:, self._ny:]
        self._hy = jac[self._ny:, :self._ny]
        reduced = jac[:self._ny, :self._ny]
        if m:
            reduced = reduced - self._fw @ np.linalg.solve(self._hw, self._hy)
        self.A = reduced[:n, :n]
        self.F_a = reduced[:n, n]
        self.value = np.array(forms._value(xi)).ravel()

    def _lift(self, v: ArrayLike) -> np.ndarray:
        """xi_v = (v, w_v) for a direction v in y or (y, a) (complex allowed)."""
        v = np.asarray(v)
        v = np.concatenate([v, np.zeros(self._ny - v.size, v.dtype)])
        if self.forms.m == 0:
            return v
        return np.concatenate([v, -np.linalg.solve(self._hw, self._hy @ v)])

    def algebraic_shift(self, v: ArrayLike) -> np.ndarray:
        """w_v = -h_w^-1 h_(y,a) v (m,): first-order change of w along a direction v."""
        return self._lift(v)[self._ny:]

    def _w_only(self, r: np.ndarray) -> np.ndarray:
        """(0, -h_w^-1 r_h): the algebraic part of a second derivative of the lift."""
        out = np.zeros(r.size, r.dtype)
        if self.forms.m:
            out[self._ny:] = -np.linalg.solve(self._hw, r[self._ny:])
        return out

    def _project(self, r: np.ndarray) -> np.ndarray:
        """P(r) = r_f - f_w h_w^-1 r_h, restricted to the n states."""
        out = r[:self._ny]
        if self.forms.m:
            out = out - self._fw @ np.linalg.solve(self._hw, r[self._ny:])
        return out[:self.forms.n]

    def _d2(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return _complex_form(lambda *a: np.array(self.forms._d2(self.xi, *a)).ravel(), (u, v))

    def _d3(self, u: np.ndarray, v: np.ndarray, s: np.ndarray) -> np.ndarray:
        return _complex_form(lambda *a: np.array(self.forms._d3(self.xi, *a)).ravel(),
                             (u, v, s))

    def B(self, u: ArrayLike, v: ArrayLike) -> np.ndarray:
        """Return the second derivative form of F, d^2 F(y + s u + t v) / (ds dt) at 0."""
        return self._project(self._d2(self._lift(u), self._lift(v)))

    def C(self, u: ArrayLike, v: ArrayLike, s: ArrayLike) -> np.ndarray:
        """Return the third derivative form of F in the directions u, v, s."""
        xu, xv, xs = self._lift(u), self._lift(v), self._lift(s)
        total = self._d3(xu, xv, xs)
        for (a, b), c in (((xu, xv), xs), ((xu, xs), xv), ((xv, xs), xu)):
            total = total + self._d2(self._w_only(self._d2(a, b)), c)
        return self._project(total)


def _complex_form(real_form: Callable[..., np.ndarray],
                  arguments: Sequence[ArrayLike]) -> np.ndarray:
    """Evaluate a real multilinear form at complex arguments (sum over real/imag parts)."""
    args = [np.asarray(a) for a in arguments]
    if not any(np.iscomplexobj(a) for a in args):
        return real_form(*[a.astype(float) for a in args])
    total: Any = 0.0
    for parts in itertools.product((0, 1), repeat=len(args)):
        vecs = [a.imag if k else a.real for a, k in zip(args, parts)]
        if any(not v.any() for v in vecs):
            continue
        total = total + (1j ** sum(parts)) * real_form(*vecs)
    if np.isscalar(total):
        return np.zeros(args[0].size, complex)
    return total
