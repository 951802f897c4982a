# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Step 4 of the build: the reduced first-order equations x' = f(x, z, u, p), 0 = g(...).

From the system's B q'' = h (Kane's form of eq. 1): the ignorable coordinates are set to 0,
the planar rates become body-frame velocities (eq. 5), the dependent coordinates of the rigid
variant are solved from the contacts by unrolled Newton steps (their rates by the implicit-
function theorem), and the accelerations come from a Cholesky solve (compliant tyres) or a
KKT solve with the contact reactions as multipliers (rigid contacts).
"""

from dataclasses import dataclass
from typing import TYPE_CHECKING

import casadi as ca

from mp3_sim.vehicle_model.kinematics import IGNORABLE

if TYPE_CHECKING:
    from mp3_sim.vehicle_model.assembly import AssembledSystem

#: Unrolled Newton steps for the dependent coordinates (quadratic from the upright guess).
NEWTON_STEPS = 6
#: Body-frame names of the planar rates (eq. 5).
PLANAR_RATES = {'x': 'u', 'y': 'v', 'psi': 'r'}


@dataclass
class ReducedState:
    """The state vector x and the full coordinates and rates as expressions of it."""

    x: ca.SX             #: state symbols [q (non-ignorable), w (rates), s (slip states)]
    q_names: list[str]   #: non-ignorable independent coordinates (order of x[:nq])
    rate_coords: list[str]  #: independent coordinates whose rates are w
    q_full: ca.SX        #: every coordinate (n,), ignorable ones 0, dependent ones solved
    qd_full: ca.SX       #: every coordinate rate (n,)
    slip: ca.SX          #: the slip-state part of x
    constraint_jacobian: ca.SX | None = None   #: d(penetrations)/dq, rigid variant only


def reduced_state(assembled: 'AssembledSystem') -> ReducedState:
    """Return the :class:`ReducedState` of an :class:`~.assembly.AssembledSystem`."""
    coords = assembled.coords
    index = {name: i for i, name in enumerate(coords.full)}
    q_names = [name for name in coords.independent if name not in IGNORABLE]
    rate_coords = list(coords.independent)
    n_slip = assembled.tyre_forces.slip_states.numel()
    x = ca.SX.sym('x', len(q_names) + len(rate_coords) + n_slip)
    q_part = x[:len(q_names)]
    w_part = x[len(q_names):len(q_names) + len(rate_coords)]
    q_full = [ca.SX(0)] * len(coords.full)
    for i, name in enumerate(q_names):
        q_full[index[name]] = q_part[i]
    qd_full = [ca.SX(0)] * len(coords.full)
    for i, name in enumerate(rate_coords):
        qd_full[index[name]] = w_part[i]
    constraint_jacobian = None
    if coords.dependent:
        penetrations = ca.vertcat(*assembled.tyre_forces.penetrations)
        constraint_jacobian = ca.jacobian(penetrations, coords.q)
        q_full = _solve_dependent(assembled, penetrations, q_full, index)
        qd_full = _dependent_rates(assembled, constraint_jacobian, q_full, qd_full, index)
    return ReducedState(x, q_names, rate_coords, ca.vertcat(*q_full), ca.vertcat(*qd_full),
                        x[len(q_names) + len(rate_coords):], constraint_jacobian)


def _solve_dependent(assembled: 'AssembledSystem', penetrations: ca.SX, q_full: list[ca.SX],
                     index: dict[str, int]) -> list[ca.SX]:
    """Dependent coordinates from zero penetrations: Newton steps unrolled in SX."""
    coords = assembled.coords
    dep = [index[name] for name in coords.dependent]
    ind = [index[name] for name in coords.independent]
    q_dep = ca.SX.sym('qdep', len(dep))
    q_ind = ca.SX.sym('qind', len(ind))
    q_mixed = [ca.SX(0)] * len(coords.full)   # every entry is set below
    for k, i in enumerate(ind):
        q_mixed[i] = q_ind[k]
    for k, i in enumerate(dep):
        q_mixed[i] = q_dep[k]
    residual = ca.substitute(penetrations, coords.q, ca.vertcat(*q_mixed))
    constraint = ca.Function('constraint', [q_ind, q_dep, assembled.params.vector()],
                             [residual, ca.jacobian(residual, q_dep)])
    # upright guess: r2 = R2, the arms level with the ground (beta = -phi), no pitch
    guess = {'r2': assembled.kinematics.rear_radius, 'beta': -q_full[index['phi']]}
    q_dep_value = ca.vertcat(*[guess.get(name, ca.SX(0)) for name in coords.dependent])
    q_ind_value = ca.vertcat(*[q_full[i] for i in ind])
    for _ in range(NEWTON_STEPS):
        res, jac = constraint(q_ind_value, q_dep_value, assembled.params.vector())
        q_dep_value = q_dep_value - ca.solve(jac, res)
    q_full = list(q_full)
    for k, i in enumerate(dep):
        q_full[i] = q_dep_value[k]
    return q_full


def _dependent_rates(assembled: 'AssembledSystem', constraint_jacobian: ca.SX,
                     q_full: list[ca.SX], qd_full: list[ca.SX],
                     index: dict[str, int]) -> list[ca.SX]:
    """Rates of the dependent coordinates: J_dep qd_dep = -J_ind qd_ind."""
    coords = assembled.coords
    dep = [index[name] for name in coords.dependent]
    ind = [index[name] for name in coords.independent]
    jac = ca.substitute(constraint_jacobian, coords.q, ca.vertcat(*q_full))
    qd_ind = ca.vertcat(*[qd_full[i] for i in ind])
    qd_dep = -ca.solve(jac[:, dep], jac[:, ind] @ qd_ind)
    qd_full = list(qd_full)
    for k, i in enumerate(dep):
        qd_full[i] = qd_dep[k]
    return qd_full


class Substitution:
    """Maps expressions of (q, qd, s, z) of the system onto the reduced state and loads."""

    def __init__(self, assembled: 'AssembledSystem', state: ReducedState) -> None:
        """Substitute ``state`` (ReducedState) and fresh load symbols ``z``."""
        tyres = assembled.tyre_forces
        self.z = ca.SX.sym('z', tyres.loads.numel())
        self._from = ca.vertcat(assembled.coords.q, assembled.coords.qd, tyres.slip_states,
                                tyres.loads)
        self._to = ca.vertcat(state.q_full, state.qd_full, state.slip, self.z)

    def __call__(self, expr: ca.SX) -> ca.SX:
        """``expr`` as an expression of the reduced state and the loads."""
        return ca.substitute(expr, self._from, self._to)


def accelerations(assembled: 'AssembledSystem', state: ReducedState, sub: Substitution,
                  mass: ca.SX, bias: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Coordinate accelerations q'' (n,) and contact reactions lambda (N, rigid only).

    The planar equations are written for body-frame velocities of P2 (eq. 5) at psi = 0:
    x'' = u' - r v, y'' = v' + r u.
    """
    index = {name: i for i, name in enumerate(assembled.coords.full)}
    mass_s, bias_s = sub(mass), sub(bias)
    u, v, r = (state.qd_full[index[name]] for name in ('x', 'y', 'psi'))
    shift = ca.SX.zeros(len(assembled.coords.full))
    shift[index['x']] = -r * v
    shift[index['y']] = r * u
    rhs = bias_s - mass_s @ shift
    if state.constraint_jacobian is None:
        # B is symmetric positive definite: a symbolic Cholesky factor and two triangular
        # solves cost a quarter of a general (QR) solve.
        chol = ca.chol(mass_s)
        return ca.solve(chol, ca.solve(chol.T, rhs)), ca.SX(0, 1), mass_s
    coords = assembled.coords
    jac = state.constraint_jacobian
    jac_dot_qd = ca.jtimes(jac @ coords.qd, coords.q, coords.qd)
    jac_s = sub(jac)
    n_c = jac.size1()
    n = len(coords.full)
    kkt = ca.vertcat(ca.horzcat(mass_s, jac_s.T), ca.horzcat(jac_s, ca.SX.zeros(n_c, n_c)))
    solution = ca.solve(kkt, ca.vertcat(rhs, -sub(jac_dot_qd)))
    # B q'' = h - Jc^T lambda, lambda = normal loads (penetration gradient = -height)
    return solution[:n], solution[n:], mass_s
