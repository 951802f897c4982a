# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Whipple limit: the multibody model against Meijaard et al. 2007 (numbers nobody here wrote).

The eigenvalues come from the general three-dimensional model (the simplified two-wheeler with
thin rigid non-slipping wheels, realised as stiff slip dampers), not from the benchmark's
linear equations; those are used only as the independent reference.
"""

import csv
import math
import os

import numpy as np
import pytest
import yaml

from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle

# Reference data in the repository (headers name publication and table; docs/data_sources.md).
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.path.join(ROOT, 'config', 'reference', 'meijaard2007_benchmark.yaml')
TABLE2 = os.path.join(ROOT, 'test', 'data', 'meijaard2007_eigenvalues.csv')


def _table2():
    out = {}
    with open(TABLE2) as fh:
        for row in csv.DictReader(line for line in fh if not line.startswith('#')):
            out.setdefault(float(row['v_mps']), []).append(
                complex(float(row['re_recomputed_mp40']), float(row['im_recomputed_mp40'])))
    return out


def _physical(model, speed):
    sweep = EigenSweep(model, [speed])
    return np.array([complex(r['re'], r['im']) for r in sweep.rows()
                     if r['mode'] != 'longitudinal'])


def _meijaard_eigs(p, v):
    """Eigenvalues of Meijaard's linear benchmark equations (closed form, §5 of the paper)."""
    g = p['g']
    w, c, lam = p['w'], p['c'], p['lambda']
    rR, rF = p['rR'], p['rF']
    mR, mB, mH, mF = p['mR'], p['mB'], p['mH'], p['mF']
    xB, zB, xH, zH = p['xB'], p['zB'], p['xH'], p['zH']
    IRxx, IRyy, IFxx, IFyy = p['IRxx'], p['IRyy'], p['IFxx'], p['IFyy']
    IBxx, IBzz, IBxz = p['IBxx'], p['IBzz'], p['IBxz']   # IByy: no lateral dynamics
    IHxx, IHzz, IHxz = p['IHxx'], p['IHzz'], p['IHxz']
    mT = mR + mB + mH + mF
    xT = (xB * mB + xH * mH + w * mF) / mT
    zT = (-rR * mR + zB * mB + zH * mH - rF * mF) / mT
    ITxx = IRxx + IBxx + IHxx + IFxx + mR * rR**2 + mB * zB**2 + mH * zH**2 + mF * rF**2
    ITxz = IBxz + IHxz - mB * xB * zB - mH * xH * zH + mF * w * rF
    ITzz = IRxx + IBzz + IHzz + IFxx + mB * xB**2 + mH * xH**2 + mF * w**2
    mA = mH + mF
    xA = (xH * mH + w * mF) / mA
    zA = (zH * mH - rF * mF) / mA
    IAxx = IHxx + IFxx + mH * (zH - zA)**2 + mF * (rF + zA)**2
    IAxz = IHxz - mH * (xH - xA) * (zH - zA) + mF * (w - xA) * (rF + zA)
    IAzz = IHzz + IFxx + mH * (xH - xA)**2 + mF * (w - xA)**2
    uA = (xA - w - c) * math.cos(lam) - zA * math.sin(lam)
    s, co = math.sin(lam), math.cos(lam)
    IAll = mA * uA**2 + IAxx * s**2 + 2 * IAxz * s * co + IAzz * co**2
    IAlx = -mA * uA * zA + IAxx * s + IAxz * co
    IAlz = mA * uA * xA + IAxz * s + IAzz * co
    mu = c / w * co
    SR, SF = IRyy / rR, IFyy / rF
    ST = SR + SF
    SA = mA * uA + mu * mT * xT
    M = np.array([[ITxx, IAlx + mu * ITxz], [IAlx + mu * ITxz, IAll + 2 * mu * IAlz
                                             + mu**2 * ITzz]])
    K0 = np.array([[mT * zT, -SA], [-SA, -SA * s]])
    K2 = np.array([[0, (ST - mT * zT) * co / w], [0, (SA + SF * s) * co / w]])
    C1 = np.array([[0, mu * ST + SF * co + ITxz * co / w - mu * mT * zT],
                   [-(mu * ST + SF * co), IAlz * co / w + mu * (SA + ITzz * co / w)]])
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-Minv @ (g * K0 + v**2 * K2), -Minv @ (v * C1)]])
    return np.linalg.eigvals(A)


def _match_error(ours, ref):
    return max(min(abs(ours - e)) for e in ref) if len(ref) else 0.0


@pytest.fixture(scope='module')
def benchmark_model():
    return Model(load_vehicle(BENCH), compiled=False)


def test_reference_file_loads_as_whipple():
    v = load_vehicle(BENCH)
    assert v.architecture == 'whipple'
    assert v.total_mass() == pytest.approx(94.0)


def test_eigenvalues_match_table2(benchmark_model):
    table = _table2()
    worst = 0.0
    for speed, ref in sorted(table.items()):
        if speed < 0.5:
            continue
        ours = _physical(benchmark_model, speed)
        ours = np.concatenate([ours, ours.conj()])
        worst = max(worst, _match_error(ours, ref))
    assert worst <= 1e-3, worst
    # The realisation's error is O(1/gain); at the default gain it is ~6e-5 (see tyre_adapter).
    assert worst <= 2e-4, worst


def test_weave_and_capsize_speeds(benchmark_model):
    sweep = EigenSweep(benchmark_model, np.arange(0.5, 10.01, 0.5))
    crit = {m: v for m, v, _ in sweep.critical()}
    assert crit['weave'] == pytest.approx(4.2923825363411040, abs=1e-3)
    assert crit['capsize'] == pytest.approx(6.0242620153883589, abs=1e-3)
    assert set(crit) == {'weave', 'capsize'}


@pytest.mark.parametrize('changes', [
    {'c': 0.05, 'mB': 70.0, 'IBxz': 1.8},
    {'lambda': 0.45, 'w': 1.15, 'rF': 0.3, 'xH': 0.95, 'zH': -0.75},
    {'IRyy': 0.11, 'IFyy': 0.25, 'mH': 6.0, 'IHxz': -0.012, 'xB': 0.35, 'zB': -1.0},
])
def test_other_meijaard_bicycles(tmp_path, changes):
    with open(BENCH) as fh:
        doc = yaml.safe_load(fh)
    params = {k: (v['value'] if isinstance(v, dict) else v)
              for k, v in doc['parameters'].items()}
    params.update(changes)
    path = tmp_path / 'bike.yaml'
    path.write_text(yaml.safe_dump({'parameters': {k: v for k, v in params.items()
                                                   if v is not None}}))
    model = Model(load_vehicle(str(path)), compiled=False)
    for speed in (1.0, 3.0, 5.5, 8.0):
        ref = _meijaard_eigs(params, speed)
        ours = _physical(model, speed)
        ours = np.concatenate([ours, ours.conj()])
        assert _match_error(ours, ref) <= 1e-3, (speed, ours, ref)
