# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Model variants by name: the paper's 14-DOF ``full``, ``simplified`` and ``compliant``.

Sponziello, Frendo & Guiggiani (SAE 2008-32-0062) list the three-wheeler's coordinates: the
``full`` model must build exactly those, whatever compliance the vehicle file declares.
"""

import numpy as np
import pytest

from mp3_sim.errors import InputError
from mp3_sim.model import Model, VARIANTS
from mp3_sim.vehicle_params import load_vehicle

PAPER_3W = ['x', 'y', 'psi', 'r2', 'phi', 'theta2', 'theta3', 'beta', 'delta', 'theta11',
            'theta12', 'chi2', 'chi11', 'chi12']


def test_the_variants_are_named():
    assert VARIANTS == ('full', 'simplified', 'compliant')


def test_full_mp3_is_the_papers_14_dof_model():
    m = Model(load_vehicle('mp3'), 'full', compiled=False)
    assert m.definition.coords_full == PAPER_3W and m.variant == 'full'
    assert m.input_names == ['steering_torque', 'drive_force']
    assert not {'frame_twist', 'rider_lean', 'rear_twist'} & set(m.state_names)


def test_compliant_mp3_adds_the_declared_joints_after_theta3():
    m = Model(load_vehicle('mp3'), 'compliant', compiled=False)
    assert m.definition.coords_full == (PAPER_3W[:7] + ['frame_twist', 'rider_lean']
                                        + PAPER_3W[7:])
    assert m.variant == 'compliant' and m.nu == 3


def test_full_two_wheeler_has_no_compliance_joint():
    m = Model(load_vehicle('scooter_2w'), 'full', compiled=False)
    assert m.definition.coords_full == ['x', 'y', 'psi', 'r2', 'phi', 'theta2', 'theta3',
                                        'delta', 'theta1', 'chi2', 'chi1']


def test_a_vehicle_without_joints_has_the_same_equations_full_and_compliant(tmp_path):
    from test_compliance import _without_joints
    full = Model(load_vehicle('mp3'), 'full', compiled=False)
    bare = load_vehicle(_without_joints('mp3', tmp_path))
    # a file without joints: compliant = full, and each model keeps the name it was asked for
    compliant = Model(bare, 'compliant', compiled=False)
    again = Model(bare, 'full', compiled=False)
    assert compliant.variant == 'compliant' and again.variant == 'full'
    x = full.straight_state(10.0)
    assert np.array_equal(compliant.f(x), full.f(x))
    assert np.array_equal(again.f(x), full.f(x))


def test_an_unknown_variant_is_named():
    with pytest.raises(InputError, match="'stiff'.*'full', 'simplified', 'compliant'"):
        Model(load_vehicle('mp3'), 'stiff', compiled=False)
