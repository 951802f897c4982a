# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Linear tyre: constant slip and camber stiffnesses with first-order lateral relaxation.

The tyre of the classic linear motorcycle models (Sharp 1971, J. Mech. Eng. Sci. 13(5)
316-329, "model 1"; Limebeer & Sharp 2006, IEEE CSM 26(5) 34-61): the side force obeys

    (sigma / u) dY/dt + Y = C1 alpha + C2 gamma

with ``C1`` the cornering (side-slip) stiffness, ``C2`` the camber stiffness (N/rad) and
``sigma`` the relaxation length (m). Both parts of the force lag: it is the carcass
deflection that relaxes, whatever drives it.

Equations in ISO-W (:mod:`mp3_sim.tyre.base`: y left, a positive slip angle or a lean to the
right gives a negative Fy). The file gives every stiffness as a magnitude (> 0 in the usual
case, as the papers write them)::

    Fy = -s(Fz) (C_alpha alpha + C_gamma gamma)
    Mz =  s(Fz) (C_Malpha alpha - C_Mgamma gamma)     (aligning, twisting; default 0)
    Fx =  s(Fz) C_kappa kappa,   Mx = 0,   My = -f_r R0 Fz tanh(V / v_eps)

Optional friction ceiling (``friction_coefficient`` mu, absent = unlimited): Fx, Fy and Mz
are scaled by ``tanh(q)/q`` with ``q = |(Fx, Fy)| / (mu Fz)``, a smooth friction circle that
leaves every slope at zero slip unchanged (the linearization is the linear tyre's exactly)
and bounds the force at ``mu Fz`` far outside the linear range.

``s(Fz) = 1`` when the file says ``load_dependence: fixed`` (Sharp 1971: the stiffnesses are
numbers at the working load) and ``Fz / fz0`` for ``proportional``. ``C_Malpha > 0`` is the
restoring aligning moment of a pneumatic trail behind the contact, ``C_Mgamma > 0`` the
camber twisting moment turning the wheel towards the lean side.

Relaxation in the project's deflection form (:mod:`mp3_sim.tyre.relaxation`): the lateral
contact deflection ``v`` (m) is driven by the slip velocity *and* by camber,

    dv/dt = V_sy + |V|_s (r_g gamma - v / sigma),    r_g = C_gamma / C_alpha,

and :meth:`transient_slips` returns ``alpha_t = atan(v / sigma - r_g gamma)``, the slip
that, fed with the current gamma into :meth:`forces`, gives the relaxed force: linearized,
``Fy = -C_alpha v / sigma`` and ``(sigma/|V|) dFy/dt + Fy = -(C_alpha alpha + C_gamma gamma)``,
Sharp's law. In the steady state ``alpha_t`` is the ISO slip angle exactly; at zero
deflection the force is ``C_alpha atan(r_g gamma) - C_gamma gamma``, of order
``C_alpha (r_g gamma)^3``. The aligning and twisting moments use ``alpha_t`` and the current
gamma. The longitudinal slip relaxes as in
the base class with its own length. No ROS imports.

File format (YAML, ``format: mp3_stability/linear/1``; documented in config/tyres/README.md).
"""

from typing import Any
from collections.abc import Mapping

from mp3_sim.errors import InputError
from mp3_sim.symbolic import ops_for
from mp3_sim.tyre import relaxation
from mp3_sim.tyre.base import TyreModel
from mp3_sim.tyre.mfmc import _number as mfmc_number
from mp3_sim.tyre.mfmc import read_tyre_document
from mp3_sim.symbolic import Backend, Value

__all__ = ['LinearTyre', 'read_linear', 'FORMAT']

FORMAT = 'mp3_stability/linear/1'
LOAD_DEPENDENCE = ('fixed', 'proportional')
# key -> (unit, default or None if required, lower bound, bound is open)
KEYS = {
    'unloaded_radius': ('m', None, 0.0, True),
    'fz0': ('N', None, 0.0, True),
    'cornering_stiffness': ('N/rad', None, 0.0, True),
    'camber_stiffness': ('N/rad', None, None, False),
    'relaxation_length': ('m', None, 0.0, True),
    'longitudinal_stiffness': ('N', None, 0.0, True),
    'longitudinal_relaxation_length': ('m', None, 0.0, True),
    'aligning_stiffness': ('N m/rad', 0.0, None, False),
    'twisting_stiffness': ('N m/rad', 0.0, None, False),
    'rolling_resistance': ('-', 0.0, 0.0, False),
    'crown_radius': ('m', 0.0, 0.0, False),
    'width': ('m', 0.0, 0.0, False),
    'radial_stiffness': ('N/m', 2.0e5, 0.0, True),
    'radial_damping': ('N s/m', 200.0, 0.0, False),
    'low_speed_damping': ('N s/m', None, 0.0, False),
    'v_low': ('m/s', 1.0, 0.0, True),
    'friction_coefficient': ('-', None, 0.0, True),
}
OPTIONAL_NONE = ('low_speed_damping', 'friction_coefficient')
# Smoothing (N) of |(Fx, Fy)| in the friction ceiling: keeps it differentiable at zero force.
FORCE_EPS = 1e-3


def _number(node: Any, key: str, where: str, unit: str, lo: float | None,
            lo_open: bool) -> float:
    value = mfmc_number(node, key, where)
    if lo is not None and (value < lo or (lo_open and value == lo)):
        raise InputError(f'{key} = {value:g} out of range, accepted '
                         f'{">" if lo_open else ">="} {lo:g} {unit}', where)
    return value


def read_linear(path: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """Read a linear-tyre YAML file; return ``(params, doc)``, params a dict of floats.

    ``params['load_dependence']`` is 'fixed' or 'proportional'. Raises InputError naming the
    file and the key.
    """
    doc = read_tyre_document(path, FORMAT, 'a linear')
    params = {}
    for key, (unit, default, lo, lo_open) in KEYS.items():
        if key not in doc or doc[key] is None:
            if default is None and key not in OPTIONAL_NONE:
                raise InputError(f'missing key {key} ({unit})', str(path))
            params[key] = default
            continue
        params[key] = _number(doc[key], key, str(path), unit, lo, lo_open)
    dep = doc.get('load_dependence')
    if dep not in LOAD_DEPENDENCE:
        raise InputError(f'load_dependence = {dep!r}, accepted: {" | ".join(LOAD_DEPENDENCE)}',
                         str(path))
    params['load_dependence'] = dep
    return params, doc


class LinearTyre(TyreModel):
    """Linear slip/camber tyre with Sharp's first-order relaxation (module docstring)."""

    model = 'linear'

    def __init__(self, params: Mapping[str, Any], doc: dict[str, Any] | None = None,
                 name: str | None = None, path: str = '<linear>') -> None:
        """Build from the parameters of :func:`read_linear` (SI units)."""
        self.params = dict(params)
        self.doc = doc
        p = self.params
        self.proportional = p['load_dependence'] == 'proportional'
        side = str((doc or {}).get('tyreside', 'SYMMETRIC')).upper()
        super().__init__(
            name=name or (doc or {}).get('name', path), path=path,
            unloaded_radius=p['unloaded_radius'], crown_radius=p['crown_radius'],
            width=p['width'], radial_stiffness=p['radial_stiffness'],
            radial_damping=p['radial_damping'], fz_nominal=p['fz0'], tyreside=side,
            low_speed_damping=p['low_speed_damping'], v_low=p['v_low'])

    @classmethod
    def from_file(cls, path: str, name: str | None = None) -> 'LinearTyre':
        """Load a linear-tyre YAML file."""
        params, doc = read_linear(path)
        return cls(params, doc, name=name, path=str(path))

    # --- model pieces (ISO in, ISO out; inputs already clamped and mirrored) --------------
    def _scale(self, fz: Value) -> Any:
        return fz / self.params['fz0'] if self.proportional else 1.0 + 0.0 * fz

    def _camber_ratio(self) -> Any:
        return self.params['camber_stiffness'] / self.params['cornering_stiffness']

    def _pure(self, fz: Value, kappa: Value, alpha: Value, gamma: Value,
              ops: Backend) -> tuple[Value, Value]:
        p, s = self.params, self._scale(fz)
        return (s * p['longitudinal_stiffness'] * kappa,
                -s * (p['cornering_stiffness'] * alpha + p['camber_stiffness'] * gamma))

    def _ceiling(self, fz: Value, fx: Value, fy: Value, ops: Backend) -> Any:
        """Return tanh(q)/q, q = |(fx, fy)| / (mu fz) (1 without a friction coefficient)."""
        mu = self.params['friction_coefficient']
        if mu is None:
            return 1.0
        q = ops.sqrt(fx * fx + fy * fy + FORCE_EPS ** 2) / (mu * fz)
        return ops.tanh(q) / q

    def _forces(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, vx: Value,
                ops: Backend) -> tuple[Value, Value, Value, Value, Value]:
        p, s = self.params, self._scale(fz)
        fx, fy = self._pure(fz, kappa, alpha, gamma, ops)
        mz = s * (p['aligning_stiffness'] * alpha - p['twisting_stiffness'] * gamma)
        c = self._ceiling(fz, fx, fy, ops)
        fx, fy, mz = c * fx, c * fy, c * mz
        my = -p['rolling_resistance'] * p['unloaded_radius'] * fz * ops.tanh(vx / self.v_eps)
        return fx, fy, mz, 0.0 * (fz + kappa + alpha + gamma), my

    def _slip_stiffness(self, fz: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        s = self._scale(fz)
        return (s * self.params['longitudinal_stiffness'],
                s * self.params['cornering_stiffness'])

    def _relaxation(self, fz: Value, vx: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        zero = 0.0 * (fz + vx + gamma)
        return (self.params['longitudinal_relaxation_length'] + zero,
                self.params['relaxation_length'] + zero)

    # --- camber drives the lateral deflection too (Sharp's lagged camber force) ----------
    def slip_state_rhs(self, state: Value, vsx: Value, vsy: Value, vx: Value, fz: Value,
                       gamma: Value) -> Value:
        """Return d(state)/dt for ``state = [u, v]`` (m); camber term in the module docstring."""
        ops = ops_for(state, vsx, vsy, vx, fz, gamma)
        sk, sa = self.relaxation_lengths(fz, vx, gamma)
        du, dv = relaxation.deflection_rhs(state[0], state[1], vsx, vsy, vx, sk, sa,
                                           self.v_eps, ops)
        speed = relaxation.smoothed_speed(vx, self.v_eps, ops)
        dv = dv + speed * self._camber_ratio() * gamma
        return ops.vec(du, dv)

    def transient_slips(self, state: Value, vx: Value, fz: Value, gamma: Value, vsx: Value = None,
                        vsy: Value = None) -> tuple[Value, Value]:
        """Return ``(kappa_t, alpha_t)``: the slips that give the relaxed forces with ``gamma``.

        ``alpha_t = atan(v / sigma - r_g gamma)`` (module docstring); the low-speed
        damping term is the base class's.
        """
        ops = ops_for(state, vx, fz, gamma, vsx, vsy)
        kappa, alpha = super().transient_slips(state, vx, fz, gamma, vsx, vsy)
        sk, sa = self.relaxation_lengths(fz, vx, gamma)
        shifted = state[1] / sa - self._camber_ratio() * gamma
        return kappa, alpha - ops.atan(state[1] / sa) + ops.atan(shifted)

    def state_for_slips(self, kappa: Value, alpha: Value, fz: Value, vx: Value,
                        gamma: Value) -> Value:
        """Return the deflection state ``[u, v]`` (m) in equilibrium with the given slips."""
        ops = ops_for(kappa, alpha, fz, vx, gamma)
        sk, sa = self.relaxation_lengths(fz, vx, gamma)
        return ops.vec(kappa * sk,
                       (ops.tan(alpha) + self._camber_ratio() * gamma) * sa)

    def cornering_stiffness(self, fz: Value, gamma: Value = 0.0) -> Value:
        """Return dFy/dalpha in ISO sign (N/rad, negative for a positive file value)."""
        ops = ops_for(fz, gamma)
        return -self._slip_stiffness(self.clamp_load(fz, ops), gamma, ops)[1]

    def camber_stiffness(self, fz: Value) -> Value:
        """Return dFy/dgamma in ISO sign (N/rad, negative: thrust to the lean side)."""
        ops = ops_for(fz)
        return -self._scale(self.clamp_load(fz, ops)) * self.params['camber_stiffness']
