# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Mode branches: continuation through coalescences, names given once, the acceptance checks.

Closed-form families check the tracker (mp3_analysis.branches); the shipped vehicles check
the naming (mp3_analysis.modes) the way a dynamicist reads Figs. 6-13: one capsize, weave and
wobble per speed, present at (almost) every speed, and no jumps except where the branch takes
part in a merge or split (where an eigenvalue moves as the square root of the speed offset).
"""

import contextlib
import io
import math

import numpy as np
import pytest

from mp3_analysis import branches as br
from mp3_analysis.cli import main as cli_main
from mp3_analysis.stability import EigenSweep
from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle

MAIN = ('capsize', 'weave', 'wobble')


def _oscillator(p, c=2.0):
    """Oscillator x'' + c x' + k x = 0, k = 1 + p: roots -c/2 +- sqrt(c^2/4 - k), merge p = 0."""
    return np.array([[0.0, 1.0], [-(1.0 + p), -c]])


def _solve(family):
    def solve(p, _near):
        lam, vec = np.linalg.eig(family(p))
        return lam, vec, None
    return solve


def test_two_real_roots_merge_into_a_pair_at_the_closed_form_parameter():
    b = br.track(np.linspace(-1.0, 3.0, 9), _solve(_oscillator))
    merges = [e for e in b.events if e['kind'] == 'merge']
    assert len(merges) == 1 and not [e for e in b.events if e['kind'] == 'split']
    # the discriminant c^2/4 - k is linear in p: the interpolated merge point is exact
    assert merges[0]['param'] == pytest.approx(0.0, abs=1e-12)
    lam = b.grid(b.lam)
    p = b.params[b.on_grid]
    exact = -1.0 + np.sqrt((1.0 - (1.0 + p)).astype(complex))
    # branch 0 is the less stable real root and becomes the upper member of the pair
    upper = int(np.argmax(lam[:, -1].imag))
    assert np.allclose(lam[upper], np.where(p < 0, exact.real, exact), atol=1e-12)
    assert set(b.partner[:, -1]) == {0, 1} and set(b.partner[:, 0]) == {-1}


def test_split_back_is_the_mirror_of_the_merge():
    up = br.track(np.linspace(-1.0, 3.0, 9), _solve(_oscillator))
    down = br.track(np.linspace(3.0, -1.0, 9), _solve(_oscillator))
    splits = [e for e in down.events if e['kind'] == 'split']
    assert len(splits) == 1 and splits[0]['param'] == pytest.approx(0.0, abs=1e-12)
    # the branch that is the upper member at p = 3 ends as the larger real root at p = -1
    i = int(np.argmax(down.lam[:, 0].imag))
    assert down.lam[i, -1].real == pytest.approx(max(up.lam[:, 0].real))


def _four_by_four(p):
    """Two decoupled oscillators: one merges at p = 0, the other's frequency crosses its own.

    Block 1: x'' + 2 x' + (1 + p) x = 0; block 2: y'' + 0.2 y' + (4 - 3p) y = 0, whose
    frequency sqrt(4 - 3p - 0.01) crosses the first block's sqrt(p) near p = 1 without
    interacting (orthogonal subspaces).
    """
    a = np.zeros((4, 4))
    a[:2, :2] = _oscillator(p)
    a[2:, 2:] = [[0.0, 1.0], [-(4.0 - 3.0 * p), -0.2]]
    return a


def test_coalescence_and_a_frequency_crossing_in_a_four_by_four_family():
    b = br.track(np.linspace(-1.0, 1.3, 24), _solve(_four_by_four))
    assert [e['kind'] for e in b.events if e['kind'] != 'near_crossing'] == ['merge']
    p = b.params
    lam = b.lam
    # the block-2 pair keeps its damping -0.1 on the same branch all along (no swap at the
    # frequency crossing, where block 1's pair has real part -1)
    block2 = [i for i in range(4) if np.all(np.abs(lam[i].real + 0.1) < 1e-9)]
    assert len(block2) == 2
    top = max(block2, key=lambda i: lam[i, 0].imag)
    assert np.allclose(lam[top].imag, np.sqrt(4.0 - 3.0 * p - 0.01), atol=1e-9)


def test_subspace_similarity_is_the_principal_angles_of_scipy():
    from scipy.linalg import subspace_angles
    rng = np.random.default_rng(3)
    a0, a1 = rng.normal(size=(6, 6)), rng.normal(size=(6, 6))
    a1 = a0 + 0.3 * a1
    s0, s1 = (br.Snapshot(0.0, *np.linalg.eig(a)) for a in (a0, a1))
    sim = br.similarity(s0, s1)

    def space(s, i):
        w = s.vec[:, i]
        return np.column_stack([w.real, w.imag]) if s.partner[i] >= 0 else w.real[:, None]
    for i in range(6):
        for j in range(6):
            ang = subspace_angles(space(s0, i), space(s1, j))
            assert sim[i, j] == pytest.approx(np.mean(np.cos(ang) ** 2), abs=1e-9)


# ---- shipped vehicles ---------------------------------------------------------------------
VEHICLES = ('mp3', 'scooter_2w', 'sport_2004')


@pytest.fixture(scope='module')
def models():
    cache = {}

    def get(name, variant):
        if (name, variant) not in cache:
            cache[name, variant] = Model(load_vehicle(name), variant, compiled=False)
        return cache[name, variant]
    return get


def _grid(radius, step=0.5):
    if math.isinf(radius):
        return np.arange(1.0, 50.0 + 1e-9, step)
    top = math.sqrt(radius * 9.81 * math.tan(math.radians(40.0)))
    return np.arange(3.0, top + 1e-9, step)


def _coalescing(sw, branch):
    """Grid intervals (lo, hi) holding a merge or split of ``branch``."""
    return [ev['speed_mps'] for ev in sw.events if ev['kind'] in ('merge', 'split')
            and str(branch) in ev['branches'].split(';')]


@pytest.mark.parametrize('radius', [math.inf, 100.0, 13.0], ids=['straight', 'R100', 'R13'])
@pytest.mark.parametrize('variant', ['simplified', 'full'])
@pytest.mark.parametrize('name', VEHICLES)
def test_one_capsize_weave_wobble_per_speed_without_jumps(models, name, variant, radius):
    sw = EigenSweep(models(name, variant), _grid(radius), radius)
    rows = sw.rows()
    n = len(sw.speeds)
    for mode in MAIN:
        per = {}
        for r in rows:
            if r['mode'] == mode:
                per.setdefault(r['speed_mps'], []).append(complex(r['re'], r['im']))
        assert all(len(v) == 1 for v in per.values()), mode
        assert len(per) >= 0.9 * n, (mode, len(per), n)
        b = sw.branch_of(mode)
        events = _coalescing(sw, b)
        v = np.array(sorted(per))
        z = np.array([per[s][0] for s in v])
        jump = np.abs(np.diff(z)) / np.maximum(3.0, 0.3 * np.abs(z[1:]))
        # At a coalescence v* a root moves like sqrt(|v - v*|): unbounded per step on the
        # grid interval holding v* and on the next one (v* just below a grid point puts
        # nearly all of the square-root opening there), and nowhere else.
        for k in np.flatnonzero(jump > 1.0):
            step = v[k + 1] - v[k]
            assert any(v[k] - step <= e <= v[k + 1] for e in events), \
                (mode, v[k], v[k + 1], z[k], z[k + 1])


@pytest.mark.parametrize('name', ['mp3', 'scooter_2w'])
def test_names_do_not_depend_on_the_speed_grid(models, name):
    m = models(name, 'simplified')
    fine = EigenSweep(m, np.arange(1.0, 50.0 + 1e-9, 0.5))
    coarse = EigenSweep(m, np.arange(1.0, 50.0 + 1e-9, 2.0))
    for mode in MAIN:
        a, b = fine.mode_series(mode), coarse.mode_series(mode)
        common = np.isin(fine.speeds, coarse.speeds)
        assert np.allclose(a[common], b, rtol=1e-6, atol=1e-6), mode


def test_left_and_right_turns_name_the_same_roots():
    from test_models import _symmetric_tyres     # exact mirror needs rBy3 = 0 (see there)
    v = load_vehicle('mp3')
    m = Model(v, 'full', compiled=False, tyres=_symmetric_tyres(v))
    speeds = _grid(13.0, 1.0)
    left, right = EigenSweep(m, speeds, 13.0), EigenSweep(m, speeds, -13.0)
    for mode in MAIN:
        a, b = left.mode_series(mode), right.mode_series(mode)
        assert a is not None and b is not None, mode
        assert np.allclose(a, b, rtol=1e-6, atol=1e-6), mode
    named = sorted((r['speed_mps'], r['mode'], round(r['re'], 6), round(r['im'], 6))
                   for r in left.rows())
    assert named == sorted((r['speed_mps'], r['mode'], round(r['re'], 6), round(r['im'], 6))
                           for r in right.rows())


def _cli(*args):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = cli_main(list(args))
    return code, out.getvalue().splitlines()


def test_sport_2004_weave_destabilises_between_40_and_50():
    # issue 11 measured the crossing near 55 m/s (50-62) with the MF-MC aligning moment
    # normalised by the unloaded radius; issue 13 normalises it by the crown radius (Sharp's
    # R0, config/vehicles/CHANGES.md), which puts the crossing at 44.5 m/s, 3.9 Hz. The
    # weave must still be found there as one weave branch crossing once.
    code, lines = _cli('critical', 'sport_2004', '--speeds', '1:75:1')
    assert code == 0 and lines[0] == 'mode,branch,speed_mps,direction,freq_hz'
    weave = [ln.split(',') for ln in lines[1:] if ln.startswith('weave,')]
    up = [r for r in weave if r[3] == 'destabilising']
    assert len(up) == 1 and 40.0 <= float(up[0][2]) <= 50.0, weave
    assert 3.5 < float(up[0][4]) < 4.5, weave


def test_eigen_rows_carry_a_branch_and_events_are_listed():
    code, lines = _cli('eigen', 'scooter_2w', '--speeds', '10:30:1')
    assert code == 0 and lines[0].split(',')[:6] == ['vehicle', 'model', 'radius_m',
                                                    'speed_mps', 'mode', 'branch']
    rows = [ln.split(',') for ln in lines[1:]]
    weave = {r[5] for r in rows if r[4] == 'weave'}
    assert len(weave) == 1                       # one branch id all along
    code, lines = _cli('events', 'scooter_2w', '--speeds', '10:30:1')
    kinds = [ln.split(',')[3] for ln in lines[1:]]
    # the capsize meets a tyre root near 19 m/s (the scooter case), shown as a merge
    merges = [ln.split(',') for ln in lines[1:] if ln.split(',')[3] == 'merge']
    assert code == 0 and 'merge' in kinds
    assert any('capsize' in r[6] and 17.0 < float(r[4]) < 21.0 for r in merges), merges


def test_full_three_wheeler_in_a_turn_has_its_weave_on_two_speeds():
    # issue 11: `eigen mp3 --model full --radius 100 --speeds 15,30` had no weave and called
    # the unstable 1.49 Hz root front_hop. With issue 13's crown-radius normalisation of the
    # MF-MC aligning moment (config/vehicles/CHANGES.md) that weave is stable, 1.86 Hz at
    # 30 m/s (re -3.9 1/s); it must still be the weave at both speeds.
    code, lines = _cli('eigen', 'mp3', '--model', 'full', '--radius', '100', '--speeds', '15,30')
    rows = [ln.split(',') for ln in lines[1:]]
    weave = [r for r in rows if r[4] == 'weave']
    assert code == 0 and [float(r[3]) for r in weave] == [15.0, 30.0]
    assert float(weave[1][6]) < 0 and 1.65 < float(weave[1][8]) < 2.05, weave
    assert sum(r[4] == 'front_hop' for r in rows if r[3] == '30.0') <= 3
    code, lines = _cli('eigen', 'mp3', '--model', 'full', '--radius', '100', '--speeds', '15,30',
                       '--internal')
    head, rows = lines[0].split(','), [ln.split(',') for ln in lines[1:]]
    weave = [r for r in rows if r[4] == 'weave']
    assert code == 0 and head[-1] == 'on_grid' and len(weave) > 2    # refined in between
    assert [r[-1] for r in weave if float(r[3]) in (15.0, 30.0)] == ['True', 'True']


@pytest.mark.parametrize('name', VEHICLES)
def test_compliance_joint_modes_are_named_by_their_joint(models, name):
    # issue 13's full models have frame twist and rider lean joints: their modes are out of
    # the symmetry plane and get their own labels (no state falls into an unnamed group)
    m = models(name, 'compliant')
    sw = EigenSweep(m, [10.0, 20.0])
    assert 'other' not in sw.basis.groups and 'other' not in sw.names
    lean = [i for i, n in enumerate(sw.names) if n == 'rider_lean']
    assert len(lean) == 2                        # one conjugate pair
    share = sw.naming.shares[sw.basis.group_index['rider_lean'], lean[0]]
    assert np.all(share == sw.naming.shares[:, lean[0]].max(axis=0))
