# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""``.tir`` reader/writer and the MF 5.2 / 6.1 / 6.2 equations against closed forms."""

import math
import re

import numpy as np
import pytest

from mp3_sim.errors import InputError
from mp3_sim.tyre import list_tyres, load_tyre
from mp3_sim.tyre.magic_formula import MagicFormulaTyre
from mp3_sim.tyre.tir import read_tir, write_tir

TIRS = [p for p in list_tyres() if p.endswith('.tir')]

MF52 = """[MDI_HEADER]
FILE_TYPE = 'tir'
FILE_VERSION = 3.0
$ a comment line
[UNITS]
LENGTH = 'millimeter'
FORCE = 'kilonewton'
ANGLE = 'degrees'
MASS = 'kg'
TIME = 'second'
[MODEL]
PROPERTY_FILE_FORMAT = 'PAC2002'
FITTYP = 6 $ old PAC2002 code
TYRESIDE = 'LEFT'
USE_MODE = 14
[DIMENSION]
UNLOADED_RADIUS = 300.0 $ mm
WIDTH = 120
[VERTICAL]
FNOMIN = 1.1 $ kN
VERTICAL_STIFFNESS = 130.0 $ kN/mm -> 1.3e8 N/m
[SLIP_ANGLE_RANGE]
ALPMIN = -15
ALPMAX = 15
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.6
PDX1 = 1.3
PDX2 = -0.05
PEX1 = 0.1
PKX1 = 25.0
PKX2 = -4.0
PKX3 = 0.3
PTX1 = 1.2
PTX2 = 0.0
PTX3 = 0.0
RBX1 = 13.0
RBX2 = 11.0
RCX1 = 1.1
[LATERAL_COEFFICIENTS]
PCY1 = 1.3
PDY1 = 1.25
PDY2 = -0.1
PDY3 = 2.0
PEY1 = -0.8
PKY1 = -18.0
PKY2 = 2.2
PKY3 = 0.3
PVY3 = -0.6
PTY1 = 2.0
PTY2 = 2.5
RBY1 = 8.0
RBY2 = 8.0
RCY1 = 1.05
[ALIGNING_COEFFICIENTS]
QBZ1 = 10.0
QCZ1 = 1.1
QDZ1 = 0.1
QEZ1 = -1.0
[SHAPE]
{radial width}
 1.0 0.0
 1.0 0.4
"""


@pytest.fixture
def mf52(tmp_path):
    path = tmp_path / 'car52.tir'
    path.write_text(MF52)
    return path


def test_units_converted_to_si(mf52):
    tir = read_tir(mf52)
    assert tir.get('UNLOADED_RADIUS') == pytest.approx(0.3)
    assert tir.get('WIDTH') == pytest.approx(0.12)
    assert tir.get('FNOMIN') == pytest.approx(1100.0)
    assert tir.get('VERTICAL_STIFFNESS') == pytest.approx(130.0 * 1e3 / 1e-3)
    assert tir.get('ALPMAX') == pytest.approx(math.radians(15))
    assert tir.get('PKY1') == -18.0          # MF coefficients are dimensionless
    assert tir.get('TYRESIDE') == 'LEFT'
    assert tir.tables['SHAPE'][0] == '{radial width}'


def test_round_trip_is_exact(mf52, tmp_path):
    for src in [mf52] + TIRS:
        a = read_tir(src)
        out = tmp_path / 'rt.tir'
        write_tir(a, out)
        b = read_tir(out)
        assert a.values() == b.values(), src
        assert list(a.sections) == list(b.sections)
        assert a.tables == b.tables
        # and again: writing the re-read file gives the same text
        assert write_tir(b) == write_tir(read_tir(out))


def test_mf52_closed_forms(mf52):
    t = MagicFormulaTyre(read_tir(mf52))
    assert t.version == 'MF52' and t.transient and t.use_mode == 14
    fz0 = 1100.0
    for fz in (500.0, 1100.0, 1700.0):
        kya = -18.0 * fz0 * math.sin(2 * math.atan(fz / (2.2 * fz0)))
        h = 1e-6
        slope = (t.forces(fz, 0.0, h, 0.0)[1] - t.forces(fz, 0.0, -h, 0.0)[1]) / (2 * h)
        assert slope == pytest.approx(kya, rel=1e-6)
        dfz = (fz - fz0) / fz0
        a = np.linspace(-1.0, 0.0, 20001)
        peak = np.max(np.abs(t.forces(fz + 0 * a, 0.0, a, 0.0)[1]))
        assert peak == pytest.approx((1.25 - 0.1 * dfz) * fz, rel=1e-6)
        kxk = fz * (25.0 - 4.0 * dfz) * math.exp(0.3 * dfz)
        slope_x = (t.forces(fz, h, 0.0, 0.0)[0] - t.forces(fz, -h, 0.0, 0.0)[0]) / (2 * h)
        assert slope_x == pytest.approx(kxk, rel=1e-6)
        # relaxation (MF 5.2, PTY/PTX)
        sk, sa = t.relaxation_lengths(fz, 10.0, 0.0)
        assert sa == pytest.approx(2.0 * math.sin(2 * math.atan(fz / (2.5 * fz0))) * 0.3)
        assert sk == pytest.approx(fz * 1.2 * 0.3 / fz0)
    # camber thrust to the lean side with PVY3 < 0; camber 0.8 rad with PDY3 = 2 stays finite
    assert t.forces(fz0, 0.0, 0.0, 0.2)[1] < 0
    assert np.all(np.isfinite(t.forces(fz0, 0.0, np.linspace(-0.5, 0.5, 11), 0.8)[1]))


def test_mirroring(mf52):
    left = load_tyre(str(mf52), side='left')
    right = load_tyre(str(mf52), side='right')
    assert not left.mirrored and right.mirrored
    args = (1100.0, 0.05, 0.04, 0.1, 10.0)
    fl, fr = left.forces(*args), right.forces(1100.0, 0.05, -0.04, -0.1, 10.0)
    assert fr[0] == pytest.approx(fl[0])
    for i in (1, 2, 3):
        assert fr[i] == pytest.approx(-fl[i])


def _independent_mf61_kya(text, fz, gamma):
    """Kya of MF 6.1 (Pacejka 2012 eq. 4.E25) from the raw file text, no reader involved."""
    def num(key, default=0.0):
        m = re.search(rf'^\s*{key}\s*=\s*([-+0-9.eE]+)', text, re.M)
        return float(m.group(1)) if m else default
    fz0 = num('FNOMIN') * num('LFZO', 1.0)
    gs = math.sin(gamma)
    return num('PKY1') * fz0 * (1 - num('PKY3') * abs(gs)) * math.sin(
        num('PKY4') * math.atan(fz / ((num('PKY2') + num('PKY5') * gs ** 2) * fz0))) \
        * num('LKY', 1.0), num('PDY1'), num('PDY2'), fz0


@pytest.mark.parametrize('path', TIRS)
def test_shipped_tir_closed_forms(path):
    text = open(path).read()
    t = load_tyre(path)
    assert t.version in ('MF61', 'MF62') and t.crown_radius > 0
    import casadi as ca
    a = ca.SX.sym('a')
    fy = t.forces(1.0 * t.fz_nominal, 0.0, a, 0.0, 10.0)[1]
    dfy = ca.Function('d', [a], [ca.jacobian(fy, a)])
    for fz in (0.6 * t.fz_nominal, t.fz_nominal, 1.4 * t.fz_nominal):
        kya, pdy1, pdy2, fz0 = _independent_mf61_kya(text, fz, 0.0)
        h = 1e-6
        slope = (t.forces(fz, 0.0, h, 0.0)[1] - t.forces(fz, 0.0, -h, 0.0)[1]) / (2 * h)
        assert slope == pytest.approx(kya, rel=1e-6)
        assert t.cornering_stiffness(fz) == pytest.approx(kya, rel=1e-6)   # load clamp: 1e-7
        al = np.linspace(-1.2, 0.0, 24001)
        peak = np.max(np.abs(t.forces(fz + 0 * al, 0.0, al, 0.0)[1]))
        mu = pdy1 + pdy2 * (fz - fz0) / fz0
        cy = float(re.search(r'^\s*PCY1\s*=\s*([-+0-9.eE]+)', text, re.M).group(1))
        if cy > 1:
            assert peak == pytest.approx(mu * fz, rel=1e-6)
    # exact derivative through CasADi equals the closed form too
    kya0 = _independent_mf61_kya(text, t.fz_nominal, 0.0)[0]
    assert float(dfy(0.0)) == pytest.approx(kya0, rel=1e-6)
    # camber stiffness and large camber
    g = np.linspace(-0.8, 0.8, 81)
    fy_g = t.forces(t.fz_nominal, 0.0, 0.0, g)[1]
    assert np.all(np.isfinite(fy_g)) and fy_g[-1] < -0.3 * t.fz_nominal
    np.testing.assert_allclose(fy_g, -fy_g[::-1], atol=1e-8 * t.fz_nominal)


def _bad(tmp_path, text, name='bad.tir'):
    p = tmp_path / name
    p.write_text(text)
    with pytest.raises(InputError) as exc:
        load_tyre(str(p))
    return str(exc.value)


def test_bad_files(tmp_path):
    msg = _bad(tmp_path, MF52.replace('PKY1 = -18.0\n', ''))
    assert 'PKY1' in msg and 'missing' in msg
    msg = _bad(tmp_path, MF52.replace('PDY1 = 1.25', 'PDY1 = 1.2.5'))
    assert re.search(r'bad\.tir:\d+', msg) and 'bad number' in msg
    line = MF52.splitlines().index('PDY1 = 1.25') + 1
    assert f'bad.tir:{line}' in msg
    msg = _bad(tmp_path, MF52.replace('FITTYP = 6 ', 'FITTYP = 77 '))
    assert 'FITTYP' in msg and 'bad.tir:' in msg
    msg = _bad(tmp_path, MF52.replace("LENGTH = 'millimeter'", "LENGTH = 'cubit'"))
    assert 'LENGTH' in msg
    msg = _bad(tmp_path, MF52.replace('[VERTICAL]', '[VERTICAL'))
    assert 'section' in msg


def test_fittyp_62_and_use_mode(tmp_path):
    src = [p for p in TIRS if 'front' in p][0]
    text = open(src).read()
    p62 = tmp_path / 'f62.tir'
    p62.write_text(re.sub(r'FITTYP\s*=\s*61\.0', 'FITTYP = 62', text))
    t61, t62 = load_tyre(src), load_tyre(str(p62))
    assert t61.version == 'MF61' and t62.version == 'MF62'
    assert t62.forces(900.0, 0.03, 0.05, 0.4) == t61.forces(900.0, 0.03, 0.05, 0.4)
    p3 = tmp_path / 'u3.tir'
    p3.write_text(re.sub(r'USE_MODE\s*=\s*14\.0', 'USE_MODE = 3', text))
    t3 = load_tyre(str(p3))
    assert not t3.transient
    fx, fy = t3.forces(900.0, 0.03, 0.05, 0.0)[:2]
    assert (fx, fy) == t61.pure_forces(900.0, 0.03, 0.05, 0.0)
