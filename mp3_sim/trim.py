# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Direct trim solver: steady straight running and steady turns, by Newton with the exact Jacobian.

A steady state at speed V (of the rear contact P2) on a circle of radius R (R > 0 turns left,
R < 0 right, R = inf straight) solves

    f(x, z, u) = 0,  g(x, z, u) = 0,  r - V/R = 0,  sqrt(u^2 + v^2) - V = 0

for the state x, the contact loads z and both inputs (steering torque, drive force): the drive
force balances drag and rolling resistance, the steering torque holds the steer. Newton uses
the model's exact Jacobian; continuation goes in yaw rate from straight running, then in speed,
with step halving. Convergence needs both a small step and a small residual (docs/numerics.md).
"""

import math
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING, Any, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_sim.errors import InputError

if TYPE_CHECKING:
    from mp3_sim.model import Model
    from mp3_sim.state_space import Linearization

#: A float array (states, loads, inputs, Jacobians).
FloatArray = NDArray[np.float64]
#: The DAE Jacobians of :meth:`mp3_sim.model.Model.jacobians`: f_x, f_z, g_x, g_z, f_u, g_u.
Jacobians = tuple[FloatArray, ...]


class TrimResult:
    """One steady state: the state, loads, inputs, residual norm and whether it converged."""

    def __init__(self, model: 'Model', speed: float, radius: float, x: FloatArray,
                 z: FloatArray, u: FloatArray, residual: float, converged: bool,
                 iterations: int) -> None:
        """Store the operating point (SI units)."""
        self.model = model
        self.speed = speed
        self.radius = radius
        self.x, self.z, self.u = x, z, u
        self.residual = residual
        self.converged = converged
        self.iterations = iterations
        self._jacobians: Jacobians | None = None

    def __repr__(self) -> str:
        """Speed, radius, roll, steer, and whether it converged."""
        return (f'TrimResult({self.model.name}, {self.speed:g} m/s, R = {self.radius:g} m: '
                f'roll {self.value("phi"):.4g} rad, steer {self.value("delta"):.4g} rad, '
                f'{"converged" if self.converged else "not converged"}, '
                f'residual {self.residual:.3g})')

    def jacobians(self) -> Jacobians:
        """Return the model's DAE Jacobians here (:meth:`Model.jacobians`), evaluated once."""
        if self._jacobians is None:
            self._jacobians = self.model.jacobians(self.x, self.z, self.u)
        return self._jacobians

    def linearize(self) -> 'Linearization':
        """Return the linearization here, as :meth:`Model.linearize` (cached Jacobians)."""
        return self.model.linearization(self.model.eliminate_loads(self.jacobians()), self.x,
                                        self.z, self.u)

    def value(self, name: str) -> float:
        """Return a state by name, or 0.0 when the model has no such state."""
        return float(self.x[self.model.index(name)]) if name in self.model.state_names \
            else 0.0

    @property
    def yaw_rate(self) -> float:
        """Yaw rate r (rad/s)."""
        return self.value('r')

    def row(self) -> dict[str, float]:
        """Return the trim CSV fields (the `trim` columns of docs/contracts.md)."""
        m = self.model
        pitch = self.value('theta3') if 'theta3' in m.state_names else \
            float(m.outputs(self.x, self.z, self.u)['q_full'][m.defn.coords_full.index('theta3')])
        return {'roll_rad': self.value('phi'), 'steer_rad': self.value('delta'),
                'steering_torque_nm': float(self.u[0]), 'drive_force_n': float(self.u[1]),
                'pitch_rad': pitch, 'yaw_rate_rps': self.yaw_rate,
                'residual': float(self.residual)}


CONTRACTION = 0.2   # a reused Jacobian is kept while a full step shrinks the residual 5-fold


class _Equations:
    """The steady-state equations at one speed and radius; unknowns y = [x, z, u]."""

    def __init__(self, model: 'Model', speed: float, radius: float) -> None:
        """Fix the operating point and what every evaluation needs (indices, weight)."""
        self.model, self.speed, self.radius = model, speed, radius
        self.nx, self.nz = model.nx, model.nz
        self.iu, self.iv, self.ir = (model.index(n) for n in ('u', 'v', 'r'))
        self.weight = max(model.total_weight(), 1.0)     # contact equations in N / weight
        self.yaw = 0.0 if math.isinf(radius) else speed / radius

    def split(self, y: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Return the (x, z, u) views of y."""
        nx, nz = self.nx, self.nz
        return y[:nx], y[nx:nx + nz], y[nx + nz:]

    def residual(self, y: FloatArray) -> FloatArray:
        """Return [f, g / weight, r - V/R, |(u, v)| - V] at y."""
        x, z, u = self.split(y)
        m = self.model
        f = m.f(x, z, u)
        g = m.g(x, z, u) if self.nz else np.zeros(0)
        extra = np.array([x[self.ir] - self.yaw, math.hypot(x[self.iu], x[self.iv]) - self.speed])
        return np.concatenate([f, g / self.weight, extra])

    def jacobian(self, y: FloatArray, blocks: Sequence[FloatArray] | None = None) -> FloatArray:
        """Return d residual / d y at y, with ``blocks`` (Model.jacobians) given or at y."""
        x, z, u = self.split(y)
        fx, fz, gx, gz, fu, gu = blocks if blocks is not None else \
            self.model.jacobians(x, z, u)
        nx, nz, nu, w = self.nx, self.nz, u.size, self.weight
        iu, iv = self.iu, self.iv
        n = nx + nz + 2
        jac = np.zeros((n, n))
        # the trimmed inputs are the first nu inputs of the model
        jac[:nx, :nx], jac[:nx, nx:nx + nz], jac[:nx, nx + nz:] = fx, fz, fu[:, :nu]
        if nz:
            jac[nx:nx + nz, :nx] = gx / w
            jac[nx:nx + nz, nx:nx + nz] = gz / w
            jac[nx:nx + nz, nx + nz:] = gu[:, :nu] / w
        jac[nx + nz, self.ir] = 1.0
        speed_now = max(math.hypot(x[iu], x[iv]), 1e-9)  # d|(u, v)| / d(u, v) = (u, v) / |.|
        jac[nx + nz + 1, iu] = x[iu] / speed_now
        jac[nx + nz + 1, iv] = x[iv] / speed_now
        return jac


def _norm(v: FloatArray) -> float:
    """Euclidean norm of a real vector (what numpy.linalg.norm computes, without its checks)."""
    return math.sqrt(v.dot(v))


def _linear_solve(jac: FloatArray, rhs: FloatArray) -> FloatArray | None:
    """Newton step: LU solve, least squares (minimum norm) if jac is singular, else None."""
    try:
        step = np.linalg.solve(jac, rhs)
        if np.isfinite(step).all():
            return cast(FloatArray, step)
    except np.linalg.LinAlgError:
        pass
    try:
        return cast(FloatArray, np.linalg.lstsq(jac, rhs, rcond=None)[0])
    except np.linalg.LinAlgError:
        return None


def _line_search(eq: _Equations, y: FloatArray, step: FloatArray, res: FloatArray,
                 tol: float) -> tuple[float, FloatArray, FloatArray]:
    """Damped step: the largest of 1, 1/2, 1/4... that lowers the residual; (lam, y, res)."""
    lam, norm0 = 1.0, _norm(res)
    while lam > 1e-3:
        trial = y + lam * step
        res_t = eq.residual(trial)
        if np.isfinite(res_t).all() and _norm(res_t) < max(norm0, 1e-300) * (
                1 - 1e-4 * lam) or _norm(res_t) < tol:
            break
        lam *= 0.5
    return lam, trial, res_t


def _reused_step(eq: _Equations, y: FloatArray, jac: FloatArray, res: FloatArray,
                 tol: float) -> tuple[FloatArray, FloatArray, FloatArray] | None:
    """Full step with a reused Jacobian: (step, y, residual), or None if it does not contract."""
    step = _linear_solve(jac, -res)
    if step is None:
        return None
    trial = y + step
    res_t = eq.residual(trial)
    norm_t = _norm(res_t)
    if np.isfinite(res_t).all() and (norm_t <= CONTRACTION * _norm(res)
                                       or norm_t < tol):
        return step, trial, res_t
    return None


def _polish(eq: _Equations, y: FloatArray, res: FloatArray,
            tol: float) -> tuple[FloatArray, FloatArray]:
    """One exact, undamped Newton step where the residual is above ``tol``; kept if it helps.

    A small (chord or damped) step does not mean a small error where the equations are
    stiff (the non-slip dampers give condition numbers of 1e10): a tiny exact step there can
    cut the residual 100-fold. Finishing every trim this way makes the steady state, and the
    modes named from it, independent of the path that led to it (docs/numerics.md).
    """
    if np.abs(res).max() <= tol:
        return y, res
    step = _linear_solve(eq.jacobian(y), -res)
    if step is None:
        return y, res
    trial = y + step
    res_t = eq.residual(trial)
    if np.isfinite(res_t).all() and np.abs(res_t).max() < np.abs(res).max():
        return trial, res_t
    return y, res


def _newton(eq: _Equations, y: FloatArray, tol: float, max_iter: int,
            blocks: Sequence[FloatArray] | None = None) -> TrimResult:
    """Damped Newton from y; with ``blocks`` (a nearby point's Model.jacobians) a chord.

    A reused Jacobian (the nearby one, then the last one evaluated) gives a full step that
    is kept when it shrinks the residual by CONTRACTION; otherwise the exact Jacobian at the
    iterate gives a damped Newton step. Convergence needs a small step and a small residual.
    """
    reuse = blocks is not None
    res = eq.residual(y)
    jac: FloatArray | None = eq.jacobian(y, blocks) if reuse else None
    step: FloatArray | None
    for it in range(1, max_iter + 1):
        done = _reused_step(eq, y, jac, res, tol) if jac is not None else None
        if done is not None:
            step, lam = done[0], 1.0
            y, res = done[1], done[2]
        else:
            jac = eq.jacobian(y)
            step = _linear_solve(jac, -res)
            if step is None:
                break
            lam, y, res = _line_search(eq, y, step, res, tol)
        step_norm = lam * (np.abs(step) / np.maximum(1.0, np.abs(y))).max()
        if step_norm < tol and np.abs(res).max() < 1e3 * tol:
            y, res = _polish(eq, y, res, tol)
            return TrimResult(eq.model, eq.speed, eq.radius, *eq.split(y),
                              np.abs(res).max(), True, it)
        if not reuse:
            jac = None
    return TrimResult(eq.model, eq.speed, eq.radius, *eq.split(y), np.abs(res).max(),
                      False, max_iter)


def steady_state_jacobian(result: TrimResult) -> tuple[FloatArray, float]:
    """Return (d residual / d y, W) of the steady-state equations at a TrimResult.

    y = [x, z, u]; the residual is [f, g / W, r - V/R, |(u, v)| - V] with W the vehicle's
    weight (N): what the implicit-function theorem needs to move the steady state with a
    parameter (:mod:`mp3_analysis.sensitivity.exact`).
    """
    eq = _Equations(result.model, result.speed, result.radius)
    y = np.concatenate([result.x, result.z, result.u]).astype(float)
    return eq.jacobian(y, result.jacobians()), eq.weight


def newton(model: 'Model', speed: float, radius: float, x: ArrayLike, z: ArrayLike,
           u: ArrayLike, *, tol: float = 1e-9, max_iter: int = 40) -> TrimResult:
    """Newton on the steady-state equations from (x, z, u); return a TrimResult."""
    y = np.concatenate([x, z, u]).astype(float)
    return _newton(_Equations(model, speed, radius), y, tol, max_iter)


def newton_from(near: TrimResult, speed: float, radius: float, x: ArrayLike, z: ArrayLike,
                u: ArrayLike, *, tol: float = 1e-9, max_iter: int = 40) -> TrimResult:
    """Newton from (x, z, u) that starts with the Jacobian of the steady state ``near``.

    Along a sweep the previous steady state's Jacobian (evaluated once for its
    linearization, :meth:`TrimResult.jacobians`) is close to the next one's: it is reused
    while its full steps contract the residual, and replaced by the exact Jacobian at the
    iterate when one does not. The convergence test is :func:`newton`'s, so the result
    agrees with it to the solver tolerance; only Jacobian evaluations are saved.
    """
    y = np.concatenate([x, z, u]).astype(float)
    return _newton(_Equations(near.model, speed, radius), y, tol, max_iter,
                   blocks=near.jacobians())


def scale_rates(model: 'Model', x: FloatArray, factor: float) -> FloatArray:
    """Copy of ``x`` with u, v, r and the spin rates scaled by ``factor``.

    A guess for a neighbouring speed: at fixed path and lean the kinematic rates grow with
    speed (kinematic similarity).
    """
    x = x.copy()
    for name in model.defn.w_names:
        if name in ('u', 'v', 'r') or name.startswith('chi'):
            x[model.index(name)] *= factor
    return x


SETTLE = ('r2', 'theta2', 'theta3', 'theta1', 'theta11', 'theta12', 'z1')


def settle(model: 'Model', x: FloatArray, iterations: int = 30,
           tol: float = 1e-10) -> FloatArray:
    """Let the in-plane positions sag into static equilibrium (compliant models).

    The upright guess has undeformed tyres, so the front wheels carry no load and the first
    Newton step of the full trim, linearized at zero load, is far off. A small Newton on the
    accelerations of the bounce, pitch and suspension coordinates alone (rates and slips
    held) finds the sag first; its Jacobian block is that of stiff springs, well conditioned.
    """
    names = [n for n in SETTLE if n in model.state_names]
    if not names:
        return x
    x = x.copy()
    pos = [model.index(n) for n in names]
    acc = [model.index(f'{n}_dot') for n in names]
    for _ in range(iterations):
        f = model.f(x)[acc]
        a, _ = model.linearize(x)
        step = np.linalg.solve(a[np.ix_(acc, pos)], -f)
        lam = 1.0
        while lam > 1e-3 and np.max(np.abs(lam * step)) > 0.05:   # at most 5 cm / 0.05 rad
            lam *= 0.5
        x[pos] += lam * step
        if np.max(np.abs(lam * step)) < tol:
            break
    return x


def initial_guess(model: 'Model', speed: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Upright straight running at ``speed``, sagged into static equilibrium, zero inputs."""
    x = settle(model, model.straight_state(speed))
    z = model.solve_z(x) if model.nz else np.zeros(0)
    return x, z, np.zeros(2)


def straight(model: 'Model', speed: float, *,
             start: tuple[FloatArray, FloatArray, FloatArray] | None = None) -> TrimResult:
    """Steady straight running at ``speed`` (m/s); ``start`` (x, z, u) replaces the guess.

    >>> from mp3_sim.model import Model
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    >>> trim = straight(model, 10.0)
    >>> trim.converged, trim.value('phi'), trim.value('u')      # upright, rad; m/s
    (True, 0.0, 10.0)
    """
    x, z, u = start if start is not None else initial_guess(model, speed)
    x = x.copy()
    x[model.index('u')] = speed
    return newton(model, speed, math.inf, x, z, u)


def sweep(model: 'Model', speeds: Iterable[float], radius: float = math.inf, *,
          progress: Callable[[TrimResult], Any] | None = None) -> list[TrimResult]:
    """Steady states at each speed (list of TrimResult), by continuation.

    Straight running (radius inf) continues in speed. A turn first continues in yaw rate from
    straight running at the first speed (curvature steps from 0 to 1/R), then in speed; a
    failed step is halved. A point that does not converge is returned with converged=False
    and its residual: the sweep goes on from the last good point.

    A turn's roll is close to the point-mass balance tan(phi) = -V^2 / (g R) (positive roll
    leans right, R > 0 turns left); the wheels' gyroscopic moments and the mass-centre offsets
    make the difference:

    >>> from mp3_sim.model import Model
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    >>> [turn] = sweep(model, [8.0], 20.0)
    >>> turn.converged, round(turn.yaw_rate, 12)                 # r = V / R, rad/s
    (True, 0.4)
    >>> abs(turn.value('phi') / -math.atan(8.0 ** 2 / (9.81 * 20.0)) - 1.0) < 0.02
    True
    """
    speeds = [float(s) for s in speeds]
    if not speeds:
        raise InputError('no speeds given')
    if radius == 0 or (not math.isinf(radius) and abs(radius) < 1.0):
        raise InputError(f'radius {radius} m: use |R| >= 1 m, or inf for straight running')
    out: list[TrimResult] = []
    first = straight(model, speeds[0])
    if not first.converged:
        first = _continue_speed(model, first, 0.5 * speeds[0], speeds[0], math.inf)
    good = first
    if not math.isinf(radius):
        good = _continue_curvature(model, first, speeds[0], radius)
    for v in speeds:
        res = _continue_speed(model, good, good.speed, v, radius)
        out.append(res)
        if res.converged:
            good = res
        if progress:
            progress(res)
    return out


def _continue_speed(model: 'Model', start: TrimResult, v0: float, v1: float, radius: float,
                    max_halvings: int = 12) -> TrimResult:
    """Walk from the steady state ``start`` at v0 to speed v1 on the same radius."""
    cur, v = start, v0
    step = v1 - v0
    if step == 0:
        return newton(model, v1, radius, cur.x, cur.z, cur.u)
    halvings = 0
    while True:
        target = v + step if abs(v1 - v) > abs(step) else v1
        x = scale_rates(model, cur.x, target / v if v > 0 else 1.0)
        trial = newton(model, target, radius, x, cur.z, cur.u)
        if trial.converged:
            cur, v = trial, target
            if v == v1:
                return cur
            step = step * 1.5
        else:
            step *= 0.5
            halvings += 1
            if halvings > max_halvings:
                # last try straight from the last good point; reported as not converged
                return newton(model, v1, radius, cur.x, cur.z, cur.u)


def _continue_curvature(model: 'Model', start: TrimResult, speed: float, radius: float,
                        steps: int = 8) -> TrimResult:
    """Continuation in yaw rate: curvature from 0 to 1/R at constant speed."""
    cur = start
    k_target = 1.0 / radius
    k, dk = 0.0, k_target / steps
    halvings = 0
    while k != k_target:
        k_next = k + dk if abs(k_target - k) > abs(dk) else k_target
        r_next = math.inf if k_next == 0 else 1.0 / k_next
        x = cur.x.copy()
        x[model.index('r')] = speed * k_next
        trial = newton(model, speed, r_next, x, cur.z, cur.u)
        if trial.converged:
            cur, k = trial, k_next
        else:
            dk *= 0.5
            halvings += 1
            if halvings > 12:
                return trial
    return cur
