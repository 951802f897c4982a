# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sharp (1971) standard machine: the tyred two-wheeler against published eigenvalues.

Reference: R.S. Sharp, J. Mech. Eng. Sci. 13(5) (1971) 316-329, Tables 1-3 (model 1), copied
in config/reference/sharp1971.yaml. Acceptance (issue 15): at all eight speeds 10-160 ft/s,
weave and wobble real parts within 0.6 1/s and frequencies within 6 %, capsize real parts
within 0.3 1/s, capsize mildly divergent (0 < re < 0.3 1/s) from 50 ft/s on; weave
stabilising near 6 m/s, capsize destabilising near 10 m/s. Matching uses no mode labels:
each published eigenvalue goes to the nearest root of the right kind (real / complex) of the
out-of-plane block of A, and the match must be unambiguous.
"""

import math

import numpy as np
import pytest
from scipy.linalg import expm

from mp3_analysis.validation import sharp1971 as val
from mp3_sim.errors import InputError
from mp3_sim.model import Model
from mp3_sim.simulate import simulate
from mp3_sim.trim import straight
from mp3_sim.vehicle_params import load_vehicle

LBF = 4.4482216152605
# a published eigenvalue is matched unambiguously when the second-nearest root of its kind is
# at least this many times farther away than the nearest
MARGIN = 5.0


@pytest.fixture(scope='module')
def model():
    return val.sharp_model()


@pytest.fixture(scope='module')
def rows(model):
    return val.compare(model)


def test_reference_copied_into_the_repository():
    ref = val.load_reference()
    assert ref['speeds'] == pytest.approx([10 * val.FT, 20 * val.FT, 30 * val.FT, 50 * val.FT,
                                           70 * val.FT, 100 * val.FT, 130 * val.FT,
                                           160 * val.FT])
    assert ref['wobble'][0] == -5.20 + 55.7j and ref['capsize'][-1] == 0.04


def test_straight_running_splits_by_mirror_symmetry(rows):
    assert len(rows) == 24 and all(r['converged'] for r in rows)
    assert max(r['coupling'] for r in rows) < 1e-12


def test_matches_are_unambiguous(rows):
    for r in rows:
        assert r['margin'] > MARGIN, r
    for v in {r['speed_mps'] for r in rows}:
        ours = [r['ours'] for r in rows if r['speed_mps'] == v]
        assert len({complex(round(z.real, 9), round(z.imag, 9)) for z in ours}) == 3


@pytest.mark.parametrize('mode', ['weave', 'wobble'])
def test_oscillatory_modes_within_the_acceptance_bounds(rows, mode):
    sel = [r for r in rows if r['mode'] == mode]
    assert len(sel) == 8
    for r in sel:
        assert abs(r['d_re']) <= 0.6, r
        assert abs(r['d_freq_rel']) <= 0.06, r
    # what is actually reached: the printed digits (rounding of the 1971 values)
    assert max(abs(r['d_re']) for r in sel) < 0.02
    assert max(abs(r['d_freq_rel']) for r in sel) < 0.01


def test_capsize_within_the_acceptance_bounds(rows):
    sel = [r for r in rows if r['mode'] == 'capsize']
    assert len(sel) == 8
    for r in sel:
        assert abs(r['ours'].imag) == 0.0
        assert abs(r['d_re']) <= 0.3, r
        if r['speed_ftps'] >= 50 - 1e-9:
            assert 0.0 < r['ours'].real < 0.3, r
    assert max(abs(r['d_re']) for r in sel) < 0.02


def test_critical_speeds(model):
    crit = val.critical_speeds(model)
    found = {(m, d): v for m, v, d in crit}
    assert set(found) == {('weave', 'stabilising'), ('capsize', 'destabilising')}
    assert found[('weave', 'stabilising')] == pytest.approx(6.0, abs=0.3)
    assert found[('capsize', 'destabilising')] == pytest.approx(10.0, abs=1.5)
    # the matched roots really cross there
    for (mode, _d), v in found.items():
        ref = val.load_reference()
        assert abs(val.matched_real_part(model, ref, mode, v)) < 1e-6


def test_front_load_from_the_geometry_is_sharps():
    """Z_f = 226 lbf (Appendix 3) from the file's mass distribution and wheelbase."""
    v = load_vehicle('sharp_1971')
    front_lbf = v.static_front_share() * v.total_mass() / 14.593903 * 32.174   # slug g
    assert front_lbf == pytest.approx(226.0, rel=3e-3)
    m = Model(v, 'simplified', compiled=False)
    trim = straight(m, 10.0)
    assert m.outputs(trim.x, trim.z, trim.u)['front.fz'] == pytest.approx(226.0 * LBF,
                                                                           rel=3e-3)


def _worst(model):
    rows = val.compare(model)
    osc = [r for r in rows if r['mode'] != 'capsize']
    return (max(abs(r['d_re']) for r in osc), max(abs(r['d_freq_rel']) for r in osc),
            max(abs(r['d_re']) for r in rows if r['mode'] == 'capsize'))


def test_the_other_sign_readings_miss_the_tables():
    """The sign resolution of the vehicle file's header, checked: each alternative fails."""
    base = load_vehicle('sharp_1971')
    eps, tn = base.get('steering.caster'), 0.38 * val.FT
    flipped_ixz = base.with_overrides({'main_body.inertia.ixz': -1.735447})
    mechanical_trail = base.with_overrides({
        'steering.trail': tn, 'wheelbase': base.get('wheelbase') + tn / math.cos(eps) - tn})
    d_re, d_f, _ = _worst(Model(flipped_ixz, 'simplified', compiled=False))
    assert d_re > 0.6
    d_re, d_f, _ = _worst(Model(mechanical_trail, 'simplified', compiled=False))
    assert d_f > 0.06


def test_simulation_follows_the_linearization(model):
    """A small steer-rate kick: RK4 simulation against expm(A t) of the same model."""
    trim = straight(model, 50 * val.FT)
    a, _ = model.linearize(trim.x, trim.z, trim.u)
    dx = np.zeros(model.nx)
    dx[model.index('delta_dot')] = 1e-3
    res = simulate(model, 0.5, x0=trim.x + dx, inputs=tuple(trim.u), dt=1e-3)
    assert res.ok()
    lay = res.layout
    lat = [model.index(n) for n in val.LATERAL_STATES]
    for k in (100, 250, 500):
        sim = res.states[k][lay.npose:lay.npose + model.nx] - trim.x
        lin = expm(a * res.t[k]) @ dx
        assert np.max(np.abs(sim[lat] - lin[lat])) < 2e-3 * np.max(np.abs(lin[lat])) + 1e-9


def test_rigid_frame_and_spin_only_wheels_are_checked(tmp_path):
    text = open(load_vehicle('sharp_1971').path, encoding='utf-8').read()
    bad = tmp_path / 'bad.yaml'
    bad.write_text(text.replace('  spin_inertia: {value: 0.7185835',
                                '  mass: 5.0\n  spin_inertia: {value: 0.7185835'))
    with pytest.raises(InputError, match=r'front_wheel\.spin_inertia excludes'):
        load_vehicle(str(bad))
    bad.write_text(text + 'rear_unit: {mass: 1.0}\n')
    with pytest.raises(InputError, match=r"rear_unit given for 'frame: rigid'"):
        load_vehicle(str(bad))
    with pytest.raises(InputError, match='simplified'):
        Model(load_vehicle('sharp_1971'), 'full', compiled=False)


def test_validation_page(tmp_path):
    text = val.write_page(str(tmp_path), speeds=np.arange(2.0, 50.0, 4.0))
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ['sharp1971.md', 'sharp1971_freq.csv', 'sharp1971_freq.png',
                     'sharp1971_re.csv', 'sharp1971_re.png', 'sharp1971_root_locus.csv',
                     'sharp1971_root_locus.png', 'sharp1971_table.csv']
    assert '| 160 | wobble | -0.820 +57.500j |' in text
    assert 'weave stabilising at 5.93' in text and 'capsize destabilising at 10.98' in text
