# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Steering-torque decomposition (Cossalter et al. 2010): the parts sum to the trim's torque."""

import csv
import io
from contextlib import redirect_stdout

import numpy as np
import pytest

from mp3_analysis.cli.parser import main
from mp3_sim.model import Model
from mp3_sim.steering_torque import PARTS, steering_torque_parts
from mp3_sim.trim import sweep
from mp3_sim.vehicle_params import load_vehicle


@pytest.fixture(scope='module', params=[('mp3', 'full'), ('scooter_2w', 'full'),
                                        ('mp3', 'simplified')])
def turn(request):
    name, variant = request.param
    model = Model(load_vehicle(name), variant)
    trim = sweep(model, [10.0], 13.0)[0]
    assert trim.converged
    return model, trim


def test_parts_sum_to_the_steering_torque(turn):
    model, trim = turn
    parts = steering_torque_parts(model, trim.x, trim.z, trim.u)
    assert list(parts) == list(PARTS)
    total = sum(parts.values())
    assert total == pytest.approx(trim.u[0], rel=1e-9)
    # steady state: the steering damper does no work, drag and springs do not turn the steer
    assert abs(parts['steering_damping']) < 1e-9
    assert parts['springs'] == 0.0 and parts['drag'] == 0.0
    # the lateral force acts through the trail: it calls for a torque into the turn (left, +)
    assert parts['tyre_lateral'] > 0


def test_parts_sum_away_from_equilibrium(turn):
    """The identity is the steer equation itself: it holds with accelerations too."""
    model, trim = turn
    x = trim.x.copy()
    x[model.index('delta_dot')] += 0.3
    x[model.index('phi')] += 0.02
    u = np.array(trim.u, float)
    parts = steering_torque_parts(model, x, None, u)
    # tau = sum of parts holds for the accelerations the model computes at (x, u)
    assert sum(parts.values()) == pytest.approx(u[0], rel=1e-9)
    assert parts['steering_damping'] != 0.0


@pytest.mark.parametrize('turn', [('mp3', 'full'), ('mp3', 'simplified')], indirect=True,
                         ids=['mp3-full', 'mp3-simplified'])
def test_three_wheeler_both_fronts(turn):
    model, trim = turn
    assert model.architecture == 'three_wheeler'
    parts = steering_torque_parts(model, trim.x, trim.z, trim.u, by_wheel=True)
    for part in ('tyre_lateral', 'tyre_twisting'):
        left, right = parts[f'{part}.left'], parts[f'{part}.right']
        assert left != 0.0 and right != 0.0
        total = steering_torque_parts(model, trim.x, trim.z, trim.u)[part]
        assert left + right + parts[f'{part}.rear'] == pytest.approx(total, rel=1e-12)


def test_trim_decompose_cli():
    out = io.StringIO()
    with redirect_stdout(out):
        assert main(['trim', 'scooter_2w', '--radius', '13', '--speeds', '6,10',
                     '--decompose']) == 0
    rows = list(csv.DictReader(io.StringIO(out.getvalue())))
    assert len(rows) == 2
    for row in rows:
        total = sum(float(row[f'{name}_nm']) for name in PARTS)
        assert total == pytest.approx(float(row['steering_torque_nm']), rel=1e-9)


def test_companion_figure_of_fig5(turn, tmp_path):
    from mp3_analysis.study.steering_torque_figure import steering_torque_parts_figure
    model, trim = turn
    caption = steering_torque_parts_figure({model.vehicle.name: [trim]}, str(tmp_path),
                                           stem='parts')
    assert 'Fig. 5b' in caption and (tmp_path / 'parts.png').stat().st_size > 1000
    rows = list(csv.DictReader(open(tmp_path / 'parts.csv', encoding='utf-8')))
    assert len(rows) == 1
    total = sum(float(rows[0][f'{name}_nm']) for name in PARTS)
    assert total == pytest.approx(float(rows[0]['steering_torque_nm']), rel=1e-9)
