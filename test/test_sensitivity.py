# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Exact eigenvalue sensitivities (issue 19) against central differences of our own eigenvalues.

The reference is the project's eigenvalue itself, moved by a central difference: a vehicle
rebuilt with the parameter at nominal +- h, +- 2h (fourth-order Richardson), its steady state
solved again to the rounding floor, the eigenvalue nearest the nominal one. Compared only where
the mode is well separated (its nearest neighbour farther than a quarter of its modulus), to
1e-6 relative (plus the eigenvalues' own rounding divided by h).
"""

import math
import subprocess
import sys

import numpy as np
import pytest

from mp3_analysis.sensitivity.analysis import critical_point, mode_rows
from mp3_analysis.sensitivity.exact import eigenpair, eigenvalue_derivatives
from mp3_analysis.sensitivity.keys import data_jacobian, select_ranges
from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.trim import newton, sweep
from mp3_sim.vehicle_params import load_vehicle

#: One key of each kind per vehicle: scalar, point component, inertia, tyre coefficient.
CASES = [
    ('mp3', 'simplified', ['steering.trail', 'rider.com.z', 'rider.mass',
                           'front_wheel.tyre.lateral.pKy1', 'main_body.inertia.ixx']),
    ('scooter_2w', 'full', ['steering.damping', 'aero.cd_area', 'rear_wheel.tyre.relaxation.c1',
                            'frame_twist.stiffness', 'rider_lean.upper_body.mass_share']),
    ('sport_2004', 'simplified', ['steering.caster', 'rider.com.x',
                                  'front_wheel.tyre.lateral.pKy1']),
    ('sharp_1971', 'simplified', None),          # no ranges: checked on a tyre number below
]
SPEED = 20.0
REL = 1e-6


def _eigenvalue(model, key, value, start, target):
    moved = Model(model.vehicle.with_overrides({key: value}), model.variant, compiled=False)
    t = newton(moved, start.speed, start.radius, start.x, start.z, start.u, tol=1e-14)
    assert t.residual < 1e-9        # (1e-14 asks for the rounding floor: the best iterate)
    lam = np.linalg.eigvals(t.linearize()[0])
    return lam[np.argmin(np.abs(lam - target))]


def _central(model, key, nominal, h, start, target):
    f = {s: _eigenvalue(model, key, nominal + s * h, start, target) for s in (-2, -1, 1, 2)}
    return (8 * (f[1] - f[-1]) - (f[2] - f[-2])) / (12 * h)


def _separated_modes(a):
    lam = np.linalg.eigvals(a)
    out = []
    for z in lam[lam.imag > 0.5]:
        others = lam[lam != z]
        if np.min(np.abs(others - z)) > 0.25 * abs(z) and abs(z) > 1.0:
            out.append(z)
    return out


@pytest.mark.parametrize('name,variant,names', [c for c in CASES if c[2]])
def test_exact_derivatives_match_central_differences(name, variant, names):
    model = Model(load_vehicle(name), variant, compiled=False)
    t = sweep(model, [SPEED])[0]
    t = newton(model, SPEED, math.inf, t.x, t.z, t.u, tol=1e-14)
    a, _b = t.linearize()
    modes = _separated_modes(a)
    assert modes
    keys = data_jacobian(model, select_ranges(model.vehicle, names))
    for target in modes[:3]:
        pair = eigenpair(a, target)
        d_p, _d_v = eigenvalue_derivatives(t, pair)
        for key in keys:
            exact = d_p @ key.dp
            h = 1e-3 * (key.high - key.low)
            fd = _central(model, key.key, key.nominal, h, t, pair.value)
            # the difference cannot resolve below the eigenvalues' own rounding (~1e-11 |l|)
            floor = 1e-11 * abs(pair.value) / h
            assert abs(exact - fd) <= REL * abs(exact) + floor, (key.key, pair.value, exact, fd)


def test_speed_derivative_and_critical_speed():
    """Check d lambda/dV against a speed difference, dv*/dp against the moved critical speed."""
    model = Model(load_vehicle('mp3'), 'simplified', compiled=False)
    sw = EigenSweep(model, np.arange(4.0, 12.01, 0.5))
    crossing = [c for c in sw.crossings() if c['mode'] == 'weave'][0]
    trim, pair = critical_point(sw, crossing)
    key = data_jacobian(model, select_ranges(model.vehicle, ['steering.trail']))[0]
    d_p, d_v = eigenvalue_derivatives(trim, pair)
    h = 1e-3
    lam = [_speed_eigenvalue(model, trim, trim.speed + s * h, pair.value) for s in (-1, 1)]
    assert abs(d_v - (lam[1] - lam[0]) / (2 * h)) <= 1e-6 * abs(d_v)
    dv_dp = -(d_p @ key.dp).real / d_v.real
    dk = 1e-3 * (key.high - key.low)
    moved = []
    for s in (-1, 1):
        other = Model(model.vehicle.with_overrides({key.key: key.nominal + s * dk}),
                      'simplified', compiled=False)
        moved.append([c for c in EigenSweep(other, np.arange(4.0, 12.01, 0.5)).crossings()
                      if c['mode'] == 'weave'][0]['speed_mps'])
    assert dv_dp == pytest.approx((moved[1] - moved[0]) / (2 * dk), rel=1e-5)


def _speed_eigenvalue(model, start, speed, target):
    t = newton(model, speed, start.radius, start.x, start.z, start.u, tol=1e-14)
    lam = np.linalg.eigvals(t.linearize()[0])
    return lam[np.argmin(np.abs(lam - target))]


def test_no_mode_rows_where_no_root_is_the_mode():
    """A speed where no root is the mode has no row (not the root nearest a nan target)."""
    model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    sw = EigenSweep(model, [10.0, 14.0, 18.0, 22.0])
    series = sw.mode_series('capsize')
    absent = {float(v) for v in sw.speeds[~np.isfinite(series)]}
    assert absent, 'the scooter_2w capsize is named at every speed: pick other speeds'
    keys = data_jacobian(model, select_ranges(model.vehicle, ['steering.trail']))
    rows = mode_rows(sw, keys, modes=('capsize',))
    assert {r['speed_mps'] for r in rows} == {float(v) for v in sw.speeds} - absent
    for r in rows:
        lam = series[list(sw.speeds).index(r['speed_mps'])]
        assert (r['re'], r['im']) == pytest.approx((lam.real, abs(lam.imag)), rel=1e-12)


def test_unranged_vehicle_and_bad_input():
    model = Model(load_vehicle('sharp_1971'), 'simplified', compiled=False)
    assert select_ranges(model.vehicle) == []
    for argv, text in ((['mp3', '--parameters', 'no.such.key'], "unknown parameter 'no.such.key'"),
                       (['sport_2004', '--parameters', 'front_wheel.tyre.lateral.pDy2'],
                        'empty range')):
        res = subprocess.run([sys.executable, '-W', 'ignore::UserWarning', '-m', 'mp3_analysis',
                              'sensitivity', *argv],
                             capture_output=True, text=True)
        assert res.returncode == 2
        assert len(res.stderr.strip().splitlines()) == 1 and text in res.stderr


def test_exact_derivatives_in_a_steady_turn_of_a_modified_vehicle():
    """Exact derivatives in a leaning steady state of a modified vehicle.

    R = 100 m, 25 m/s, scooter_2w with trail 0.1 m and a 95 kg rider: the steady state's own
    dependence on p (implicit-function theorem) is no longer the upright one. The central
    differences scatter by ~1e-6 relative with h here (the turn's trims carry more
    rounding), so the bound is the issue's 1e-5.
    """
    vehicle = load_vehicle('scooter_2w').with_overrides({'steering.trail': 0.1,
                                                         'rider.mass': 95.0})
    model = Model(vehicle, 'simplified', compiled=False)
    t = sweep(model, [25.0], 100.0)[0]
    t = newton(model, 25.0, 100.0, t.x, t.z, t.u, tol=1e-14)
    a, _b = t.linearize()
    modes = _separated_modes(a)
    assert modes
    keys = data_jacobian(model, select_ranges(model.vehicle, ['steering.trail', 'rider.com.z',
                                                              'main_body.com.x']))
    for target in modes[:3]:
        pair = eigenpair(a, target)
        d_p, _d_v = eigenvalue_derivatives(t, pair)
        for key in keys:
            exact = d_p @ key.dp
            fd = _central(model, key.key, key.nominal, 3e-3 * (key.high - key.low), t,
                          pair.value)
            assert abs(exact - fd) <= 1e-5 * abs(exact), (key.key, pair.value, exact, fd)
