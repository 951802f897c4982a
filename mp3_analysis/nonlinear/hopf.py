# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""First Lyapunov coefficient at a Hopf point, and the amplitude law of the cycle born there.

At an equilibrium whose Jacobian A has the simple pair +-i omega (and no other root on the
imaginary axis), with ``A q = i omega q``, ``A^T p = -i omega p``, ``<q, q> = 1`` and
``<p, q> = 1`` (``<u, v> = conj(u)^T v``), Kuznetsov (Elements of Applied Bifurcation Theory,
3rd ed., eq. (3.20), and (5.39) for n dimensions) gives

    l1 = 1 / (2 omega) Re( <p, C(q, q, conj q)> - 2 <p, B(q, A^-1 B(q, conj q))>
                           + <p, B(conj q, (2 i omega I - A)^-1 B(q, q))> ).

l1 < 0: supercritical (a stable cycle on the unstable side of the equilibrium); l1 > 0:
subcritical (an unstable cycle on the stable side). With the pair's real part
``mu(a) ~ mu' (a - a0)`` the cycle is, to leading order, ``y0 + 2 Re(z q e^{i omega t})``
with ``|z|^2 = -mu' (a - a0) / (omega l1)``: the peak amplitude of state k is
``2 |q_k| |z|``, which does not depend on how q is scaled (l1 does: it scales as |q|^2,
hence the fixed normalization).
"""

import math
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from mp3_sim.errors import InputError

if TYPE_CHECKING:
    from mp3_analysis.nonlinear.forms import FormsAt


class HopfCharacter(NamedTuple):
    """The Hopf data at one point (units: those of the state, the parameter and 1/s)."""

    omega: float        #: angular frequency of the crossing pair (rad/s)
    q: np.ndarray       #: right eigenvector (n,) of i omega, <q, q> = 1
    p: np.ndarray       #: left eigenvector (n,), <p, q> = 1
    l1: float           #: first Lyapunov coefficient (Kuznetsov's normalization)
    dmu_da: float       #: d Re(lambda) / d a along the equilibrium family (nan if not given)
    re_lambda: float    #: real part of the pair at the point (0 at an exact Hopf point)

    @property
    def verdict(self) -> str:
        """'supercritical' (l1 < 0), 'subcritical' (l1 > 0) or 'degenerate' (l1 = 0)."""
        return 'supercritical' if self.l1 < 0 else 'subcritical' if self.l1 > 0 else \
            'degenerate'

    def amplitude_coefficients(self) -> np.ndarray:
        """K (n,): peak amplitude of state k is ``K_k sqrt(|a - a0|)`` near the Hopf point.

        On the side ``sign(a - a0) = -sign(dmu_da * l1)`` (see :meth:`cycle_side`).
        """
        return 2.0 * np.abs(self.q) * math.sqrt(abs(self.dmu_da / (self.omega * self.l1)))

    def cycle_side(self) -> int:
        """+1 when the cycle exists for a > a0, -1 for a < a0."""
        return -int(np.sign(self.dmu_da * self.l1))


def pair_index(eigenvalues: ArrayLike, omega_guess: float | None = None) -> int:
    """Index of the root of the pair closest to the imaginary axis (Im > 0).

    With ``omega_guess`` (rad/s), the root with Im > 0 closest to ``i omega_guess``.
    """
    lam = np.asarray(eigenvalues)
    upper = np.flatnonzero(lam.imag > 1e-9 * np.maximum(1.0, np.abs(lam)))
    if upper.size == 0:
        raise InputError('no complex pair at the point: a Hopf bifurcation needs one')
    if omega_guess is None:
        return int(upper[np.argmin(np.abs(lam[upper].real))])
    return int(upper[np.argmin(np.abs(lam[upper] - 1j * omega_guess))])


def eigenvectors(a_matrix: np.ndarray, omega_guess: float | None = None,
                 ) -> tuple[complex, np.ndarray, np.ndarray]:
    """(lambda, q, p): the pair root, right and left eigenvectors normalised as Kuznetsov's."""
    lam, vecs = np.linalg.eig(a_matrix)
    k = pair_index(lam, omega_guess)
    q = vecs[:, k] / np.linalg.norm(vecs[:, k])
    lam_t, vecs_t = np.linalg.eig(a_matrix.T)
    j = int(np.argmin(np.abs(lam_t - np.conj(lam[k]))))
    p = vecs_t[:, j]
    p = p / np.conj(np.vdot(p, q))            # <p, q> = conj(p)^T q = 1
    return lam[k], q, p


def first_lyapunov(at: 'FormsAt', omega_guess: float | None = None) -> HopfCharacter:
    """Kuznetsov's l1 at a :class:`~.forms.FormsAt` point, and d Re(lambda) / d a.

    The point should be an equilibrium with a pair on (or very near) the imaginary axis; the
    formula is evaluated with that pair's own frequency. ``dmu_da`` is the derivative along
    the equilibrium family ``F(y*(a), a) = 0``: ``Re <p, B((q, 0), (y*', 1)) >`` with
    ``y*' = -A^-1 F_a``.

    >>> import casadi as ca
    >>> from mp3_analysis.nonlinear.forms import ReducedForms
    >>> y = ca.SX.sym('y', 2); a = ca.SX.sym('a'); r2 = y[0] ** 2 + y[1] ** 2
    >>> f = ca.vertcat(a * y[0] - 2 * y[1] - 0.5 * y[0] * r2,
    ...                2 * y[0] + a * y[1] - 0.5 * y[1] * r2)
    >>> phi = ca.Function('phi', [y, ca.SX.sym('w', 0), a], [f, ca.SX(0, 1)])
    >>> h = first_lyapunov(ReducedForms(phi).at([0, 0], [], 0.0))
    >>> round(h.l1, 12), round(h.dmu_da, 12), h.verdict     # l1 = 2 (-0.5) / 2
    (-0.5, 1.0, 'supercritical')
    """
    a_matrix = at.A
    lam, q, p = eigenvectors(a_matrix, omega_guess)
    omega = float(abs(lam.imag))
    n = a_matrix.shape[0]
    qb = np.conj(q)
    b_qqb = at.B(q, qb)
    b_qq = at.B(q, q)
    term1 = np.vdot(p, at.C(q, q, qb))
    term2 = np.vdot(p, at.B(q, np.linalg.solve(a_matrix, b_qqb)))
    term3 = np.vdot(p, at.B(qb, np.linalg.solve(2j * omega * np.eye(n) - a_matrix, b_qq)))
    l1 = float((term1 - 2.0 * term2 + term3).real / (2.0 * omega))
    shift = -np.linalg.solve(a_matrix, at.F_a)
    dmu = float(np.vdot(p, at.B(np.concatenate([q, [0.0]]),
                                np.concatenate([shift, [1.0]]))).real)
    return HopfCharacter(omega, q, p, l1, dmu, float(lam.real))
