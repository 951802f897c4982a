# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""First Lyapunov coefficient against closed forms (Kuznetsov 2004, eq. (3.20) / (5.39)).

References derived by hand for Kuznetsov's normalization <q, q> = 1, <p, q> = 1:

* Hopf normal form ``x' = a_ x - w y + (a x - b y) r^2``, ``y' = w x + a_ y + (b x + a y) r^2``:
  in z = <q, (x, y)> = (x + i y) / sqrt(2) it reads z' = (a_ + i w) z + 2 (a + i b) z |z|^2,
  so l1 = Re(2 (a + i b)) / w = 2 a / w; the cycle's radius is sqrt(-a_ / a) whatever the
  normalization.
* The same pair driven by two extra stable states, ``u' = -k u + r^2`` feeding
  ``sigma x u`` back (the centre manifold u = r^2 / k adds sigma / k to a) and
  ``v' = -m v + x^2 - y^2`` feeding ``tau (x v, -y v)`` back (a second harmonic: Kuznetsov's
  third term gives tau m / (m^2 + 4 w^2)): l1 = (2 a + 2 sigma / k + tau m / (m^2 + 4 w^2)) / w,
  which changes sign at sigma = -k (a + tau m / (2 (m^2 + 4 w^2))).
* The extra states algebraic (0 = -k u + r^2, 0 = -m v + x^2 - y^2, a DAE): the second
  harmonic then follows at once, l1 = (2 a + 2 sigma / k + tau / m) / w.
"""

import math

import casadi as ca
import numpy as np
import pytest

from mp3_analysis.nonlinear.forms import ReducedForms
from mp3_analysis.nonlinear.hopf import first_lyapunov


def _normal_form(a, b, w):
    y = ca.SX.sym('y', 2)
    al = ca.SX.sym('a')
    r2 = y[0] ** 2 + y[1] ** 2
    f = ca.vertcat(al * y[0] - w * y[1] + (a * y[0] - b * y[1]) * r2,
                   w * y[0] + al * y[1] + (b * y[0] + a * y[1]) * r2)
    return ca.Function('phi', [y, ca.SX.sym('w', 0), al], [f, ca.SX(0, 1)])


@pytest.mark.parametrize('a, b, w', [(-0.5, 0.0, 2.0), (1.3, -0.7, 5.0), (-2e-3, 4.0, 0.3)])
def test_normal_form_l1_closed_form(a, b, w):
    hopf = first_lyapunov(ReducedForms(_normal_form(a, b, w)).at([0, 0], [], 0.0))
    assert hopf.omega == pytest.approx(w, rel=1e-12)
    assert hopf.l1 == pytest.approx(2 * a / w, rel=1e-8)
    assert hopf.dmu_da == pytest.approx(1.0, rel=1e-12)
    assert hopf.verdict == ('supercritical' if a < 0 else 'subcritical')
    # radius sqrt(-alpha / a) on the side where -alpha / a > 0
    assert hopf.cycle_side() == (1 if a < 0 else -1)
    np.testing.assert_allclose(hopf.amplitude_coefficients(), [1 / math.sqrt(abs(a))] * 2,
                               rtol=1e-8)


K, M, W, A3, TAU = 2.0, 1.5, 3.0, -0.4, 0.8


def _four_state(sigma, algebraic):
    """Build the pair (x, y) with extra states (u, v): differential, or algebraic (a DAE)."""
    x = ca.SX.sym('x', 2 if algebraic else 4)
    extra = ca.SX.sym('e', 2) if algebraic else x[2:]
    al = ca.SX.sym('a')
    r2 = x[0] ** 2 + x[1] ** 2
    u, v = extra[0], extra[1]
    pair = ca.vertcat(al * x[0] - W * x[1] + A3 * x[0] * r2 + sigma * x[0] * u + TAU * x[0] * v,
                      W * x[0] + al * x[1] + A3 * x[1] * r2 + sigma * x[1] * u - TAU * x[1] * v)
    rest = ca.vertcat(-K * u + r2, -M * v + x[0] ** 2 - x[1] ** 2)
    if algebraic:
        return ca.Function('phi', [x, extra, al], [pair, rest]), 2
    return ca.Function('phi', [x, ca.SX.sym('w', 0), al], [ca.vertcat(pair, rest),
                                                             ca.SX(0, 1)]), 4


def _expected(sigma, algebraic):
    harmonic = TAU / M if algebraic else TAU * M / (M ** 2 + 4 * W ** 2)
    return (2 * A3 + 2 * sigma / K + harmonic) / W


@pytest.mark.parametrize('algebraic', [False, True])
def test_four_state_l1_and_its_sign_change(algebraic):
    harmonic = TAU / M if algebraic else TAU * M / (M ** 2 + 4 * W ** 2)
    sigma_zero = -K * (A3 + harmonic / 2)
    values = []
    for sigma in (-1.0, 0.0, sigma_zero - 0.05, sigma_zero + 0.05, 1.7):
        phi, n = _four_state(sigma, algebraic)
        w0 = [0.0, 0.0] if algebraic else []
        hopf = first_lyapunov(ReducedForms(phi).at(np.zeros(2 if algebraic else n), w0, 0.0))
        assert hopf.l1 == pytest.approx(_expected(sigma, algebraic), rel=1e-8)
        values.append(hopf.l1)
    # the sign changes between the two sigmas around the closed-form zero
    assert values[2] < 0 < values[3]
    assert [h < 0 for h in values] == [True, True, True, False, False]


def test_forms_of_a_shifted_equilibrium_follow_the_parameter():
    # y' = F(y, a) with the equilibrium y* = (a, 0) moving with a: the pair's real part is
    # mu = a - a0 at the moving point, d mu / d a = 1 only if the shift y*' = (1, 0) is used.
    y = ca.SX.sym('y', 2)
    al = ca.SX.sym('a')
    s = y[0] - al
    f = ca.vertcat(al * al * s - y[1] + 0.3 * s * (s * s + y[1] ** 2),
                   s + al * al * y[1] + 0.3 * y[1] * (s * s + y[1] ** 2) + s * s)
    phi = ca.Function('phi', [y, ca.SX.sym('w', 0), al], [f, ca.SX(0, 1)])
    hopf = first_lyapunov(ReducedForms(phi).at([0.0, 0.0], [], 0.0))
    assert hopf.dmu_da == pytest.approx(0.0, abs=1e-14)     # mu = a^2: stationary at 0
    hopf1 = first_lyapunov(ReducedForms(phi).at([0.5, 0.0], [], 0.5))
    assert hopf1.dmu_da == pytest.approx(2 * 0.5, rel=1e-12)
    assert hopf1.re_lambda == pytest.approx(0.25, rel=1e-12)
