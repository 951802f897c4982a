# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The vehicle at a constant drive force: forward speed a state (a rider with a fixed throttle).

:class:`.vehicle.VehicleDAE` holds the speed by an ideal cruise control (the drive force an
algebraic variable). A rider does not: at a fixed throttle the drive force is constant and the
forward speed u is a state. Along a cycle the tyres' longitudinal slip and the drag then take
energy out of u, so the cycle's mean speed is lower than that of the steady state at the same
force, and the speed oscillates at twice the cycle's frequency; both act back on the lateral
motion at cubic order. So the Hopf character (l1), the branch and its Floquet multipliers of
this system differ from the held-speed ones, and it is this system that the simulator
(constant drive force, mp3_sim.simulate) integrates. The linear part at the crossing is the
same (straight running: u decouples from the out-of-plane modes), so the Hopf point is the
same steady state, at the drive force it needs (the continuation parameter, N); the extra
root, the speed's own relaxation under the drag, is real and stable.

DAE (``phi(y, w, a) -> (f, h)``, :mod:`.forms`): y = the whole model state, w = the
rigid-contact loads z (N), a = drive force (N), h = g / weight.
"""

import copy
import math
import weakref
from collections.abc import Callable

import casadi as ca
import numpy as np

from mp3_analysis.nonlinear.collocation import Collocation, blocks
from mp3_analysis.nonlinear.hopf import first_lyapunov
from mp3_analysis.nonlinear.vehicle import HopfPoint, ReducedDAE, VehicleDAE, symmetric
from mp3_sim.errors import InputError
from mp3_sim.model import Model
from mp3_sim.trim import TrimResult, straight

PointwiseFn = Callable[[np.ndarray, np.ndarray, float], dict[str, np.ndarray]]


class ThrottleDAE(ReducedDAE):
    """The Model at a constant drive force ``a`` (N), forward speed free (a state).

    The interface of :class:`.vehicle.VehicleDAE` (``phi``, ``consts``, ``forms``, ``split``,
    ``full_state``, ``reduced_state``, ``pointwise``, ``index``, ``speed``, ``drive_force``).
    """

    kind = 'throttle'

    def __init__(self, model: Model, steering_torque: float = 0.0):
        """Build ``phi`` from the model's symbolic f and g (exact CasADi derivatives)."""
        super().__init__(model, steering_torque)
        self.state_names = list(model.state_names)
        self.n, self.m = model.nx, model.nz
        d = model.definition
        x, z, a = ca.SX.sym('x', self.n), ca.SX.sym('z', self.m), ca.SX.sym('a')
        p, c = ca.SX.sym('p', model.p.size), ca.SX.sym('c', 2)
        u = ca.vertcat(c[0], a, ca.SX.zeros(model.nu - 2))
        self.phi = ca.Function('throttle_dae', [x, z, a, p, c], [
            d.f(x, z, u, p, 1.0), d.g(x, z, u, p, 1.0) * c[1]])

    def split(self, trim: TrimResult) -> tuple[np.ndarray, np.ndarray, float]:
        """(y, w, a) of a steady state: the model state, the loads and the drive force."""
        return (np.asarray(trim.x, float).copy(), np.asarray(trim.z, float).copy(),
                float(trim.u[1]))

    def full_state(self, y: np.ndarray, a: float) -> np.ndarray:
        """Model state (nx,) from y (y is the model state; ``a`` is a force, not a state)."""
        return np.asarray(y, float).copy()

    def reduced_state(self, x: np.ndarray) -> np.ndarray:
        """Return the DAE's y of a model state (nx,): the state itself."""
        return np.asarray(x, float)

    def pointwise(self, k: int, model: Model | None = None) -> PointwiseFn:
        """Return an evaluator of f, h and derivatives at k points (the Model's functions).

        The layout of :func:`.collocation.pointwise_from_phi`; ``model``: a (compiled) Model
        of the same vehicle for speed (default: this DAE's).
        """
        model = model or self.model
        fun = model.functions()
        f_map, g_map, lin_map = (fun[name].map(k) for name in ('f', 'g', 'lin'))
        nx, nz, nu = model.nx, model.nz, model.nu
        tau, scale = self.consts[1]
        p = self.consts[0]

        def evaluate(yc: np.ndarray, wc: np.ndarray, a: float) -> dict[str, np.ndarray]:
            u = np.zeros((nu, k))
            u[0], u[1] = tau, a
            f = np.array(f_map(yc, wc, u, p, 1.0))
            g = np.array(g_map(yc, wc, u, p, 1.0)) * scale
            fx, fz, gx, gz, fu, gu = (blocks(b, r, c, k) for b, r, c in zip(
                lin_map(yc, wc, u, p, 1.0), (nx, nx, nz, nz, nx, nz), (nx, nz, nx, nz, nu, nu)))
            return {'f': f.T, 'h': g.T, 'fy': fx, 'fw': fz, 'fa': fu[:, :, 1],
                    'hy': gx * scale, 'hw': gz * scale, 'ha': gu[:, :, 1] * scale}
        return evaluate

    def speed(self, col: Collocation, v: np.ndarray) -> float:
        """Mean forward speed u (m/s) over the cycle ``v`` (Gauss quadrature in time)."""
        Y = col.unpack(v)[0]
        return float(np.dot(np.tile(col.weights, col.N), Y[:, 1:, self.iu].ravel()) / col.N)

    def drive_force(self, col: Collocation, v: np.ndarray) -> float:
        """Drive force (N) of the cycle ``v``: the parameter."""
        return float(col.unpack(v)[3])

    def speed_per_parameter(self, hp: HopfPoint) -> float:
        """|du/da| (m/s per N) of the steady state at the Hopf point ``hp``."""
        return float(abs(np.linalg.solve(hp.at.A, hp.at.F_a)[self.iu]))


#: the ThrottleDAE of each held DAE (weak keys: it goes with the held DAE)
_THROTTLE: 'weakref.WeakKeyDictionary[VehicleDAE, ThrottleDAE]' = weakref.WeakKeyDictionary()


def throttle_dae(held: VehicleDAE) -> ThrottleDAE:
    """Return the ThrottleDAE of the held DAE's model (one per held DAE: forms reused)."""
    cached = _THROTTLE.get(held)
    if cached is None:
        cached = _THROTTLE[held] = ThrottleDAE(held.model, held.steering_torque)
    return cached


def throttle_point(hp: HopfPoint) -> HopfPoint:
    """Return the Hopf point ``hp`` (speed held) at a constant drive force, speed free.

    Straight running only (in a turn u couples to the lateral motion at linear order and
    the crossing moves). The steady state is the same; l1, dmu/da (1/s per N) and the
    eigenvectors are those of the throttle system (:func:`.hopf.first_lyapunov`).
    """
    if hp.dae.steering_torque != 0.0 or not math.isinf(hp.trim.radius):
        raise InputError('the constant-drive-force (throttle) Hopf point is for straight '
                         'running only')
    dae = throttle_dae(hp.dae)
    trim = copy.copy(hp.trim)
    trim.x = symmetric(dae.model, trim.x)
    y0, w0, a0 = dae.split(trim)
    at = dae.forms.at(y0, w0, a0)
    hopf = first_lyapunov(at, hp.hopf.omega)
    return HopfPoint(hp.speed, trim, dae, y0, w0, a0, at, hopf)


def straight_at_force(model: Model, force: float, guess: float,
                      tol: float = 1e-9) -> TrimResult:
    """Straight-running steady state whose drive force is ``force`` (N): secant in speed.

    ``guess``: a speed (m/s) near the answer. Raises InputError when it does not converge.
    """
    v0, v1 = guess, guess * 1.01
    f0, f1 = (float(straight(model, v).u[1]) - force for v in (v0, v1))
    for _ in range(30):
        if f1 == f0:
            break
        v0, v1, f0 = v1, v1 - f1 * (v1 - v0) / (f1 - f0), f1
        trim = straight(model, v1)
        f1 = float(trim.u[1]) - force
        if abs(f1) < tol * max(1.0, abs(force)):
            return trim
    raise InputError(f'no straight-running steady state at a drive force of {force:g} N')


#: The `hopf` fields of the throttle system (straight running), docs/contracts.md.
THROTTLE_FIELDS = ['drive_force_n', 'l1_throttle', 'verdict_throttle', 'dre_dforce',
                   'cycle_side_throttle', 'steer_amp_deg_per_sqrt_n']


def throttle_row(hp: HopfPoint) -> dict[str, float | str]:
    """Return the throttle system's Hopf data at the crossing ``hp`` (straight running).

    ``drive_force_n`` (N) at the crossing, ``l1_throttle`` and its verdict, ``dre_dforce``
    (d Re lambda / d drive force, 1/s per N), the side (in drive force) of the cycle and the
    steer amplitude law (half peak-to-peak = coefficient x sqrt(|force - drive_force_n|)).
    """
    tp = throttle_point(hp)
    h = tp.hopf
    coeff = math.degrees(float(h.amplitude_coefficients()[tp.dae.index('delta')]))
    return {'drive_force_n': tp.a0, 'l1_throttle': h.l1, 'verdict_throttle': h.verdict,
            'dre_dforce': h.dmu_da,
            'cycle_side_throttle': 'above' if h.cycle_side() > 0 else 'below',
            'steer_amp_deg_per_sqrt_n': coeff}
