# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The Python API: the named linearization, __repr__ of the user-facing classes, the examples."""

import doctest
import importlib

import numpy as np
import pytest

from mp3_sim.model import Model
from mp3_sim.simulate import simulate
from mp3_sim.state_space import Linearization
from mp3_sim.stepper import straight_stepper
from mp3_sim.trim import straight
from mp3_sim.vehicle_params import load_vehicle

#: Modules whose ``>>>`` examples run here (pytest --doctest-modules runs them too).
EXAMPLE_MODULES = ('mp3_sim.model', 'mp3_sim.simulate', 'mp3_sim.state_space', 'mp3_sim.paths')


@pytest.fixture(scope='module')
def scooter():
    model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    return model, straight(model, 10.0)


def test_linearize_is_named_and_still_unpacks_as_a_pair(scooter):
    model, trim = scooter
    lin = model.linearize(trim.x, trim.z, trim.u)
    a, b = lin
    assert a is lin.A and b is lin.B and lin[0] is lin.A and len(lin) == 2
    assert lin.state_names == model.state_names and lin.input_names == model.input_names
    assert a.shape == (model.nx, model.nx) and b.shape == (model.nx, model.nu)
    assert np.array_equal(lin.x, trim.x) and np.array_equal(lin.z, trim.z)
    # the trim's cached Jacobians give the same matrices, bit for bit
    again = trim.linearize()
    assert np.array_equal(again.A, a) and np.array_equal(again.B, b)
    # B against a central difference of f in the steering torque (N m)
    h = 1e-3
    up, down = np.array(trim.u, float), np.array(trim.u, float)
    up[0] += h
    down[0] -= h
    fd = (model.f(trim.x, None, up) - model.f(trim.x, None, down)) / (2 * h)
    assert np.allclose(b[:, 0], fd, rtol=1e-6, atol=1e-8)


def test_to_statespace_converts_where_python_control_is_installed(scooter):
    model, trim = scooter
    lin = model.linearize(trim.x, trim.z, trim.u)
    try:
        importlib.import_module('control')
    except ImportError:
        with pytest.raises(ImportError, match='python-control'):
            lin.to_statespace()
        return
    ss = lin.to_statespace()
    assert list(ss.state_labels) == model.state_names
    assert np.allclose(np.sort_complex(ss.poles()), np.sort_complex(lin.eigenvalues()))


def test_user_facing_classes_say_what_they_hold(scooter):
    model, trim = scooter
    assert repr(model) == ("Model('scooter_2w', 'simplified': 9 coordinates, 13 states, "
                           "2 loads, 2 inputs, virtual machine)")
    assert repr(trim).startswith('TrimResult(two_wheeler_simplified, 10 m/s, R = inf m: ')
    assert 'converged' in repr(trim)
    res = simulate(model, 0.01, x0=trim.x, inputs=tuple(trim.u))
    assert repr(res) == 'SimResult(two_wheeler_simplified, completed, 11 samples, t_stop = 0.01 s)'
    stepper = straight_stepper(model, 10.0, 1e-3, chunk=10)
    assert repr(stepper) == 'Stepper(two_wheeler_simplified, rk4, dt = 0.001 s, t = 0 s, running)'
    assert repr(Linearization(np.zeros((1, 1)), np.zeros((1, 1)), ['q'], ['u'], [0.0])) == \
        'Linearization(1 state, 1 input: q; u)'


@pytest.mark.parametrize('name', EXAMPLE_MODULES)
def test_docstring_examples_run(name):
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.attempted > 0 and result.failed == 0, result
