# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The project's vehicle Model as a semi-explicit DAE for the nonlinear tools, and its Hopf points.

**How the forward speed is held: a speed constraint.** The forward speed u of the rear contact
(body frame) is held at the parameter a, and the drive force becomes an algebraic variable
that keeps ``u' = 0`` (an ideal cruise control). So the bifurcation parameter is the speed
itself, exactly as in the linear sweeps, and an oscillation cannot slow the vehicle down.
Under a constant drive force it would, through the tyres' longitudinal slip and the drag:
that system, the simulator's and a fixed-throttle rider's, is :mod:`.throttle`, and its Hopf
character and cycles can differ (docs/numerics.md, "Speed held or free"). In straight
running the out-of-plane modes decouple from u at linear order (mirror symmetry), so the
pairs and their crossing speeds are those of :class:`~mp3_analysis.modes.sweep.EigenSweep`;
the constraint only acts through the nonlinear terms.

DAE (``phi(y, w, a) -> (f, h)``, :mod:`.forms`): y = the model state without u (x, y, psi and
the spin angles are ignorable and not in the state anyway), w = (rigid-contact loads z (N),
drive force (N)), h = (g / weight, u'). The steering torque is held at the steady state's
value (0 in straight running), the other inputs at 0. The dissipation switch is 1.
"""

import copy
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike

from mp3_analysis.nonlinear.collocation import Collocation, PointwiseFn, blocks
from mp3_analysis.nonlinear.forms import FormsAt, ReducedForms
from mp3_analysis.nonlinear.hopf import HopfCharacter, eigenvectors, first_lyapunov
from mp3_sim.errors import InputError
from mp3_sim.model import Model
from mp3_sim.trim import TrimResult, newton

if TYPE_CHECKING:
    from mp3_analysis.modes.sweep import EigenSweep

#: States that leave the symmetry plane (zero in straight running), with their rates.
OUT_OF_PLANE = ('phi', 'delta', 'v', 'r', 'beta', 'frame_twist', 'rear_twist', 'rider_lean')
#: Left/right states of the three-wheeler, equal in straight running.
MIRROR_PAIRS = (('chi11_dot', 'chi12_dot'), ('theta11', 'theta12'),
                ('theta11_dot', 'theta12_dot'), ('left.slip_x', 'right.slip_x'))

#: Relative speed step of the central difference of Re(lambda) in a turn (m/s per m/s).
TURN_SPEED_STEP = 1e-4


class ReducedDAE:
    """What the held-speed and the constant-drive-force DAE share.

    The model and the held steering torque, the constants ``consts`` = (p, c) of ``phi``
    (c = steering torque N m, 1 / weight 1/N: inputs like the parameters p, so that a compiled
    collocation function serves every parameter set of the structure), the derivative forms
    of ``phi`` and the lookup of a state in y. A subclass builds ``phi`` and ``state_names``.
    """

    kind = ''
    #: what y is called in an error message
    state_label = 'state'
    phi: ca.Function
    state_names: list[str]

    def __init__(self, model: Model, steering_torque: float = 0.0):
        """Hold the model, the steering torque (N m) and the constants of ``phi``."""
        self.model = model
        self.steering_torque = float(steering_torque)
        self.iu = model.index('u')
        self.consts = (np.asarray(model.p, float),
                       np.array([self.steering_torque, 1.0 / max(model.total_weight(), 1.0)]))
        self._forms: ReducedForms | None = None

    @property
    def forms(self) -> ReducedForms:
        """The derivative forms of the reduced field (built on first use: a few seconds)."""
        if self._forms is None:
            self._forms = ReducedForms(self.phi, self.consts)
        return self._forms

    def index(self, name: str) -> int:
        """Index of a model state in y."""
        if name not in self.state_names:
            raise InputError(f'no state {name!r} in the {self.state_label} of {self.model.name}')
        return self.state_names.index(name)


class VehicleDAE(ReducedDAE):
    """The Model at a held speed u = a, with the drive force as an algebraic variable.

    ``steering_torque`` (N m) is held constant; straight running uses 0. The same system at
    a constant drive force, speed free, is :class:`.throttle.ThrottleDAE`.
    """

    kind = 'cruise'
    state_label = 'reduced state'        # the state without u

    def __init__(self, model: Model, steering_torque: float = 0.0):
        """Build ``phi`` from the model's symbolic f and g (exact CasADi derivatives)."""
        super().__init__(model, steering_torque)
        self.keep = [i for i in range(model.nx) if i != self.iu]
        self.state_names = [model.state_names[i] for i in self.keep]
        self.n, self.m = len(self.keep), model.nz + 1
        d = model.definition
        y = ca.SX.sym('y', self.n)
        w = ca.SX.sym('w', self.m)
        a = ca.SX.sym('a')
        x = ca.vertcat(y[:self.iu], a, y[self.iu:])
        p, c = ca.SX.sym('p', model.p.size), ca.SX.sym('c', 2)      # consts (ReducedDAE)
        u = ca.vertcat(c[0], w[-1], ca.SX.zeros(model.nu - 2))
        f = d.f(x, w[:-1], u, p, 1.0)
        g = d.g(x, w[:-1], u, p, 1.0) * c[1]        # contact equations in weights
        rest = ca.vertcat(*[f[i] for i in self.keep])
        h = ca.vertcat(g, f[self.iu])
        self.phi = ca.Function('vehicle_dae', [y, w, a, p, c], [rest, h])
        self._blocks = ca.Function('vehicle_blocks', [y, w, a, p, c], [
            ca.jacobian(rest, y), ca.jacobian(rest, w), ca.jacobian(h, y), ca.jacobian(h, w)])

    def reduced_jacobian(self, y: np.ndarray, w: np.ndarray, a: float,
                         steering_torque: float | None = None) -> np.ndarray:
        """dF/dy (n, n) of the reduced field at (y, w, a), with another steering torque."""
        tau = self.steering_torque if steering_torque is None else steering_torque
        c = np.array([tau, self.consts[1][1]])
        fy, fw, hy, hw = (np.array(b) for b in self._blocks(y, w, a, self.consts[0], c))
        return fy - fw @ np.linalg.solve(hw, hy)

    def split(self, trim: TrimResult) -> tuple[np.ndarray, np.ndarray, float]:
        """(y, w, a) of a steady state (:class:`mp3_sim.trim.TrimResult`)."""
        x = np.asarray(trim.x, float)
        return x[self.keep], np.concatenate([np.asarray(trim.z, float),
                                             [float(trim.u[1])]]), float(x[self.iu])

    def full_state(self, y: np.ndarray, a: float) -> np.ndarray:
        """Model state (nx,) from y and the held speed a."""
        return np.insert(np.asarray(y, float), self.iu, a)

    def reduced_state(self, x: np.ndarray) -> np.ndarray:
        """Return the DAE's y of a model state (nx,): the state without u."""
        return np.delete(np.asarray(x, float), self.iu)

    def speed(self, col: Collocation, v: np.ndarray) -> float:
        """Forward speed (m/s) of the cycle ``v``: the parameter (held)."""
        return float(col.unpack(v)[3])

    def drive_force(self, col: Collocation, v: np.ndarray) -> float:
        """Mean drive force (N) over the cycle ``v`` (Gauss quadrature in time)."""
        W = col.unpack(v)[1]
        return float(np.dot(np.tile(col.weights, col.N), W[:, :, -1].ravel()) / col.N)

    def speed_per_parameter(self, hp: 'HopfPoint') -> float:
        """|du/da| of the steady state: 1 (the parameter is the speed)."""
        return 1.0

    def pointwise(self, k: int, model: Model | None = None) -> PointwiseFn:
        """Return an evaluator of f, h and derivatives at k points from the Model's functions.

        The layout of :func:`.collocation.pointwise_from_phi`, built from ``f``, ``g`` and
        ``lin`` of ``model`` (default: this DAE's; give a compiled Model of the same vehicle
        for speed), mapped over the k points: the same exact derivatives, one call each.
        """
        model = model or self.model
        fun = model.functions()
        f_map, g_map, lin_map = (fun[name].map(k) for name in ('f', 'g', 'lin'))
        keep, iu, nx, nz, nu = self.keep, self.iu, model.nx, model.nz, model.nu
        tau, scale = self.consts[1]
        p = self.consts[0]

        def evaluate(yc: np.ndarray, wc: np.ndarray, a: float) -> dict[str, np.ndarray]:
            x = np.insert(yc, iu, a, axis=0)
            u = np.zeros((nu, k))
            u[0], u[1] = tau, wc[-1]
            z = wc[:-1]
            f = np.array(f_map(x, z, u, p, 1.0))
            g = np.array(g_map(x, z, u, p, 1.0)) * scale
            fx, fz, gx, gz, fu, gu = (blocks(b, r, c, k) for b, r, c in zip(
                lin_map(x, z, u, p, 1.0), (nx, nx, nz, nz, nx, nz), (nx, nz, nx, nz, nu, nu)))
            hx = np.concatenate([gx * scale, fx[:, iu:iu + 1, :]], axis=1)    # (k, m, nx)
            hw = np.concatenate([np.concatenate([gz * scale, gu[:, :, 1:2] * scale], 2),
                                 np.concatenate([fz[:, iu:iu + 1], fu[:, iu:iu + 1, 1:2]],
                                                2)], 1)
            fw = np.concatenate([fz[:, keep], fu[:, keep, 1:2]], 2)
            return {'f': f[keep].T, 'h': np.concatenate([g, f[iu:iu + 1]]).T,
                    'fy': fx[:, keep][:, :, keep], 'fw': fw, 'fa': fx[:, keep, iu],
                    'hy': hx[:, :, keep], 'hw': hw, 'ha': hx[:, :, iu]}
        return evaluate


class HopfPoint(NamedTuple):
    """A Hopf point of a vehicle: the steady state and the Hopf data there."""

    speed: float            #: speed V at the Hopf point (m/s), refined on the reduced model
    trim: TrimResult        #: the steady state there
    #: the DAE it was computed with: :class:`VehicleDAE` (speed held) or
    #: :class:`.throttle.ThrottleDAE` (constant drive force; then a0 is that force, N)
    dae: Any
    y0: np.ndarray          #: reduced state
    w0: np.ndarray          #: loads and drive force
    a0: float               #: held forward speed u (= speed in straight running)
    at: FormsAt             #: the derivative forms there
    hopf: HopfCharacter     #: l1, dmu/dV, eigenvectors


def symmetric(model: Model, x: ArrayLike) -> np.ndarray:
    """Straight-running state ``x`` made exactly mirror-symmetric.

    The trim leaves out-of-plane states at rounding level (1e-12), not 0. The tyre laws have
    terms like sign(slip) and sqrt(kappa^2 + tan(alpha)^2) whose third derivatives at zero
    slip depend on which side of zero a 1e-12 lands; at the exact symmetric state they take
    the mean of both sides, the coefficient a symmetric oscillation averages.
    """
    x = np.array(x, float)
    names = model.state_names
    for i, name in enumerate(names):
        if name.removesuffix('_dot') in OUT_OF_PLANE or name.endswith('.slip_y'):
            x[i] = 0.0
    for left, right in MIRROR_PAIRS:
        if left in names and right in names:
            i, j = names.index(left), names.index(right)
            x[i] = x[j] = 0.5 * (x[i] + x[j])
    return x


def hopf_point(model: Model, trim: TrimResult, radius: float = math.inf,
               omega_guess: float | None = None, dae: VehicleDAE | None = None,
               refine: int = 3) -> HopfPoint:
    """Hopf data at the crossing near the steady state ``trim``, refined in speed.

    Newton on Re(lambda)(V) = 0 with d Re(lambda) / dV (``refine`` steps at most, stopping at
    |Re lambda| < 1e-10 1/s), re-trimming at each speed. In straight running dmu/dV is exact
    (:func:`.hopf.first_lyapunov`); in a turn (steering torque held at the trim value in the
    DAE) it is the central difference along the turn of radius ``radius``.
    """
    straight = math.isinf(radius)
    for _ in range(refine + 1):
        if dae is None or not straight:
            dae = VehicleDAE(model, 0.0 if straight else float(trim.u[0]))
        if straight:
            trim = copy.copy(trim)
            trim.x, trim._jacobians = symmetric(model, trim.x), None
        y0, w0, a0 = dae.split(trim)
        at = dae.forms.at(y0, w0, a0)
        hopf = first_lyapunov(at, omega_guess)
        if not straight:
            hopf = hopf._replace(dmu_da=_turn_slope(dae, trim, radius, hopf.omega))
        omega_guess = hopf.omega
        if abs(hopf.re_lambda) < 1e-10 or not math.isfinite(hopf.dmu_da) or hopf.dmu_da == 0:
            break
        speed = trim.speed - hopf.re_lambda / hopf.dmu_da
        nxt = newton(model, speed, radius, trim.x, trim.z, trim.u)
        if not nxt.converged:
            break
        trim = nxt
    return HopfPoint(float(trim.speed), trim, dae, y0, w0, a0, at, hopf)


def _turn_slope(dae: VehicleDAE, trim: TrimResult, radius: float, omega: float) -> float:
    """Return d Re(lambda) / dV of the pair near i omega along the turn (central difference)."""
    h = TURN_SPEED_STEP * trim.speed
    re = []
    for v in (trim.speed - h, trim.speed + h):
        t = newton(dae.model, v, radius, trim.x, trim.z, trim.u)
        if not t.converged:
            return float('nan')
        lam, _q, _p = eigenvectors(dae.reduced_jacobian(*dae.split(t), float(t.u[0])), omega)
        re.append(lam.real)
    return (re[1] - re[0]) / (2 * h)


def crossing_hopf_points(sweep: 'EigenSweep', modes: Sequence[str] | None = None,
                         ) -> list[tuple[dict[str, Any], HopfPoint]]:
    """(crossing, HopfPoint) for every complex-pair crossing of an EigenSweep.

    ``modes``: names to keep (default all main modes). Real-root crossings (freq_hz 0) are
    not Hopf points and are left out by the caller's contract (they are listed by
    ``critical``).
    """
    out = []
    for cross in sweep.crossings():
        if cross['freq_hz'] <= 0 or (modes is not None and cross['mode'] not in modes):
            continue
        k = int(np.argmin(np.abs(sweep.speeds - cross['speed_mps'])))
        near = sweep.trims[k]
        trim = newton(sweep.model, cross['speed_mps'], sweep.radius, near.x, near.z, near.u)
        if not trim.converged:
            raise InputError(f"no steady state at the {cross['mode']} crossing "
                             f"{cross['speed_mps']:.4f} m/s (residual {trim.residual:.3g})")
        out.append((cross, hopf_point(sweep.model, trim, sweep.radius,
                                      2 * math.pi * cross['freq_hz'])))
    return out


def hopf_row(cross: dict[str, Any], hp: HopfPoint) -> dict[str, Any]:
    """Return the `hopf` fields of one crossing (docs/contracts.md)."""
    h, dae = hp.hopf, hp.dae
    coeff = np.degrees(h.amplitude_coefficients())
    q_steer, q_roll = h.q[dae.index('delta')], h.q[dae.index('phi')]
    return {'mode': cross['mode'], 'branch': cross['branch'], 'direction': cross['direction'],
            'sweep_speed_mps': cross['speed_mps'], 'speed_mps': hp.speed,
            'freq_hz': h.omega / (2 * math.pi), 'l1': h.l1, 'verdict': h.verdict,
            'dre_dv': h.dmu_da, 're_residual': h.re_lambda,
            'cycle_side': 'above' if h.cycle_side() > 0 else 'below',
            'steer_amp_deg_per_sqrt_mps': float(coeff[dae.index('delta')]),
            'roll_amp_deg_per_sqrt_mps': float(coeff[dae.index('phi')]),
            'roll_over_steer': float(abs(q_roll) / abs(q_steer)),
            'roll_phase_deg': float(np.degrees(np.angle(q_roll / q_steer)))}
