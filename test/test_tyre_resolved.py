# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""A tyre resolved once: the loader's WheelTyre is what the model uses; one kind, one check."""

import pytest

from mp3_sim.errors import InputError
from mp3_sim.model import Model
from mp3_sim.tyre import list_tyres, tyre_kind
from mp3_sim.tyre.overrides import check_tyre_override, is_tir
from mp3_sim.vehicle_params import load_vehicle


def test_the_loader_resolves_each_tyre_and_the_model_uses_that_value():
    vehicle = load_vehicle('mp3', ['front_wheel.tyre.lateral.pKy1=2x'])
    front = vehicle.tyres['front']
    assert (front.wheel, front.name, front.kind) == ('front', 'mp3_front_120_70_12', 'mfmc')
    assert front.path.endswith('mp3_front_120_70_12.yaml')
    assert front.overrides == {'lateral.pKy1': pytest.approx(2 * 22.841)}
    model = Model(vehicle, 'full', compiled=False)
    assert model.tyres['front'] is front.model and model.tyres['rear'] is \
        vehicle.tyres['rear'].model
    assert front.model.params['lateral']['pKy1'] == front.overrides['lateral.pKy1']


def test_one_kind_detector_by_content():
    kinds = {p.rsplit('/', 1)[-1]: tyre_kind(p) for p in list_tyres()}
    assert kinds['sharp1971_front.yaml'] == 'linear'
    assert kinds['mp3_front_120_70_12.yaml'] == 'mfmc'
    assert kinds['sharp2004_front_120_70_ZR17_mf61.tir'] == 'tir'
    assert all(is_tir(p) == (tyre_kind(p) == 'tir') for p in list_tyres())


def test_a_tir_file_under_another_extension_is_found_by_its_content(tmp_path):
    src = [p for p in list_tyres() if p.endswith('.tir')][0]
    copy = tmp_path / 'tyre.txt'
    copy.write_text(open(src, encoding='utf-8').read())
    assert tyre_kind(str(copy)) == 'tir'


def test_one_check_names_a_bad_override_at_the_override():
    with pytest.raises(InputError, match='has no coefficient lateral.pKy99'):
        load_vehicle('mp3', ['front_wheel.tyre.lateral.pKy99=1'])
    with pytest.raises(InputError, match=r'dimensions.unloaded_radius = -1 out of range, '
                                         r'accepted > 0'):
        load_vehicle('mp3', ['front_wheel.tyre.dimensions.unloaded_radius=-1'])
    assert check_tyre_override('mp3_front_120_70_12', 'lateral.pKy1', '3') == 3.0


def test_a_whipple_bicycle_has_no_tyre_file():
    assert load_vehicle('benchmark_bicycle').tyres == {}
