# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Ranged parameters (issue 13): shipped ranges, refusals, `params` output, range-key overrides."""

import csv
import io
import json
import os
import subprocess
import sys

import numpy as np
import pytest
import yaml

from conftest import REPO
from mp3_sim.errors import InputError
from mp3_sim.tyre import list_tyres, load_tyre
from mp3_sim.tyre.mfmc import read_mfmc
from mp3_sim.tyre.overrides import raw_yaml, tyre_ranges
from mp3_sim.tyre_adapter import load_vehicle_tyres
from mp3_sim.vehicle_params import config_dir, load_vehicle
from mp3_sim.vehicle_params.ranges import vehicle_parameters

RANGED = ('mp3', 'scooter_2w', 'sport_2004')
# Ranged scalars per vehicle file, as shipped (config/vehicles/CHANGES.md).
# (+ the compliance joints of issue 13: 15 for mp3 and scooter_2w, 8 for sport_2004)
# (issue 19: the upper body's mass, mass centre and inertia, 7 ranges, became 4 shares)
FILE_COUNTS = {'mp3': 108, 'scooter_2w': 85, 'sport_2004': 70}
# Parameters that carry no range of their own: the abscissa and values of a spring table (the
# table is ranged by its rate_scale) and the MF-MC reader's default low-speed blending speed.
UNRANGED_SUFFIXES = ('spring.stroke', 'spring.force', 'low_speed.v_low')


def _vehicle_file(name):
    return os.path.join(config_dir(), 'vehicles', name + '.yaml')


def _cli(*args):
    return subprocess.run([sys.executable, '-W', 'ignore', '-m', 'mp3_analysis', *args],
                          capture_output=True, text=True, cwd=REPO)


@pytest.mark.parametrize('name', RANGED)
def test_every_shipped_parameter_in_range_and_every_estimate_ranged(name):
    v = load_vehicle(name)
    ranges = v.parameter_ranges()
    own = [r for r in ranges if '.tyre.' not in r.key]
    assert len(own) == FILE_COUNTS[name]
    for r in ranges:
        assert r.low <= r.nominal <= r.high, r
        assert r.source, r.key
    for p in vehicle_parameters(v):
        if p.key.endswith(UNRANGED_SUFFIXES) or p.source.startswith('none:'):   # massless
            continue
        assert p.low is not None, f'{name}: {p.key} has no range ({p.source[:60]})'


MFMC_FILES = [p for p in list_tyres() if p.endswith('.yaml')
              and raw_yaml(p).get('format') == 'mp3_stability/mf-mc/1']


@pytest.mark.parametrize('path', MFMC_FILES)
def test_every_mfmc_coefficient_ranged(path):
    params, doc = read_mfmc(path)
    ranged = {r.key for r in tyre_ranges(path)}
    written = [f'{sec}.{k}' for sec, node in doc.items() if isinstance(node, dict)
               for k in node if k in params.get(sec, {})]
    missing = sorted(set(written) - ranged)
    assert not missing, f'{os.path.basename(path)}: no range for {missing}'
    assert len(ranged) == 65


def _with_range(tmp_path, edit, name='mp3'):
    with open(_vehicle_file(name), encoding='utf-8') as fh:
        raw = yaml.safe_load(fh)
    edit(raw)
    path = tmp_path / 'ranged.yaml'
    path.write_text(yaml.safe_dump(raw, sort_keys=False), encoding='utf-8')
    return str(path)


BAD_RANGES = [
    (lambda r: r['steering']['trail'].update(range=[0.09, 0.10]), 'steering.trail',
     'outside its range'),
    (lambda r: r['steering']['trail'].update(range=[0.10, 0.07]), 'steering.trail', 'inverted'),
    (lambda r: r['steering']['trail'].update(range=[]), 'steering.trail', 'range must be'),
    (lambda r: r['rider']['com'].update(range=[[0.4, 1.01], [0.6, 1.1]]), 'rider.com.z',
     'outside its range'),
    (lambda r: r['main_body']['inertia']['range'].pop('ixz'), 'main_body.inertia',
     'range must give'),
    (lambda r: r['rear_suspension']['spring']['force'].update(range={'rate_scale': [1.1, 1.3]}),
     'rear_suspension.spring.force.rate_scale', 'outside its range'),
]


@pytest.mark.parametrize('edit,key,what', BAD_RANGES)
def test_bad_range_refused_with_one_line_and_exit_2(tmp_path, edit, key, what):
    path = _with_range(tmp_path, edit)
    with pytest.raises(InputError, match=what):
        load_vehicle(path)
    res = _cli('params', path)
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert path in lines[0] and key in lines[0] and what in lines[0]


def test_tyre_nominal_outside_range_refused(tmp_path):
    src = os.path.join(config_dir(), 'tyres', 'mp3_front_120_70_12.yaml')
    with open(src, encoding='utf-8') as fh:
        raw = yaml.safe_load(fh)
    raw['lateral']['pKy1']['range'] = [10.0, 20.0]
    tyre = tmp_path / 'bad_tyre.yaml'
    tyre.write_text(yaml.safe_dump(raw, sort_keys=False), encoding='utf-8')
    path = _with_range(tmp_path, lambda r: r['front_wheel'].update(tyre=str(tyre)))
    for res in (_cli('params', path), _cli('tyre', str(tyre))):
        assert res.returncode == 2
        line = res.stderr.strip()
        assert '\n' not in line and str(tyre) in line and 'lateral.pKy1' in line, line


def _csv_rows(text):
    return list(csv.DictReader(io.StringIO(text)))


def test_params_csv_and_json():
    res_csv, res_json = _cli('params', 'mp3'), _cli('params', 'mp3', '--format', 'json')
    assert res_csv.returncode == 0 and res_json.returncode == 0, res_csv.stderr
    assert res_csv.stdout.splitlines()[0] == 'key,value,unit,low,high,source'
    rows, items = _csv_rows(res_csv.stdout), json.loads(res_json.stdout)
    assert [r['key'] for r in rows] == [i['key'] for i in items]
    assert len({r['key'] for r in rows}) == len(rows)
    by_key = {i['key']: i for i in items}
    t = by_key['four_link.tube_offset']
    assert (t['value'], t['unit'], t['low'], t['high']) == (0.08, 'm', 0.02, 0.12)
    assert t['source'].startswith('estimate:')
    assert by_key['main_body.com.x']['value'] == 0.74
    assert by_key['main_body.inertia.ixz']['unit'] == 'kg m^2'
    assert by_key['rear_unit.engine_spin.gear_ratio']['value'] == 8.0
    assert by_key['front_wheel.tyre.lateral.pKy1']['value'] == 22.841
    assert by_key['rear_wheel.tyre.lateral.pKy1']['value'] == 15.791
    assert by_key['rear_suspension.spring.force.rate_scale']['value'] == 1.0
    assert isinstance(by_key['rear_suspension.spring.stroke']['value'], list)
    assert by_key['rear_suspension.spring.stroke']['low'] is None
    for r in rows:
        if r['low'] != '':
            assert float(r['low']) <= float(r['value']) <= float(r['high']), r['key']
    csv_tube = next(r for r in rows if r['key'] == 'four_link.tube_offset')
    assert (float(csv_tube['low']), float(csv_tube['high'])) == (0.02, 0.12)
    stroke = next(r for r in rows if r['key'] == 'rear_suspension.spring.stroke')
    assert json.loads(stroke['value']) == by_key['rear_suspension.spring.stroke']['value']
    assert stroke['low'] == ''


@pytest.mark.parametrize('name', ('mp3', 'scooter_2w'))
def test_override_by_every_range_key_round_trips(name):
    v = load_vehicle(name)
    base = {r.key: r.nominal for r in v.parameter_ranges()}
    for r in v.parameter_ranges():
        mid = 0.5 * (r.low + r.high)
        try:
            w = v.with_overrides({r.key: mid})
        except InputError as exc:
            # only a constraint between components may refuse a single mid-range value
            assert 'triangle' in str(exc) or 'iyy' in str(exc), (r.key, str(exc))
            continue
        got = {q.key: q.nominal for q in w.parameter_ranges()}
        assert got[r.key] == pytest.approx(mid, rel=1e-12, abs=1e-15), r.key
        changed = [k for k in base if k != r.key and got[k] != base[k]]
        assert not changed, (r.key, changed)


def test_override_strings_on_the_command_line():
    res = _cli('params', 'mp3', '--format', 'json', '--set', 'main_body.com.z=0.52',
               '--set', 'front_wheel.tyre.lateral.pKy1=1.1x',
               '--set', 'front_suspension.spring.force.rate_scale=1.5')
    assert res.returncode == 0, res.stderr
    by_key = {i['key']: i for i in json.loads(res.stdout)}
    assert by_key['main_body.com.z']['value'] == 0.52
    assert by_key['front_wheel.tyre.lateral.pKy1']['value'] == pytest.approx(1.1 * 22.841)
    force = by_key['front_suspension.spring.force']['value']
    base = load_vehicle('mp3').get('front_suspension.spring.force')
    assert force[1] == pytest.approx(base[1])          # stroke 0: the static load is kept
    assert force[-1] - force[1] == pytest.approx(1.5 * (base[-1] - base[1]))
    bad = _cli('params', 'mp3', '--set', 'front_wheel.tyre.lateral.nope=1')
    assert bad.returncode == 2 and 'lateral.nope' in bad.stderr


def test_tyre_override_reaches_the_model_tyres():
    v = load_vehicle('mp3', overrides={'front_wheel.tyre.lateral.pKy1': '1.1x',
                                       'rear_wheel.tyre.relaxation.c1': 2e-5})
    tyres = load_vehicle_tyres(v)
    ref = load_tyre('mp3_front_120_70_12')
    assert float(tyres['front'].cornering_stiffness(631.0)) == pytest.approx(
        1.1 * float(ref.cornering_stiffness(631.0)), rel=1e-12)
    assert tyres['rear'].params['relaxation']['c1'] == 2e-5
    untouched = load_vehicle_tyres(load_vehicle('mp3'))
    assert np.isclose(float(untouched['front'].cornering_stiffness(631.0)),
                      float(ref.cornering_stiffness(631.0)))


def test_tir_coefficient_override_and_tyre_order():
    tir = 'sharp2004_front_120_70_ZR17_mf61'
    v = load_vehicle('sport_2004', overrides=[f'front_tyre={tir}',
                                              'front_wheel.tyre.LATERAL_COEFFICIENTS.PKY1=1.1x'])
    assert load_vehicle_tyres(v)['front'].p['PKY1'] == pytest.approx(
        1.1 * load_tyre(tir).p['PKY1'], rel=1e-12)
    with pytest.raises(InputError, match='give the tyre first'):
        load_vehicle('sport_2004', overrides=['front_wheel.tyre.lateral.pKy1=20',
                                              f'front_tyre={tir}'])
