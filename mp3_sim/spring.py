# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Tabulated non-linear springs as smooth, differentiable curves.

A measured force-stroke curve (the paper's suspension springs) is a table of (stroke, force)
points. It is represented by a monotone piecewise-cubic Hermite interpolant (Fritsch-Carlson
slopes, as scipy's PCHIP), extended linearly beyond the ends, so that force and stiffness are
continuous: Newton trims and exact Jacobians need no kinks. The table's numbers are function
*inputs* (parameters), its length is structure.
"""

from collections.abc import Sequence
from typing import Any

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import quad
from scipy.interpolate import PchipInterpolator


def pchip_slopes(stroke: ArrayLike, force: ArrayLike) -> NDArray[np.float64]:
    """Return the PCHIP node slopes dF/ds (N/m) of a table (scipy's Fritsch-Carlson rule).

    Examples
    --------
    A straight line has its own slope at every node:

    >>> pchip_slopes([0.0, 0.01, 0.02], [0.0, 200.0, 400.0]).round(6).tolist()
    [20000.0, 20000.0, 20000.0]
    """
    s = np.asarray(stroke, float)
    f = np.asarray(force, float)
    if s.size == 1:
        return np.zeros(1)
    if s.size == 2:
        k = (f[1] - f[0]) / (s[1] - s[0])
        return np.array([k, k])
    return PchipInterpolator(s, f).derivative()(s)


def hermite_force(s: Any, nodes: Sequence[Any], forces: Sequence[Any],
                  slopes: Sequence[Any]) -> Any:
    """Force at stroke ``s`` from a Hermite table (SX); linear extrapolation past the ends.

    ``nodes``, ``forces`` and ``slopes`` are sequences of SX (parameters) of equal length n;
    the expression has n-1 cubic pieces selected by ``if_else``.
    """
    n = len(nodes)
    if n == 1:
        return forces[0] + 0 * s
    out = forces[0] + slopes[0] * (s - nodes[0])           # below the first node
    for k in range(n - 1):
        h = nodes[k + 1] - nodes[k]
        t = (s - nodes[k]) / h
        t2, t3 = t * t, t * t * t
        piece = ((2 * t3 - 3 * t2 + 1) * forces[k] + (t3 - 2 * t2 + t) * h * slopes[k]
                 + (-2 * t3 + 3 * t2) * forces[k + 1] + (t3 - t2) * h * slopes[k + 1])
        out = ca.if_else(s >= nodes[k], piece, out)
    last = forces[n - 1] + slopes[n - 1] * (s - nodes[n - 1])
    return ca.if_else(s >= nodes[n - 1], last, out)


def spring_energy(stroke_value: float, stroke: ArrayLike, force: ArrayLike) -> float:
    """Energy (J) stored from stroke 0 to ``stroke_value`` in a tabulated spring (numeric).

    Used by the energy-conservation checks; it integrates the same interpolant the model uses.

    Examples
    --------
    A linear spring of 20 kN/m compressed by 2 cm stores k s^2 / 2 = 4 J:

    >>> round(spring_energy(0.02, [0.0, 0.01, 0.03], [0.0, 200.0, 600.0]), 12)
    4.0
    """
    s = np.asarray(stroke, float)
    f = np.asarray(force, float)
    k = pchip_slopes(s, f)

    def force_at(x: float) -> float:
        if x <= s[0]:
            return f[0] + k[0] * (x - s[0])
        if x >= s[-1]:
            return f[-1] + k[-1] * (x - s[-1])
        i = int(np.searchsorted(s, x, side='right') - 1)
        h = s[i + 1] - s[i]
        t = (x - s[i]) / h
        return ((2 * t**3 - 3 * t**2 + 1) * f[i] + (t**3 - 2 * t**2 + t) * h * k[i]
                + (-2 * t**3 + 3 * t**2) * f[i + 1] + (t**3 - t**2) * h * k[i + 1])

    breaks = [x for x in s if min(0.0, stroke_value) < x < max(0.0, stroke_value)]
    val, _ = quad(force_at, 0.0, float(stroke_value), points=breaks or None,
                  epsabs=1e-13, epsrel=1e-13, limit=200)
    return float(val)
