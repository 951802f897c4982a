# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Periodic-orbit continuation against systems whose cycles are known in closed form.

* Stuart-Landau ``x' = mu x - w y + l x r^2``, ``y' = w x + mu y + l y r^2`` (l < 0): the
  cycle r = sqrt(-mu / l), period 2 pi / w, radial Floquet multiplier exp(-2 mu T). Embedded
  in two extra stable states driven by the pair (``e1' = -k1 e1 + x``, ``e2' = -k2 e2 + x y``),
  which leave the pair alone and add the multipliers exp(-k T); and written as a DAE (r^2 an
  algebraic variable, ``0 = s - x^2 - y^2``).
* Bautin normal form ``r' = mu r + r^3 - r^5`` (subcritical Hopf at mu = 0): the cycles
  r^2 = (1 -+ sqrt(1 + 4 mu)) / 2 meet at the fold mu = -1/4, r^2 = 1/2; the inner one is
  unstable (radial multiplier exp(T (mu + 3 r^2 - 5 r^4)) > 1), the outer one stable.
"""

import math

import casadi as ca
import numpy as np
import pytest

from mp3_analysis.nonlinear.collocation import Collocation
from mp3_analysis.nonlinear.continuation import Continuation, HopfStart, branch_from_hopf, folds
from mp3_analysis.nonlinear.forms import ReducedForms
from mp3_analysis.nonlinear.hopf import first_lyapunov

W, L, K1, K2 = 2.0, -0.8, 1.5, 3.0


def _stuart_landau(algebraic):
    x = ca.SX.sym('x', 2 if algebraic else 4)
    mu = ca.SX.sym('mu')
    if algebraic:
        s = ca.SX.sym('s', 1)
        r2, rest = s[0], s[0] - x[0] ** 2 - x[1] ** 2
    else:
        s, r2 = ca.SX.sym('s', 0), x[0] ** 2 + x[1] ** 2
        rest = ca.SX(0, 1)
    f = ca.vertcat(mu * x[0] - W * x[1] + L * x[0] * r2, W * x[0] + mu * x[1] + L * x[1] * r2)
    if not algebraic:
        f = ca.vertcat(f, -K1 * x[2] + x[0], -K2 * x[3] + x[0] * x[1])
    return ca.Function('phi', [x, s, mu], [f, rest])


def _branch(phi, n, m, da, n_points, ds_max, scales, keep_going=lambda p: True):
    forms = ReducedForms(phi)
    at = forms.at(np.zeros(n), np.zeros(m), 0.0)
    start = HopfStart(np.zeros(n), np.zeros(m), 0.0, at, first_lyapunov(at))
    col = Collocation(phi, n_elements=24, degree=4)
    cont = Continuation(col, scales)
    return col, cont, branch_from_hopf(cont, start, da, n_points, ds_max, keep_going)


@pytest.mark.parametrize('algebraic', [False, True])
def test_stuart_landau_branch_amplitudes_periods_multipliers(algebraic):
    n, m = (2, 1) if algebraic else (4, 0)
    col, _cont, points = _branch(_stuart_landau(algebraic), n, m, 0.01, 12, 0.5,
                                 np.ones(n))
    assert len(points) == 12
    assert points[-1].a > 0.3                   # the walk went well beyond the start
    for p in points:
        mu = p.a
        assert col.amplitude(p.v, 0) == pytest.approx(math.sqrt(-mu / L), rel=1e-6)
        assert col.amplitude(p.v, 1) == pytest.approx(math.sqrt(-mu / L), rel=1e-6)
        assert p.period == pytest.approx(2 * math.pi / W, rel=1e-9)
        expected = [math.exp(-2 * mu * p.period)] + (
            [] if algebraic else [math.exp(-K1 * p.period), math.exp(-K2 * p.period)])
        np.testing.assert_allclose(np.sort(np.abs(p.multipliers)), np.sort(expected),
                                   rtol=1e-6, atol=1e-9)
        assert p.stable


def _bautin():
    x = ca.SX.sym('x', 3)
    mu = ca.SX.sym('mu')
    r2 = x[0] ** 2 + x[1] ** 2
    g = r2 - r2 ** 2
    f = ca.vertcat(mu * x[0] - W * x[1] + x[0] * g, W * x[0] + mu * x[1] + x[1] * g,
                   -K1 * x[2] + x[0] ** 2)
    return ca.Function('phi', [x, ca.SX.sym('s', 0), mu], [f, ca.SX(0, 1)])


def test_bautin_branch_passes_the_fold_at_the_closed_form_value():
    col, cont, points = _branch(_bautin(), 3, 0, -0.005, 40, 0.15, np.ones(3),
                                keep_going=lambda p: p.a < 0.5)
    mus = np.array([p.a for p in points])
    found = folds(points, cont.metric, cont)
    assert len(found) == 1
    assert found[0].a == pytest.approx(-0.25, abs=1e-7)        # measured 8e-9
    k = found[0].nearest
    assert mus[k + 5:].max() > 0.5                # the walk came back on the outer branch
    for p in points:
        r = col.amplitude(p.v, 0)
        inner = r * r < 0.5
        root = math.sqrt(max(1 + 4 * p.a, 0.0))
        assert r * r == pytest.approx((1 - root) / 2 if inner else (1 + root) / 2, abs=1e-6)
        radial = math.exp(p.period * (p.a + 3 * r ** 2 - 5 * r ** 4))
        assert np.max(np.abs(p.multipliers)) == pytest.approx(
            max(radial, math.exp(-K1 * p.period)), rel=1e-5)
        if abs(r * r - 0.5) > 0.02:
            assert p.stable == (not inner)
