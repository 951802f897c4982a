# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Time integration of the vehicle models.

Two integrators, one augmented state ``X = [x, y, psi, spin angles..., x_model..., z...]``
(the pose and the wheel spin angles follow from the body-frame rates; ``z`` are the rigid
contact loads, carried to warm-start their Newton solve):

* fixed-step RK4 as a CasADi function, so that its loop runs inside CasADi (``mapaccum``):
  compiled to C for batch runs and the simulator node, or on the virtual machine. At every
  stage the contact loads take two Newton steps from the carried value (quadratic
  convergence from a warm start; the residual is reported per step).
* an adaptive implicit integrator (:class:`Radau`: scipy Radau with the exact Jacobian)
  for stiff cases: the Whipple bicycle's non-slip dampers (eigenvalues ~ -1e7 1/s) or
  near-rigid tyres; sampled every dt.

Both have ``run_chunk(state, inputs per step, dt, diss) -> (states, residuals)``: the run loop
(:class:`mp3_sim.stepper.Stepper`) applies the same stop rules to either.

RK4 at 1 ms is stable for |lambda dt| < 2.8: realistic tyres (radial modes ~ 100 rad/s,
relaxation ~ V/sigma) are well inside at road speeds (docs/numerics.md).
"""

from typing import TYPE_CHECKING, Any, Protocol

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_ivp

from mp3_sim.codegen import compile_functions

if TYPE_CHECKING:
    from mp3_sim.model import Model

#: A float array (states, inputs, residuals).
FloatArray = NDArray[np.float64]

SPIN_PREFIX = 'chi'
# The loop's C is small (it calls f): -O3 and this CPU's instruction set cost seconds of
# compile and buy ~40 % speed (RK4 real-time factor 40 -> 55 for the full three-wheeler);
# the cache key then includes the CPU (mp3_sim.codegen).
LOOP_FLAGS = ('-O3', '-march=native', '-fPIC', '-shared', '-fno-math-errno')


class Integrator(Protocol):
    """What :class:`mp3_sim.stepper.Stepper` needs of an integration method."""

    chunk: int     #: steps per :meth:`run_chunk`

    def run_chunk(self, augmented: ArrayLike, u_steps: ArrayLike, dt: float,
                  diss: float = 1.0) -> tuple[FloatArray, FloatArray]:
        """Advance ``chunk`` steps: (states (size x chunk), contact residuals (chunk,))."""
        ...


class Layout:
    """Where things sit in the augmented state X of a model."""

    def __init__(self, model: 'Model') -> None:
        """Derive the layout from the model's state names."""
        self.model = model
        w = model.definition.w_names
        self.spin_rates = [n for n in w if n.startswith(SPIN_PREFIX)]
        self.pose_names = ['x', 'y', 'psi'] + [n[:-4] for n in self.spin_rates]
        self.npose = len(self.pose_names)
        self.nx = model.nx
        self.nz = model.nz
        self.size = self.npose + self.nx + self.nz

    def split(self, augmented: Any) -> tuple[Any, Any, Any]:
        """(pose, x_model, z) views of an augmented state vector (NumPy or CasADi)."""
        a, b = self.npose, self.npose + self.nx
        return augmented[:a], augmented[a:b], augmented[b:]

    def pack(self, pose: ArrayLike, x: ArrayLike, z: ArrayLike) -> FloatArray:
        """Augmented state from its parts (numpy)."""
        return np.concatenate([np.asarray(pose, float), np.asarray(x, float),
                               np.asarray(z, float)])

    def names(self) -> list[str]:
        """Names of the augmented state entries."""
        return (self.pose_names + self.model.state_names
                + [f'z.{n}' for n in self.model.definition.z_names])


def _step_functions(model: 'Model') -> tuple[ca.Function, ca.Function, ca.Function]:
    """SX functions of one RK4 stage: f, a Newton step for the loads z, the residual g."""
    symbols = model.definition.symbols()
    args, z, g = symbols.args, symbols.z, symbols.g
    f = ca.Function('f_inner', args, [symbols.f])
    newton = ca.Function('z_newton', args,
                         [z - ca.solve(ca.jacobian(g, z), g)] if model.nz else [z])
    gres = ca.Function('g_res', args, [g])
    return f, newton, gres


def rk4_function(model: 'Model', name: str = 'rk4_step') -> ca.Function:
    """CasADi function ``(X, u, p, dt, diss) -> (X_next, residual)`` of one RK4 step."""
    lay = Layout(model)
    f, newton, gres = _step_functions(model)
    augmented = ca.MX.sym('X', lay.size)
    u = ca.MX.sym('u', model.nu)
    p = ca.MX.sym('p', model.p.size)
    dt = ca.MX.sym('dt')
    diss = ca.MX.sym('diss')
    pose, x, z = lay.split(augmented)
    iu, iv, ir = (model.index(n) for n in ('u', 'v', 'r'))
    ispin = [model.index(n) for n in lay.spin_rates]

    def loads(xs: ca.MX, zs: ca.MX) -> ca.MX:
        for _ in range(2):
            zs = newton(xs, zs, u, p, diss)
        return zs

    def rates(xs: ca.MX, zs: ca.MX, psi: ca.MX) -> tuple[ca.MX, ca.MX]:
        xd = f(xs, zs, u, p, diss)
        c, s = ca.cos(psi), ca.sin(psi)
        pd = ca.vertcat(xs[iu] * c - xs[iv] * s, xs[iu] * s + xs[iv] * c, xs[ir],
                        *[xs[i] for i in ispin])
        return pd, xd

    psi = pose[2]
    z1 = loads(x, z)
    p1, k1 = rates(x, z1, psi)
    x2 = x + dt / 2 * k1
    z2 = loads(x2, z1)
    p2, k2 = rates(x2, z2, psi + dt / 2 * p1[2])
    x3 = x + dt / 2 * k2
    z3 = loads(x3, z2)
    p3, k3 = rates(x3, z3, psi + dt / 2 * p2[2])
    x4 = x + dt * k3
    z4 = loads(x4, z3)
    p4, k4 = rates(x4, z4, psi + dt * p3[2])
    x_next = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    pose_next = pose + dt / 6 * (p1 + 2 * p2 + 2 * p3 + p4)
    z_next = loads(x_next, z4)
    res = gres(x_next, z_next, u, p, diss)
    resn = ca.norm_inf(res) if model.nz else ca.MX(0)
    return ca.Function(name, [augmented, u, p, dt, diss],
                       [ca.vertcat(pose_next, x_next, z_next), resn],
                       ['X', 'u', 'p', 'dt', 'diss'], ['X_next', 'residual'])


def _rk4_functions(model: 'Model', chunk: int,
                   compiled: object) -> tuple[ca.Function, ca.Function]:
    """(step, loop of ``chunk`` steps) of ``model``: CasADi functions, compiled if asked."""
    step = rk4_function(model)
    # mapaccum: X is accumulated, u is mapped (one per step), p, dt, diss broadcast.
    loop = step.mapaccum('rk4_chunk', chunk, [0], [0])
    if compiled:
        lib = compile_functions(f'mp3_sim_{model.name}_{chunk}', [step, loop],
                                flags=LOOP_FLAGS)
        return lib[step.name()], lib[loop.name()]
    return step, loop


class RK4:
    """Fixed-step RK4 with the loop inside CasADi, in chunks of ``chunk`` steps.

    ``compiled``: as :class:`mp3_sim.model.Model` (True: C, cached by structure).
    """

    def __init__(self, model: 'Model', *, chunk: int = 100, compiled: object = False) -> None:
        """Build the step and the chunked loop (``mapaccum``) for ``model``."""
        self.model = model
        self.layout = Layout(model)
        self.chunk = int(chunk)
        # Built once per structure, chunk and compile mode: the functions belong to the
        # definition (as Model.functions), which every Model of the same structure shares; a
        # second run of simulate() neither forms the graph nor hashes it for the cache again.
        cache = model.definition.numeric_functions
        key = ('rk4', self.chunk, bool(compiled))
        if key not in cache:
            cache[key] = _rk4_functions(model, self.chunk, compiled)
        self.step, self.loop = cache[key]

    def run_chunk(self, augmented: ArrayLike, u_steps: ArrayLike, dt: float,
                  diss: float = 1.0) -> tuple[FloatArray, FloatArray]:
        """Advance ``chunk`` steps; return (states after each step (size x chunk), residuals)."""
        u = np.asarray(u_steps, float).reshape(self.chunk, -1)
        if u.shape[1] < self.model.nu:     # (steering torque, drive force) of a lean model
            u = np.hstack([u, np.zeros((self.chunk, self.model.nu - u.shape[1]))])
        u = u.T
        out, res = self.loop(augmented, u, self.model.p, dt, diss)
        return np.array(out), np.array(res).ravel()

    def advance(self, augmented: ArrayLike, u: ArrayLike, dt: float,
                diss: float = 1.0) -> tuple[FloatArray, float]:
        """One step from ``augmented`` state with constant input ``u``."""
        out, res = self.step(augmented, u, self.model.p, dt, diss)
        return np.array(out).ravel(), float(res)


class Radau:
    """Adaptive implicit integration (scipy Radau, exact Jacobian), sampled every ``dt``.

    The same interface as :class:`RK4` (:meth:`run_chunk`), so that
    :class:`mp3_sim.stepper.Stepper` applies one set of stop rules to both. Within a chunk the
    inputs are interpolated linearly between the samples of the steps (RK4 holds each over its
    step): an input held piecewise constant would cut the adaptive steps at every sample
    (1500 steps instead of 4 for 0.1 s of a sine steering torque); a chunk restarts the
    integration, so a jump between chunks costs nothing. The rigid contact loads are solved at
    every evaluation (Newton), so the integrated state is the ODE's and each sample's z and
    residual are those of a converged solve. A failed integration fills the rest of the chunk
    with NaN and says why in :attr:`note`.

    Parameters
    ----------
    model : mp3_sim.model.Model
    chunk : int
        Samples (steps of ``dt``) per :meth:`run_chunk`.
    rtol, atol : float
        Tolerances of scipy's step control.
    """

    def __init__(self, model: 'Model', *, chunk: int = 100, rtol: float = 1e-8,
                 atol: float = 1e-10) -> None:
        """Keep the model and the tolerances (nothing to build: the model's Jacobian is used)."""
        self.model = model
        self.layout = Layout(model)
        self.chunk = int(chunk)
        self.rtol, self.atol = rtol, atol
        self.note = ''
        self._z: FloatArray      # the last contact loads, set by run_chunk
        lay = self.layout
        self._iu, self._iv, self._ir = (model.index(n) for n in ('u', 'v', 'r'))
        self._ispin = [model.index(n) for n in lay.spin_rates]

    def run_chunk(self, augmented: ArrayLike, u_steps: ArrayLike, dt: float,
                  diss: float = 1.0) -> tuple[FloatArray, FloatArray]:
        """Advance ``chunk`` steps of ``dt``; return (states (size x chunk), residuals (chunk,)).

        ``u_steps`` (chunk, nu): the input at the start of each step (N m, N, N m).
        """
        model, lay = self.model, self.layout
        u = np.asarray(u_steps, float).reshape(self.chunk, -1)
        u = np.vstack([model.full_input(row) for row in u])
        pose0, x0, z0 = lay.split(np.asarray(augmented, float))
        self._z = np.asarray(z0, float)
        held = _Interpolated(u, dt)
        t_eval = dt * np.arange(1, self.chunk + 1)
        sol = solve_ivp(lambda t, y: self._rhs(y, held(t), diss), (0.0, t_eval[-1]),
                        np.concatenate([x0, pose0]), method='Radau',
                        jac=lambda t, y: self._jac(y, held(t), diss), rtol=self.rtol,
                        atol=self.atol, t_eval=t_eval)
        self.note = '' if sol.status == 0 else f'Radau: {sol.message}'
        out = np.full((lay.size, self.chunk), np.nan)
        residuals = np.full(self.chunk, np.inf)
        for k in range(sol.y.shape[1]):
            x, pose = sol.y[:model.nx, k], sol.y[model.nx:, k]
            z = self._loads(x, u[k], diss)
            out[:, k] = lay.pack(pose, x, z)
            residuals[k] = (np.max(np.abs(model.g(x, z, u[k], diss=diss))) if model.nz
                            else 0.0)
        return out, residuals

    def _loads(self, x: FloatArray, u: FloatArray, diss: float) -> FloatArray:
        """Contact loads at ``x`` (Newton from the last solve), or an empty vector."""
        if not self.model.nz:
            return np.zeros(0)
        self._z = self.model.solve_z(x, self._z, u, diss=diss)
        return self._z

    def _rhs(self, y: FloatArray, u: FloatArray, diss: float) -> FloatArray:
        """d/dt of y = [x, pose]: the model's x' and the pose rates (ground-frame x, y)."""
        model = self.model
        x, psi = y[:model.nx], y[model.nx + 2]
        xd = model.f(x, self._loads(x, u, diss), u, diss=diss)
        c, s = np.cos(psi), np.sin(psi)
        iu, iv = self._iu, self._iv
        pd = [x[iu] * c - x[iv] * s, x[iu] * s + x[iv] * c, x[self._ir]]
        return np.concatenate([xd, pd, x[self._ispin]])

    def _jac(self, y: FloatArray, u: FloatArray, diss: float) -> FloatArray:
        """Exact Jacobian of :meth:`_rhs` (the model's A with the loads eliminated)."""
        model, n0 = self.model, self.model.nx
        x, psi = y[:n0], y[n0 + 2]
        j = np.zeros((y.size, y.size))
        j[:n0, :n0] = model.linearize(x, self._loads(x, u, diss), u, diss=diss)[0]
        c, s = np.cos(psi), np.sin(psi)
        iu, iv = self._iu, self._iv
        j[n0, iu], j[n0, iv], j[n0, n0 + 2] = c, -s, -x[iu] * s - x[iv] * c
        j[n0 + 1, iu], j[n0 + 1, iv], j[n0 + 1, n0 + 2] = s, c, x[iu] * c - x[iv] * s
        j[n0 + 2, self._ir] = 1.0
        for k, i in enumerate(self._ispin):
            j[n0 + 3 + k, i] = 1.0
        return j


class _Interpolated:
    """u(t) of a chunk: linear between row k at k dt and row k + 1, the last row held."""

    def __init__(self, u: FloatArray, dt: float) -> None:
        self.u, self.dt = u, dt

    def __call__(self, t: float) -> FloatArray:
        s = min(max(t / self.dt, 0.0), len(self.u) - 1.0)
        k = min(int(s), len(self.u) - 2) if len(self.u) > 1 else 0
        if len(self.u) == 1:
            return self.u[0]
        w = s - k
        return (1.0 - w) * self.u[k] + w * self.u[k + 1]
