# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Mode branches and mode names: continuation through coalescences, the acceptance checks.

Closed-form families check the tracker (mp3_analysis.modes.branches); the shipped vehicles check
the naming (mp3_sim.modes) the way a dynamicist reads Figs. 6-13: one capsize, weave and
wobble per speed, present at (almost) every speed, the same name for the same root whatever
the request, and no jumps except where the mode changes root or its root takes part in a
merge or split (where an eigenvalue moves as the square root of the speed offset).
"""

import contextlib
import io
import math

import numpy as np
import pytest

from mp3_analysis.modes import branches as br
from mp3_analysis.cli.parser import main as cli_main
from mp3_analysis.modes.sweep import EigenSweep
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


def _omega0(model):
    return math.sqrt(float(model.vehicle.get('gravity')) / float(model.vehicle.get('wheelbase')))


def _mode_events(sw, mode):
    """Speeds where ``mode`` changes branch, appears or vanishes, or its root coalesces."""
    return [ev['speed_mps'] for ev in sw.events if mode in ev['modes'].split(';')
            and ev['kind'] in ('exchange', 'appear', 'vanish', 'merge', 'split')]


def _jumps_only_at(v, z, events, scale):
    """Assert that steps of z(v) above the bound lie on an interval holding an event (or next)."""
    jump = np.abs(np.diff(z)) / np.maximum(3.0, 0.3 * np.abs(z[1:])) / scale
    for k in np.flatnonzero(jump > 1.0):
        step = v[k + 1] - v[k]
        assert any(v[k] - step <= e <= v[k + 1] for e in events), (v[k], v[k + 1], z[k], z[k + 1])


# The weave in a turn at high lean: in the full models (14-DOF and compliant alike) at
# R = 100 m the weave pair becomes mainly pitch above 20-22 m/s (lean > 22 deg) and gives up
# its out-of-plane name (issue 18: the physics wins over the label); there the weave is absent
# at more than 10 % of the speeds (measured: mp3 0.85 of the speeds, scooter_2w 0.65).
WEAVE_PRESENCE = {('scooter_2w', 'full', 100.0): 0.65, ('mp3', 'full', 100.0): 0.8}


@pytest.mark.parametrize('radius', [math.inf, 100.0, 13.0], ids=['straight', 'R100', 'R13'])
@pytest.mark.parametrize('variant', ['simplified', 'full'])
@pytest.mark.parametrize('name', VEHICLES)
def test_one_capsize_weave_wobble_per_speed_without_jumps(models, name, variant, radius):
    m = models(name, variant)
    sw = EigenSweep(m, _grid(radius), radius)
    rows = sw.rows()
    n = len(sw.speeds)
    for mode in MAIN:
        per = {}
        for r in rows:
            if r['mode'] == mode:
                per.setdefault(r['speed_mps'], []).append(complex(r['re'], r['im']))
        assert all(len(v) == 1 for v in per.values()), mode
        need = WEAVE_PRESENCE.get((name, variant, radius), 0.9) if mode == 'weave' else 0.9
        if mode != 'capsize':
            assert len(per) >= need * n, (mode, len(per), n)
        v = np.array(sorted(per))
        z = np.array([per[s][0] for s in v])
        if mode == 'capsize':                 # the slow lean mode, never a fast root
            assert np.all(np.abs(z) <= 3.0 * _omega0(m) + 1e-9), np.abs(z).max()
        # a mode's eigenvalue moves smoothly except where it changes root or its root
        # coalesces (square-root opening: that interval and the next one)
        _jumps_only_at(v, z, _mode_events(sw, mode), 1.0)
    # every branch carrying a main mode somewhere is continuous except at its own
    # coalescences (eigenvalue continuity, as before the names moved between branches)
    b = sw.branches
    lam = b.grid(b.lam)
    for i in np.flatnonzero(np.isin(sw.labels, MAIN).any(axis=1)):
        own = [ev['speed_mps'] for ev in sw.events if ev['kind'] in ('merge', 'split')
               and str(i) in ev['branches'].split(';')]
        named = np.isin(sw.labels[i], MAIN)
        both = np.flatnonzero(named[:-1] & named[1:])      # steps where it carries a mode
        for k in both:
            _jumps_only_at(sw.speeds[k:k + 2], lam[i, k:k + 2], own, 1.0)


def _requests(rng, count=3, first=10.0):
    """Random overlapping speed requests: different first speeds, ranges and steps."""
    out = []
    for _ in range(count):
        step = float(rng.choice([0.25, 0.5, 1.0]))
        a = float(rng.choice(np.arange(1.0, first + 1e-9, 1.0)))   # integer speeds shared
        b = float(a + step * rng.integers(20, 80))
        out.append(np.round(np.arange(a, b + 0.5 * step, step), 10))
    return out


@pytest.mark.parametrize('name, variant, radius', [
    ('mp3', 'simplified', math.inf), ('scooter_2w', 'simplified', math.inf),
    ('scooter_2w', 'full', math.inf), ('sport_2004', 'simplified', math.inf),
    ('benchmark_bicycle', 'simplified', math.inf), ('sharp_1971', 'simplified', math.inf),
    ('scooter_2w', 'simplified', 100.0), ('mp3', 'full', 13.0)])
def test_mode_names_do_not_depend_on_the_request(models, name, variant, radius):
    # property: over random overlapping requests, every shared speed gives the same mode to
    # the same eigenvalue (issue 18: a root's mode is a function of its operating point)
    rng = np.random.default_rng(18)
    m = models(name, variant)
    top = 50.0 if math.isinf(radius) else math.sqrt(abs(radius) * 9.81 * math.tan(0.69))
    tables = []
    for speeds in _requests(rng, first=min(10.0, top / 4)):
        speeds = speeds[speeds <= top]
        tab = {}
        for r in EigenSweep(m, speeds, radius).rows():
            tab.setdefault(r['speed_mps'], []).append((complex(r['re'], r['im']), r['mode']))
        tables.append(tab)
    compared = 0
    for i in range(len(tables)):
        for j in range(i + 1, len(tables)):
            for v in set(tables[i]) & set(tables[j]):
                for lam, mode in tables[i][v]:
                    if mode not in MAIN:
                        continue
                    near, other = min(tables[j][v], key=lambda t: abs(t[0] - lam))
                    assert abs(near - lam) <= 1e-5 * max(1.0, abs(lam)), (v, lam, near)
                    assert other == mode, (v, lam, mode, other)
                    compared += 1
    assert compared > 20


def test_left_and_right_turns_name_the_same_roots():
    from test_models import _symmetric_tyres     # exact mirror needs rBy3 = 0 (see there)
    v = load_vehicle('mp3')
    m = Model(v, 'full', compiled=False, tyres=_symmetric_tyres(v))
    speeds = _grid(13.0, 1.0)
    left, right = EigenSweep(m, speeds, 13.0), EigenSweep(m, speeds, -13.0)
    for mode in MAIN:
        a, b = left.mode_series(mode), right.mode_series(mode)
        assert np.isfinite(a).any() and np.isfinite(b).any(), mode
        assert np.allclose(a, b, rtol=1e-6, atol=1e-6, equal_nan=True), mode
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
    head = lines[0].split(',')
    assert code == 0 and head[:6] == ['vehicle', 'model', 'radius_m', 'speed_mps', 'mode',
                                      'branch']
    assert head[-2:] == ['out_of_plane', 'content']
    rows = [dict(zip(head, ln.split(','))) for ln in lines[1:]]
    weave = [r for r in rows if r['mode'] == 'weave']
    assert [float(r['speed_mps']) for r in weave] == list(np.arange(10.0, 30.5, 1.0))
    code, lines = _cli('events', 'scooter_2w', '--speeds', '10:30:1')
    head = lines[0].split(',')
    events = [dict(zip(head, ln.split(','))) for ln in lines[1:]]
    # the weave moves from the low-speed weave's branch (which becomes the capsize) to the
    # branch of the high-speed weave near 18.7 m/s (issue 18's scooter case)
    moves = [e for e in events if e['kind'] == 'exchange' and e['modes'] == 'weave']
    assert code == 0 and len(moves) == 1 and 18.0 < float(moves[0]['speed_mps']) < 19.5
    assert 'becomes capsize' in moves[0]['detail']
    assert 'merge' in {e['kind'] for e in events}


def test_full_three_wheeler_in_a_turn_has_its_weave_on_two_speeds():
    # issue 11: `eigen mp3 --model full --radius 100 --speeds 15,30` had no weave. Issue 18:
    # the 1.8 Hz root at 30 m/s that was then called the weave is in-plane (forward speed,
    # pitch and front suspension, out-of-plane share 0.04): it is named for that, and the
    # weave is the out-of-plane lean/tilt root at both speeds.
    code, lines = _cli('eigen', 'mp3', '--model', 'full', '--radius', '100', '--speeds', '15,30')
    head = lines[0].split(',')
    rows = [dict(zip(head, ln.split(','))) for ln in lines[1:]]
    weave = [r for r in rows if r['mode'] == 'weave']
    assert code == 0 and [float(r['speed_mps']) for r in weave] == [15.0, 30.0]
    assert all(float(r['out_of_plane']) >= 0.5 for r in weave), weave
    slow = [r for r in rows if r['speed_mps'] == '30.0' and 1.65 < float(r['freq_hz']) < 2.05]
    assert slow and all(r['mode'] in ('longitudinal', 'pitch') and
                        float(r['out_of_plane']) < 0.5 for r in slow), slow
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
    assert 'other' not in sw.basis.groups and 'other' not in set(sw.labels.ravel())
    for k in range(2):
        lean = [r for r in sw.rows() if r['mode'] == 'rider_lean'
                and r['speed_mps'] == sw.speeds[k]]
        assert len(lean) == 1 and lean[0]['content'].startswith('rider_lean')
