# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The virtual-power (Kane) equations the models use equal Lagrange's equations by AD."""

import casadi as ca
import numpy as np
import pytest

from mp3_sim import tyre_adapter
from mp3_sim.vehicle_model import _Builder
from mp3_sim.vehicle_params import load_vehicle


@pytest.mark.parametrize('name, variant', [('mp3', 'full'), ('scooter_2w', 'simplified'),
                                           ('sport_2004', 'full'),
                                           ('benchmark_bicycle', 'simplified')])
def test_kane_form_equals_lagrange(name, variant):
    vehicle = load_vehicle(name)
    builder = _Builder(vehicle, variant, tyre_adapter.load_vehicle_tyres(vehicle), None)
    builder.build()
    system = builder.sys
    b1, h1 = system.equations()
    b2, h2 = system.lagrange_terms()     # d/dt dT/dq' - dT/dq, all by AD (paper eq. 1)
    syms = ca.symvar(ca.vertcat(ca.vec(b1), h1, ca.vec(b2), h2))
    fun = ca.Function('diff', [ca.vertcat(*syms)], [b1 - b2, h1 - h2, h2])
    rng = np.random.default_rng(11)
    for _ in range(5):
        db, dh, h = (np.array(a) for a in fun(rng.normal(size=len(syms))))
        assert np.max(np.abs(db)) == 0.0
        assert np.max(np.abs(dh)) <= 1e-12 * max(1.0, np.max(np.abs(h)))
