# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Steering-torque decomposition: the steer equation of the model, term by term.

After Cossalter, Lot, Massaro & Peretto (2010), "Motorcycle steering torque decomposition"
(Proc. World Congress on Engineering, vol. II): the torque the rider applies about the steering
axis balances the tyre forces' moments about that axis (lateral force times the trail, the
normal load's moment through the steer and camber of the contact point, longitudinal force),
the tyres' own moments (aligning, twisting, rolling resistance), the gravity and the inertia
(centrifugal) of the front assembly, the gyroscopic moments and the steering damper.

Nothing here is a second model. The delta row of the model's own equations of motion
(:meth:`mp3_sim.multibody.System.equations`, full coordinates), written as

    tau = sum_b [m_b Jv_b^T a_b + Jw_b^T (I_b alpha_b + w_b x I_b w_b)]_delta
          + [dV/dq]_delta - sum_tags [Q_tag]_delta + [Jc^T lambda]_delta

is evaluated with the model's accelerations (zero in a steady state) and the forces recorded by
tag when they were added (:attr:`System.parts`). The parts therefore sum to the steering
torque at any state to round-off, not only at a converged trim. Sign: each part is the share
of the rider's torque (N m, + = turning the handlebar left) that it calls for.

Parts (sums over the front wheels; ``by_wheel`` keeps ``<part>.<label>``):
``tyre_lateral`` (Fy about the axis: trail), ``tyre_normal`` (Fz: the contact point's offset from
the axis with steer and camber; the rigid contacts' reactions in the simplified variant),
``tyre_longitudinal`` (Fx), ``tyre_aligning`` (-t Fy'), ``tyre_twisting`` (the camber residual
Mzr), ``tyre_rolling`` (rolling resistance and overturning moments), ``front_gravity``,
``front_inertia`` (the translational and non-spinning rotational inertia of the steered
bodies: centrifugal), ``gyroscopic`` (the wheels' and spinning parts' rotational terms),
``steering_damping``, ``springs`` and ``drag`` (zero unless a spring's stroke turns with the
steer).
"""

from collections.abc import Iterable
from typing import TYPE_CHECKING, Any, cast

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from mp3_sim.multibody import Body, System
from mp3_sim.vehicle_model import assemble_system
from mp3_sim.vehicle_model.assembly import AssembledSystem
from mp3_sim.vehicle_model.equations import Substitution, accelerations, reduced_state

if TYPE_CHECKING:
    from mp3_sim.model import Model
    from mp3_sim.trim import TrimResult

#: Parts in the order of the columns of ``trim --decompose``.
PARTS = ('tyre_lateral', 'tyre_normal', 'tyre_longitudinal', 'tyre_aligning', 'tyre_twisting',
         'tyre_rolling', 'front_gravity', 'front_inertia', 'gyroscopic', 'steering_damping',
         'springs', 'drag')
_CACHE_KEY = 'steering_torque_parts'


def _body_terms(system: System, body: Body, qdd: Any) -> tuple[Any, Any]:
    """Return the translational and rotational inertia terms of one body ((n,) each)."""
    q, qd = system.q, system.qd
    jv = ca.jacobian(body.com, q)
    accel = jv @ qdd + ca.jtimes(jv @ qd, q, qd)
    w_body = body.rot.T @ system.angular_velocity(body)
    jw = ca.jacobian(w_body, qd)
    w_frame = w_body if body.spin is None else body.rot.T @ system.frame_angular_velocity(body)
    rotational = jw.T @ (body.inertia @ (jw @ qdd + ca.jtimes(w_body, q, qd))
                         + ca.cross(w_frame, body.inertia @ w_body))
    return body.mass * (jv.T @ accel), rotational


def _tag_group(tag: str) -> tuple[str, str]:
    """Part of a recorded force tag: ``tyre_lateral.left`` -> ('tyre_lateral', 'left')."""
    head, _, label = tag.partition('.')
    if head.startswith('tyre_'):
        return head, label.partition('.')[0]
    if head == 'spring':
        return 'springs', ''
    return head, ''


def _part_expressions(assembled: AssembledSystem) -> tuple[dict[str, Any], Any]:
    """Return {name: SX} of the steer row's parts on the full coordinates (unreduced)."""
    # AssembledSystem declares its coordinates as a plain object (vehicle_model is untyped)
    system, coords = assembled.system, cast(Any, assembled.coords)
    steer = coords.full.index('delta')
    qdd = ca.SX.sym('qdd', len(coords.full))
    parts: dict[str, Any] = {}

    def add(name: str, value: Any) -> None:
        parts[name] = parts.get(name, 0) + value

    for body in system.bodies:
        translational, rotational = _body_terms(system, body, qdd)
        add('front_inertia', translational[steer])
        spinning = body.spin is not None
        add('gyroscopic' if spinning else 'front_inertia', rotational[steer])
        gravity = ca.gradient(body.mass * system.g * body.com[2], coords.q)[steer]
        add('front_gravity', gravity)
    for tag, (kind, q_force) in system.parts.items():
        group, label = _tag_group(tag)
        scale = system.dissipation if kind == 'dissipative' else 1
        add(f'{group}.{label}' if label else group, -scale * q_force[steer])
    return parts, qdd


def _parts_function(model: 'Model') -> tuple[Any, list[str]]:
    """CasADi Function (x, z, u, p, diss) -> parts (np,), and the part names."""
    cache = model.definition.numeric_functions
    if _CACHE_KEY in cache:
        cached: tuple[Any, list[str]] = cache[_CACHE_KEY]
        return cached
    assembled = assemble_system(model.vehicle, model.variant, model.tyres)
    state = reduced_state(assembled)
    sub = Substitution(assembled, state)
    mass, bias = assembled.system.equations()
    acc, reactions, _ = accelerations(assembled, state, sub, mass, bias)
    parts, qdd = _part_expressions(assembled)
    coords = cast(Any, assembled.coords)
    index = {name: i for i, name in enumerate(coords.full)}
    u, v, r = (state.qd_full[index[name]] for name in ('x', 'y', 'psi'))
    shift = ca.SX.zeros(len(coords.full))
    shift[index['x']], shift[index['y']] = -r * v, r * u
    if reactions.numel():
        # B q'' = h - Jc^T lambda: the rigid contacts' reactions are the normal loads
        steer = coords.full.index('delta')
        assert state.constraint_jacobian is not None, 'rigid contacts have a constraint Jacobian'
        jac = sub(state.constraint_jacobian)
        for i, wheel in enumerate(assembled.kinematics.wheels):
            name = f'tyre_normal.{wheel.label}'
            parts[name] = parts.get(name, 0) + jac[i, steer] * reactions[i]
    names = list(parts)
    values = ca.substitute(sub(ca.vertcat(*[ca.SX(parts[n]) for n in names])), qdd,
                           acc + shift)
    args = [state.x, sub.z, assembled.inputs, assembled.params.vector(),
            assembled.system.dissipation]
    result = (ca.Function('steering_torque_parts', args, [values]), names)
    cache[_CACHE_KEY] = result
    return result


def steering_torque_parts(model: 'Model', x: ArrayLike, z: ArrayLike | None = None,
                          u: ArrayLike = (0.0, 0.0), *, diss: float = 1.0,
                          by_wheel: bool = False) -> dict[str, float]:
    """Decompose the steering torque that the model's steer equation needs at (x, z, u).

    Parameters
    ----------
    model : mp3_sim.model.Model
    x : array_like (nx,)
        State (a trim's ``x``: then the parts sum to its ``u[0]``).
    z : array_like (nz,), optional
        Rigid-contact loads (solved when None).
    u : array_like
        Inputs (the steering torque itself does not enter the parts).
    diss : float
        Dissipation switch, as :meth:`Model.f`.
    by_wheel : bool
        Keep the tyre parts per wheel (``tyre_lateral.left``, ...) instead of their sums.

    Returns
    -------
    dict
        Part name -> N m, in :data:`PARTS` order (every part present, zeros included); they
        sum to the steering torque the steer equation requires at this state and
        acceleration (``steering_torque_total``).
    """
    function, names = _parts_function(model)
    u = model.full_input(u)
    z = model._z(x, z, u, diss)
    values = np.array(function(x, z, u, model.p, diss)).ravel()
    out = {name: 0.0 for name in PARTS}
    for name, value in zip(names, values):
        key = name if by_wheel else name.partition('.')[0]
        out[key] = out.get(key, 0.0) + float(value)
    if by_wheel:
        out = {name: value for name, value in out.items()
               if name not in PARTS or not name.startswith('tyre_')}
    return out


def decomposition_rows(trims: Iterable['TrimResult']) -> list[dict[str, float]]:
    """Trim results -> ``{'<part>_nm': value}`` dicts (the ``trim --decompose`` columns)."""
    rows = []
    for trim in trims:
        parts = steering_torque_parts(trim.model, trim.x, trim.z, trim.u)
        rows.append({f'{name}_nm': value for name, value in parts.items()})
    return rows
