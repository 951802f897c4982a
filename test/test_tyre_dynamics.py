# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Transient slip states, symbolic evaluation and toroidal contact geometry."""

import math

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import solve_ivp

from mp3_sim.symbolic import ops_for
from mp3_sim.tyre import list_tyres, load_tyre, toroidal_contact

ALL = [p for p in list_tyres()]


@pytest.mark.parametrize('path', ALL)
def test_step_reaches_one_minus_1_over_e_after_one_relaxation_length(path):
    t = load_tyre(path)
    fz, vx, gamma, alpha = t.fz_nominal, 12.0, 0.0, 0.002
    vsy = math.tan(alpha) * vx           # slip-angle step at t = 0
    sk, sa = t.relaxation_lengths(fz, vx, gamma)
    speed = math.hypot(vx, t.v_eps)      # the smoothed |V| the state equation uses
    t_sigma = sa / speed                 # time to roll one relaxation length

    def rhs(_t, y):
        return t.slip_state_rhs(y, 0.0, vsy, vx, fz, gamma)
    sol = solve_ivp(rhs, (0, 10 * t_sigma), [0.0, 0.0], rtol=1e-11, atol=1e-14,
                    dense_output=True)
    k_ss, a_ss = t.steady_slips(0.0, vsy, vx)    # final value (|V| smoothed as the states)
    assert a_ss == pytest.approx(alpha, rel=1e-4)
    fy_final = t.forces(fz, k_ss, a_ss, gamma, vx)[1]

    def fy_at(time):
        kt, at = t.transient_slips(sol.sol(time), vx, fz, gamma)
        return t.forces(fz, kt, at, gamma, vx)[1]
    # alpha' is exactly first order; the force is its (nearly linear) image at a small step
    kt, at = t.transient_slips(sol.sol(t_sigma), vx, fz, gamma)
    assert math.tan(at) == pytest.approx(math.tan(a_ss) * (1 - math.exp(-1)), rel=1e-7)
    assert fy_at(t_sigma) / fy_final == pytest.approx(1 - math.exp(-1), abs=2e-3)
    assert fy_at(10 * t_sigma) / fy_final == pytest.approx(1 - math.exp(-10), abs=1e-6)
    assert 0.01 <= sa <= 0.6 and 0.0 < sk < 0.6


def test_state_equations_well_posed_at_standstill():
    t = load_tyre('mp3_front_120_70_12')
    fz = t.fz_nominal
    for vx in (0.0, 1e-9, -0.0):
        d = t.slip_state_rhs([0.01, -0.02], 0.1, -0.1, vx, fz, 0.3)
        assert np.all(np.isfinite(d))
        k, a = t.transient_slips([0.01, -0.02], vx, fz, 0.3, vsx=0.1, vsy=-0.1)
        assert math.isfinite(k) and math.isfinite(a)
    # at standstill a deflection decays (slowly) instead of growing: the spring is stable
    d = t.slip_state_rhs([0.0, 0.01], 0.0, 0.0, 0.0, fz, 0.0)
    assert d[1] < 0
    # low-speed damping opposes the slip velocity and vanishes at speed
    fy_slow = t.forces(fz, *t.transient_slips([0, 0], 0.0, fz, 0.0, vsx=0.0, vsy=0.05), 0.0,
                       0.0)[1]
    assert fy_slow < 0
    k, a = t.transient_slips([0, 0], 20.0, fz, 0.0, vsx=0.0, vsy=0.05)
    assert abs(a) < 1e-30


def test_steady_state_of_the_states_is_the_steady_slip():
    t = load_tyre('sharp2004_rear_180_55_ZR17')
    fz, vx, g = 1500.0, 15.0, 0.3
    vsx, vsy = -0.3, 0.6
    k_ss, a_ss = t.steady_slips(vsx, vsy, vx)
    y = t.state_for_slips(k_ss, a_ss, fz, vx, g)
    np.testing.assert_allclose(t.slip_state_rhs(y, vsx, vsy, vx, fz, g), 0.0, atol=1e-12)
    k, a = t.transient_slips(y, vx, fz, g)
    assert k == pytest.approx(k_ss) and a == pytest.approx(a_ss)
    assert k_ss == pytest.approx(0.3 / math.hypot(15.0, t.v_eps))


@pytest.mark.parametrize('path', ALL)
def test_one_implementation_for_numpy_and_casadi(path):
    t = load_tyre(path)
    fz, k, a, g, v = (ca.SX.sym(n) for n in ('fz', 'k', 'a', 'g', 'v'))
    out = ca.vertcat(*t.forces(fz, k, a, g, v), *t.relaxation_lengths(fz, v, g))
    f = ca.Function('f', [fz, k, a, g, v], [out, ca.jacobian(out, ca.vertcat(fz, k, a, g))])
    rng = np.random.default_rng(1)
    n = 40
    x = np.array([rng.uniform(0.3, 2.0, n) * t.fz_nominal, rng.uniform(-0.2, 0.2, n),
                  rng.uniform(-0.3, 0.3, n), rng.uniform(-0.8, 0.8, n),
                  rng.uniform(0.5, 40, n)])
    num = np.vstack([*t.forces(*x[:4], x[4]), *t.relaxation_lengths(x[0], x[4], x[3])])
    for i in range(n):
        val, jac = f(*x[:, i])
        np.testing.assert_allclose(np.array(val).ravel(), num[:, i], rtol=1e-11, atol=1e-9)
        assert np.all(np.isfinite(np.array(jac)))
    # smooth through fz -> 0 and negative loads (tyre off the ground): finite and tiny
    val, jac = f(-50.0, 0.05, 0.05, 0.2, 10.0)
    assert np.all(np.isfinite(np.array(jac)))
    assert np.all(np.abs(np.array(val)[:2]) < 0.01 * t.fz_nominal)
    # transient states, symbolic
    s = ca.SX.sym('s', 2)
    d = t.slip_state_rhs(s, k, a, v, fz, g)
    assert d.shape == (2, 1)
    kt, at = t.transient_slips(s, v, fz, g, vsx=k, vsy=a)
    assert isinstance(at, ca.SX)


def _numeric_lowest_point(center, axis, radius, rho):
    """Brute-force the lowest point of the torus surface (independent of the closed form)."""
    a = np.asarray(axis) / np.linalg.norm(axis)
    e1 = np.cross(a, [0, 0, 1.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(a, e1)
    th, ph = np.meshgrid(np.linspace(0, 2 * np.pi, 721), np.linspace(0, 2 * np.pi, 721))
    ring = (np.cos(th)[..., None] * e1 + np.sin(th)[..., None] * e2)
    pts = np.asarray(center) + (radius - rho) * ring \
        + rho * (np.cos(ph)[..., None] * ring + np.sin(ph)[..., None] * a)
    i = np.unravel_index(np.argmin(pts[..., 2]), pts.shape[:2])
    return pts[i]


@pytest.mark.parametrize('gamma', [0.0, 0.3, -0.7])
def test_toroidal_contact_geometry(gamma):
    R, rho, h, psi = 0.3, 0.06, 0.29, 0.4
    # axle: heading psi, leaning right by gamma (left end up)
    axis = np.array([-math.sin(psi) * math.cos(gamma), math.cos(psi) * math.cos(gamma),
                     math.sin(gamma)])
    center = np.array([1.0, 2.0, h])
    ops = ops_for(center)
    point, pen, cam, (xc, yc) = toroidal_contact(center, axis, R, rho, ops)
    assert cam == pytest.approx(gamma)
    assert pen == pytest.approx((R - rho) * math.cos(gamma) + rho - h)
    low = _numeric_lowest_point(center, axis, R, rho)
    assert np.linalg.norm(point[:2] - low[:2]) < 2e-3
    assert -low[2] == pytest.approx(pen, abs=1e-4)
    np.testing.assert_allclose(xc, [math.cos(psi), math.sin(psi), 0], atol=1e-12)
    np.testing.assert_allclose(yc, [-math.sin(psi), math.cos(psi), 0], atol=1e-12)
    # leaning right, the centre is to the right of the contact: point - centre = (R - rho)
    # sin(gamma) along +yc; relative to the thin-disc contact (R sin(gamma)) the toroidal
    # contact has migrated by rho sin(gamma) towards the lean side (-yc)
    assert np.dot(point[:2] - center[:2], yc[:2]) == pytest.approx((R - rho) * math.sin(gamma))
    thin = toroidal_contact(center, axis, R, 0.0, ops)[0]
    assert np.dot(thin[:2] - center[:2], yc[:2]) == pytest.approx(R * math.sin(gamma))
    assert np.dot(point[:2] - thin[:2], yc[:2]) == pytest.approx(-rho * math.sin(gamma))
    # thin-disc limit
    _p, pen0, _c, _f = toroidal_contact(center, axis, R, 0.0, ops)
    assert pen0 == pytest.approx(R * math.cos(gamma) - h)
    # symbolic: same numbers
    c, ax = ca.SX.sym('c', 3), ca.SX.sym('ax', 3)
    out = toroidal_contact(c, ax, R, rho, ops_for(c))
    f = ca.Function('g', [c, ax], [out[0], out[1], out[2]])
    p2, pen2, cam2 = f(center, axis)
    np.testing.assert_allclose(np.array(p2).ravel(), point, atol=1e-12)
    assert float(pen2) == pytest.approx(pen) and float(cam2) == pytest.approx(cam)
