# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""A complete MF 6.1 ``.tir`` against a separate transcription of Pacejka (2012) pure slip.

``test/data/mf61_car_205_55R16.tir`` has every standard section (written for this project).
The reference below is test-only code written straight from H.B. Pacejka, *Tire and Vehicle
Dynamics*, 3rd ed. (2012) §4.3.2: eqs. 4.E1-4.E8 (load, pressure, camber, slip-speed scaling),
4.E9-4.E18 (Fx0), 4.E19-4.E30 (Fy0) and 4.E31-4.E49 (Mz0), with zeta_i = 1 (no turn slip),
forward rolling, and its own reader of the file text. It shares no code with
``mp3_sim.tyre``; the command line's numbers are compared with it.
"""

import csv
import io
import math
import re
import subprocess
import sys
from contextlib import redirect_stdout

import numpy as np
import pytest

from conftest import REPO
from mp3_analysis.cli.parser import main
from mp3_sim.tyre import load_tyre
from mp3_sim.tyre.tir import read_tir, write_tir

TIR = f'{REPO}/test/data/mf61_car_205_55R16.tir'
STANDARD_SECTIONS = (
    'MDI_HEADER', 'UNITS', 'MODEL', 'DIMENSION', 'OPERATING_CONDITIONS', 'INERTIA', 'VERTICAL',
    'STRUCTURAL', 'CONTACT_PATCH', 'INFLATION_PRESSURE_RANGE', 'VERTICAL_FORCE_RANGE',
    'LONG_SLIP_RANGE', 'SLIP_ANGLE_RANGE', 'INCLINATION_ANGLE_RANGE', 'SCALING_COEFFICIENTS',
    'LONGITUDINAL_COEFFICIENTS', 'OVERTURNING_COEFFICIENTS', 'LATERAL_COEFFICIENTS',
    'ROLLING_COEFFICIENTS', 'ALIGNING_COEFFICIENTS', 'TURNSLIP_COEFFICIENTS')


# --- the reference: Pacejka (2012) eqs. 4.E1-4.E49, pure slip --------------------------------
def coefficients(text):
    """Return {KEY: float} of the numeric keys outside [UNITS]/[MDI_HEADER] (SI file)."""
    out, section = {}, None
    for line in text.splitlines():
        line = line.split('$')[0].strip()
        head = re.match(r'^\[(\w+)\]$', line)
        if head:
            section = head.group(1)
        elif '=' in line and section not in ('UNITS', 'MDI_HEADER'):
            key, value = (s.strip() for s in line.split('=', 1))
            try:
                out[key] = float(value)
            except ValueError:
                pass
    return out


class Pacejka2012:
    """Pure-slip MF 6.1 from the book's equations (absent scaling factors 1, others 0)."""

    def __init__(self, c):
        self.c = c

    def __getattr__(self, key):
        if key.startswith('L') and key != 'LMUV' and key != 'LONGVL':
            return self.c.get(key, 1.0)
        return self.c.get(key, 0.0)

    def operating(self, fz, p, gamma, vs):
        fz0 = self.LFZO * self.FNOMIN                                     # 4.E1
        dfz = (fz - fz0) / fz0                                            # 4.E2a
        dpi = (p - self.NOMPRES) / self.NOMPRES                           # 4.E2b
        gs = math.sin(gamma)                                              # 4.E4
        decay = 1 + self.LMUV * vs / self.LONGVL                          # 4.E7
        lmux, lmuy = self.LMUX / decay, self.LMUY / decay
        prime = [10 * m / (1 + 9 * m) for m in (lmux, lmuy)]              # 4.E8, A_mu = 10
        return fz0, dfz, dpi, gs, (lmux, lmuy), prime

    def fx0(self, fz, kappa, gamma, p, vs=0.0):
        fz0, dfz, dpi, _gs, (lmux, _), (lmuxp, _) = self.operating(fz, p, gamma, vs)
        shx = (self.PHX1 + self.PHX2 * dfz) * self.LHX                    # 4.E17
        kx = kappa + shx                                                  # 4.E10
        cx = self.PCX1 * self.LCX                                         # 4.E11
        mux = (self.PDX1 + self.PDX2 * dfz) * (1 + self.PPX3 * dpi + self.PPX4 * dpi ** 2) \
            * (1 - self.PDX3 * gamma ** 2) * lmux                         # 4.E13
        dx = mux * fz                                                     # 4.E12
        ex = min((self.PEX1 + self.PEX2 * dfz + self.PEX3 * dfz ** 2)
                 * (1 - self.PEX4 * np.sign(kx)) * self.LEX, 1.0)         # 4.E14
        kxk = fz * (self.PKX1 + self.PKX2 * dfz) * math.exp(self.PKX3 * dfz) \
            * (1 + self.PPX1 * dpi + self.PPX2 * dpi ** 2) * self.LKX     # 4.E15
        bx = kxk / (cx * dx)                                              # 4.E16
        svx = fz * (self.PVX1 + self.PVX2 * dfz) * self.LVX * lmuxp       # 4.E18
        return dx * math.sin(cx * math.atan(bx * kx - ex * (bx * kx - math.atan(bx * kx)))) \
            + svx                                                         # 4.E9

    def fy0_terms(self, fz, alpha, gamma, p, vs=0.0):
        fz0, dfz, dpi, gs, (_, lmuy), (_, lmuyp) = self.operating(fz, p, gamma, vs)
        a_star = math.tan(alpha)                                          # 4.E3
        kya = self.PKY1 * fz0 * (1 + self.PPY1 * dpi) * (1 - self.PKY3 * abs(gs)) \
            * math.sin(self.PKY4 * math.atan(
                (fz / fz0) / ((self.PKY2 + self.PKY5 * gs ** 2) * (1 + self.PPY2 * dpi)))) \
            * self.LKY                                                    # 4.E25
        kyg0 = fz * (self.PKY6 + self.PKY7 * dfz) * (1 + self.PPY5 * dpi) * self.LKYC  # 4.E30
        svyg = fz * (self.PVY3 + self.PVY4 * dfz) * gs * self.LKYC * lmuyp  # 4.E29
        svy = fz * (self.PVY1 + self.PVY2 * dfz) * self.LVY * lmuyp + svyg  # 4.E28
        shy = (self.PHY1 + self.PHY2 * dfz) * self.LHY + (kyg0 * gs - svyg) / kya  # 4.E27
        ay = a_star + shy                                                 # 4.E20
        cy = self.PCY1 * self.LCY                                         # 4.E21
        muy = (self.PDY1 + self.PDY2 * dfz) * (1 + self.PPY3 * dpi + self.PPY4 * dpi ** 2) \
            * (1 - self.PDY3 * gs ** 2) * lmuy                            # 4.E23
        dy = muy * fz                                                     # 4.E22
        ey = min((self.PEY1 + self.PEY2 * dfz) * (1 + self.PEY5 * gs ** 2 - (
            self.PEY3 + self.PEY4 * gs) * np.sign(ay)) * self.LEY, 1.0)  # 4.E24
        by = kya / (cy * dy)                                              # 4.E26
        fy0 = dy * math.sin(cy * math.atan(by * ay - ey * (by * ay - math.atan(by * ay)))) \
            + svy                                                         # 4.E19
        return dict(fy0=fy0, kya=kya, shy=shy, svy=svy, by=by, cy=cy, lmuy=lmuy, gs=gs,
                    a_star=a_star, dfz=dfz, dpi=dpi, fz0=fz0)

    def fy0(self, fz, alpha, gamma, p, vs=0.0):
        return self.fy0_terms(fz, alpha, gamma, p, vs)['fy0']

    def mz0(self, fz, alpha, gamma, p, vs=0.0):
        y = self.fy0_terms(fz, alpha, gamma, p, vs)
        dfz, dpi, gs, lmuy, r0 = y['dfz'], y['dpi'], y['gs'], y['lmuy'], self.UNLOADED_RADIUS
        cos_a = math.cos(alpha)                                           # 4.E6, Vc along x
        sht = self.QHZ1 + self.QHZ2 * dfz + (self.QHZ3 + self.QHZ4 * dfz) * gs  # 4.E35
        at = y['a_star'] + sht                                            # 4.E34
        bt = (self.QBZ1 + self.QBZ2 * dfz + self.QBZ3 * dfz ** 2) \
            * (1 + self.QBZ5 * abs(gs) + self.QBZ6 * gs ** 2) * self.LKY / lmuy  # 4.E40
        ct = self.QCZ1                                                    # 4.E41
        dt = fz * (r0 / y['fz0']) * (self.QDZ1 + self.QDZ2 * dfz) * (1 - self.PPZ1 * dpi) \
            * self.LTR * (1 + self.QDZ3 * abs(gs) + self.QDZ4 * gs ** 2)  # 4.E42-43
        et = min((self.QEZ1 + self.QEZ2 * dfz + self.QEZ3 * dfz ** 2) * (
            1 + (self.QEZ4 + self.QEZ5 * gs) * (2 / math.pi) * math.atan(bt * ct * at)), 1.0)
        t0 = dt * math.cos(ct * math.atan(bt * at - et * (bt * at - math.atan(bt * at)))) \
            * cos_a                                                       # 4.E33
        ar = y['a_star'] + y['shy'] + y['svy'] / y['kya']                 # 4.E37-38
        br = self.QBZ9 * self.LKY / lmuy + self.QBZ10 * y['by'] * y['cy']  # 4.E45
        dr = fz * r0 * ((self.QDZ6 + self.QDZ7 * dfz) * self.LRES + (
            (self.QDZ8 + self.QDZ9 * dfz) * (1 + self.PPZ2 * dpi)
            + (self.QDZ10 + self.QDZ11 * dfz) * abs(gs)) * gs * self.LKZC) * lmuy * cos_a
        return -t0 * y['fy0'] + dr * math.cos(math.atan(br * ar))        # 4.E31-32, 4.E36


# --- helpers ----------------------------------------------------------------------------------
def _cli_table(*argv):
    buf = io.StringIO()
    with redirect_stdout(buf):
        assert main(['tyre', *argv]) == 0
    return list(csv.DictReader(io.StringIO(buf.getvalue())))


def _spec(values):
    return ','.join(repr(float(v)) for v in values)


FZ = (100.0, 600.0, 2000.0, 4000.0, 6500.0, 9500.0)
ALPHA = (-0.6, -0.2, -0.06, -0.01, 0.0, 0.004, 0.03, 0.1, 0.35, 0.9)
KAPPA = (-0.8, -0.15, -0.03, -0.002, 0.0, 0.005, 0.05, 0.2, 1.0)
GAMMA = (-0.26, -0.08, 0.0, 0.05, 0.2)
PRESSURE = (150000.0, 220000.0, 320000.0)


def _worst(ref, rows):
    """Return max |dF|/Fz of fx0, fy0 and max |dMz0|/(Fz R0) over the CLI rows."""
    r0 = ref.UNLOADED_RADIUS
    worst = {'fx0': 0.0, 'fy0': 0.0, 'mz0': 0.0}
    for r in rows:
        fz, a, g, k, p = (float(r[c]) for c in ('fz', 'alpha', 'gamma', 'kappa', 'pressure'))
        want = {'fx0': ref.fx0(fz, k, g, p), 'fy0': ref.fy0(fz, a, g, p),
                'mz0': ref.mz0(fz, a, g, p) / r0}
        for c, w in want.items():
            got = float(r[c]) / (r0 if c == 'mz0' else 1.0)
            worst[c] = max(worst[c], abs(got - w) / fz)
    return worst


# --- tests ------------------------------------------------------------------------------------
def test_file_has_every_standard_section_and_repeated_keys_coexist():
    tir = read_tir(TIR)
    assert set(STANDARD_SECTIONS) <= set(tir.sections)
    assert tir.get('MASS', section='UNITS') == 'kg'
    assert tir.get('MASS') == 9.3 and tir.get('MASS', section='INERTIA') == 9.3
    assert tir.get('PRESSURE', section='UNITS') == 'pascal'
    assert load_tyre(TIR).version == 'MF61'


def test_round_trip_through_the_writer(tmp_path):
    a = read_tir(TIR)
    text = write_tir(a, tmp_path / 'rt.tir')
    b = read_tir(tmp_path / 'rt.tir')
    assert list(a.sections) == list(b.sections)
    assert a.sections == b.sections                  # every section, [UNITS] included
    assert a.comments == b.comments
    assert write_tir(b) == text
    t1, t2 = load_tyre(TIR), load_tyre(str(tmp_path / 'rt.tir'))
    args = (np.array(FZ), 0.04, 0.07, 0.05)
    np.testing.assert_array_equal(t1.forces(*args), t2.forces(*args))


def test_pure_slip_through_the_cli_matches_the_book():
    ref = Pacejka2012(coefficients(open(TIR).read()))
    lateral = _cli_table(TIR, '--pure', '--fz', _spec(FZ), '--alpha', _spec(ALPHA),
                         '--gamma', _spec(GAMMA), '--pressure', _spec(PRESSURE))
    longitudinal = _cli_table(TIR, '--pure', '--fz', _spec(FZ), '--kappa', _spec(KAPPA),
                              '--gamma', _spec(GAMMA), '--pressure', _spec(PRESSURE))
    assert len(lateral) == len(FZ) * len(ALPHA) * len(GAMMA) * len(PRESSURE)
    worst = _worst(ref, lateral + longitudinal)
    print('max |dF|/Fz (Mz0: /(Fz R0)):', worst)
    assert max(worst.values()) < 1e-9, worst
    # the combined-slip command (no --pure) gives the same Fy0 at kappa = 0, Fx0 at alpha = 0
    rows = _cli_table(TIR, '--fz', _spec(FZ), '--alpha', _spec(ALPHA), '--gamma', _spec(GAMMA))
    for r in rows:
        fz, a, g = float(r['fz']), float(r['alpha']), float(r['gamma'])
        assert abs(float(r['fy']) - ref.fy0(fz, a, g, ref.INFLPRES)) < 1e-9 * fz
    rows = _cli_table(TIR, '--fz', _spec(FZ), '--kappa', _spec(KAPPA), '--gamma', _spec(GAMMA))
    for r in rows:
        fz, k, g = float(r['fz']), float(r['kappa']), float(r['gamma'])
        assert abs(float(r['fx']) - ref.fx0(fz, k, g, ref.INFLPRES)) < 1e-9 * fz


@pytest.mark.parametrize('edit', [
    ('LMUV                     = 0.0', 'LMUV = 0.3'),              # friction decay with Vs
    ('NOMPRES                  = 220000', 'NOMPRES = 250000'),
    ('FITTYP                   = 61', 'FITTYP = 62'),
], ids=['lmuv', 'nompres', 'fittyp62'])
def test_variants_match_the_book(tmp_path, edit):
    text = open(TIR).read()
    assert edit[0] in text
    path = tmp_path / 'variant.tir'
    path.write_text(text.replace(edit[0], edit[1]))
    ref = Pacejka2012(coefficients(path.read_text()))
    tyre = load_tyre(str(path))
    vx = 12.0
    for fz in FZ:
        for g in GAMMA:
            for a in ALPHA:
                vs = vx * abs(math.tan(a))
                fx0, fy0, mz0 = tyre.pure_slip_forces(fz, 0.0, a, g, vx, exact_load=True)
                assert abs(fy0 - ref.fy0(fz, a, g, ref.INFLPRES, vs)) < 1e-9 * fz
                assert abs(mz0 - ref.mz0(fz, a, g, ref.INFLPRES, vs)) < 1e-9 * fz * 0.3135
            for k in KAPPA:
                fx0 = tyre.pure_slip_forces(fz, k, 0.0, g, vx, exact_load=True)[0]
                assert abs(fx0 - ref.fx0(fz, k, g, ref.INFLPRES, vx * abs(k))) < 1e-9 * fz


def test_duplicate_key_within_a_section_exit_2_one_line(tmp_path):
    text = open(TIR).read().replace('IYY                      = 0.736',
                                    'IYY                      = 0.736\nMASS = 9.4')
    path = tmp_path / 'dup.tir'
    path.write_text(text)
    line = [n for n, s in enumerate(text.splitlines(), 1) if s.startswith('MASS = 9.4')][0]
    res = subprocess.run([sys.executable, '-m', 'mp3_analysis', 'tyre', str(path)],
                         capture_output=True, text=True, cwd=REPO, timeout=120, check=False)
    assert res.returncode == 2
    err = res.stderr.strip().splitlines()
    assert len(err) == 1 and 'Traceback' not in res.stderr
    assert f'dup.tir:{line}' in err[0] and '[INERTIA]' in err[0] and 'MASS' in err[0]
