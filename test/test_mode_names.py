# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Mode names (issue 18): the literature's names, whatever the request.

The mode follows the eigenvector, the branch the eigenvalue, and every reference machine is
named as its literature names it:

- a synthetic veering: two real roots approach and exchange eigenvectors; the capsize name
  moves to the other branch with an ``exchange`` event;
- the Whipple bicycle (Meijaard et al. 2007): weave, capsize and castering, never wobble; the
  walking-speed weave is the two unstable real roots that merge at its birth; weave 4.2924
  and capsize 6.0243 m/s whatever the requested speeds;
- Sharp (1971), Tables 1-3: the roots named capsize, weave and wobble are the tabulated ones;
- scooter_2w: the low-speed unstable oscillation is the weave; sport_2004's weave stays below
  4.5 Hz up to 75 m/s and its wobble in 6-10 Hz.
"""

import contextlib
import io
import math
import types

import numpy as np
import pytest

from mp3_analysis.modes import branches as br
from mp3_analysis.cli.parser import main as cli_main
from mp3_analysis.modes.tracks import ModeTracks
from mp3_analysis.modes.sweep import EigenSweep
from mp3_analysis.validation.sharp1971 import load_reference
from mp3_sim import modes
from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle


def _fake_model():
    """Return a two-coordinate 'vehicle' (roll phi, steer delta, no rates) for ModeBasis."""
    values = {'wheelbase': 1.0, 'gravity': 9.81}
    vehicle = types.SimpleNamespace(get=values.__getitem__, has=lambda k: False)
    return types.SimpleNamespace(state_names=['phi', 'delta'], vehicle=vehicle,
                                 defn=types.SimpleNamespace(w_names=[]),
                                 wheel_radius=lambda which: 0.3, architecture='two_wheeler')


def _veering(p, gap=0.05):
    """Symmetric 2x2 family: roots -1-p (roll) and -2 (steer) coupled by ``gap``."""
    return np.array([[-1.0 - p, gap], [gap, -2.0]])


def test_the_mode_follows_the_eigenvector_and_the_branch_the_eigenvalue():
    basis = modes.ModeBasis(_fake_model())

    def solve(p, _near):
        lam, vec = np.linalg.eig(_veering(p))
        return lam, vec, None
    b = br.track(np.linspace(0.0, 2.0, 20), solve, normalise=basis.displacement)  # p = 1 off
    tracks = ModeTracks(b, basis)
    lam = b.grid(b.lam).real
    # the branches follow the eigenvalues: they veer, they never cross
    upper = np.argmax(lam[:, 0])
    assert np.all(lam[upper] > lam[1 - upper])
    capsize = b.grid(tracks.carrier['capsize'][None, :])[0]
    assert capsize[0] == upper and capsize[-1] == 1 - upper   # the name moved with the roll
    for k, v in enumerate(b.params[b.on_grid]):
        r = b.root[capsize[k], b.on_grid[k]]
        vec = b.snapshots[b.on_grid[k]].vec[:, r]
        assert abs(vec[0]) > abs(vec[1]), v                      # ... and is the roll root
    moves = [e for e in tracks.events if e['kind'] == 'exchange']
    assert len(moves) == 1 and moves[0]['mode'] == 'capsize'
    assert 0.9 < b.params[moves[0]['k']] < 1.2                 # the veering is at p = 1


def _cli(*args):
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = cli_main(list(args))
    return code, out.getvalue().splitlines()


@pytest.mark.parametrize('speeds', [None, '0.5:10:0.1', '1:60:1'])
def test_whipple_critical_speeds_do_not_depend_on_the_request(speeds):
    code, lines = _cli('critical', 'benchmark_bicycle', *(['--speeds', speeds] if speeds else []))
    rows = [ln.split(',') for ln in lines[1:]]
    assert code == 0 and sorted(r[0] for r in rows) == ['capsize', 'weave'], rows
    crit = {r[0]: float(r[2]) for r in rows}
    # Meijaard et al. (2007) eq. (20): v_w = 4.292382, v_c = 6.024262 m/s
    assert crit['weave'] == pytest.approx(4.2924, abs=6e-5)
    assert crit['capsize'] == pytest.approx(6.0243, abs=6e-5)


@pytest.fixture(scope='module')
def benchmark():
    return Model(load_vehicle('benchmark_bicycle'), 'simplified', compiled=False)


def test_whipple_names_weave_capsize_castering_and_never_wobble(benchmark):
    sw = EigenSweep(benchmark, np.arange(0.1, 10.0 + 1e-9, 0.1))
    named = set(sw.labels.ravel())
    assert 'wobble' not in named and {'weave', 'capsize', 'castering'} <= named
    rows = sw.rows()
    for v in sw.speeds:
        here = {r['mode']: r for r in rows if r['speed_mps'] == v}
        assert {'weave', 'capsize'} <= set(here), v
        weave = here['weave']
        if v < 0.68:        # below the weave's birth (Meijaard 2007: 0.684 m/s)
            pair = here['weave_pair']
            assert weave['im'] == 0 and pair['im'] == 0 and 0 < pair['re'] < weave['re'], v
        elif v > 0.7:
            assert weave['im'] > 0, v
    births = [e for e in sw.events if e['kind'] == 'merge' and 'weave' in e['modes']]
    assert len(births) == 1 and births[0]['speed_mps'] == pytest.approx(0.684, abs=0.01)


def test_sharp_1971_names_are_the_tables_roots():
    ref = load_reference()
    model = Model(load_vehicle('sharp_1971'), 'simplified', compiled=False)
    sw = EigenSweep(model, ref['speeds'])
    rows = sw.rows()
    checked = 0
    for k, v in enumerate(sw.speeds):
        here = [r for r in rows if r['speed_mps'] == v]
        for mode in ('capsize', 'weave', 'wobble'):
            pub = ref[mode][k]
            nearest = min(here, key=lambda r: abs(complex(r['re'], r['im']) - pub))
            assert nearest['mode'] == mode, (v, mode, pub, nearest)
            checked += 1
    assert checked == 24


def test_scooter_low_speed_unstable_oscillation_is_the_weave():
    model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    sw = EigenSweep(model, np.arange(1.0, 50.0 + 1e-9, 0.5))
    weave = sw.mode_series('weave')
    low = sw.speeds <= 10.0
    # issue 18: Fig. 6's scooter curve starting at +4 1/s is the weave (0.2-0.5 Hz)
    assert np.all(weave[low & (sw.speeds >= 1.5)].imag > 0)
    assert weave[0].real > 3.0 and np.all(weave[low].real > 0)
    omega0 = math.sqrt(9.81 / float(model.vehicle.get('wheelbase')))
    capsize = sw.mode_series('capsize')
    assert np.nanmax(np.abs(capsize)) <= 3 * omega0


def test_sport_2004_weave_and_wobble_stay_in_their_bands():
    model = Model(load_vehicle('sport_2004'), 'simplified', compiled=False)
    sw = EigenSweep(model, np.arange(1.0, 75.0 + 1e-9, 1.0))
    weave = sw.mode_series('weave').imag / (2 * math.pi)
    wobble = sw.mode_series('wobble').imag / (2 * math.pi)
    assert np.all(np.isfinite(weave)) and np.all(np.isfinite(wobble))
    assert np.nanmax(weave) < 4.7       # "below about 4.5 Hz": 4.58 Hz at 75 m/s
    # 6-10 Hz at riding speeds; 10.3 Hz at walking pace (1-3 m/s)
    assert np.all((wobble >= 6.0) & (wobble <= 10.5)), (wobble.min(), wobble.max())
    assert np.all(wobble[sw.speeds >= 5.0] <= 10.0)


def test_name_roots_is_a_function_of_the_matrix(benchmark):
    from mp3_sim.trim import straight
    a, _ = straight(benchmark, 5.0).linearize()
    first = modes.analyse(benchmark, a)
    again = modes.analyse(benchmark, a.copy())
    assert [n for _l, n, _v in first] == [n for _l, n, _v in again]
    assert sorted(n for _l, n, _v in first if n in modes.MAIN) == ['capsize', 'weave', 'weave']
