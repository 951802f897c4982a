# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""CasADi SX generated as C, compiled, cached and called agrees with the virtual machine."""

import casadi as ca
import numpy as np
import pytest

from mp3_sim.codegen import compile_functions, compiler, structure_key


def _pendulum():
    x = ca.SX.sym('x', 2)
    p = ca.SX.sym('p', 2)  # parameters are inputs, never baked-in constants
    f = ca.vertcat(x[1], -p[0] * ca.sin(x[0]) - p[1] * x[1])
    return [ca.Function('smoke_f', [x, p], [f]),
            ca.Function('smoke_jac', [x, p], [ca.jacobian(f, x)])]


@pytest.mark.compile
def test_compiled_matches_virtual_machine(compiled):
    if compiler() is None:
        pytest.fail('no C compiler: the compiled path cannot be checked here')
    vm = _pendulum()
    lib = compiled('smoke', vm)
    rng = np.random.default_rng(1)
    for _ in range(5):
        x, p = rng.normal(size=2), rng.uniform(0.5, 2.0, size=2)
        for f in vm:
            np.testing.assert_allclose(np.array(lib[f.name()](x, p)), np.array(f(x, p)),
                                       rtol=1e-14, atol=1e-14)
    # A second request is a cache hit: the same library file, no compile.
    again = compile_functions('smoke', vm, verbose=False)
    assert float(again['smoke_f'](np.array([0.3, 0.0]), np.array([9.81, 0.0]))[1]) == \
        pytest.approx(-9.81 * np.sin(0.3), rel=1e-15)


def test_cache_key_depends_on_structure_not_parameter_values():
    a, b = _pendulum(), _pendulum()
    assert structure_key(a) == structure_key(b)
    x = ca.SX.sym('x', 2)
    other = [ca.Function('smoke_f', [x], [x * 2])]
    assert structure_key(other) != structure_key(a)
