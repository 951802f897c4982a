# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Numeric face of a vehicle model: state equations, exact Jacobians, compiled and cached.

A :class:`Model` wraps the symbolic :class:`~mp3_sim.vehicle_model.ModelDefinition` of one
architecture and variant with one parameter set. The model is a semi-explicit DAE

    x' = f(x, z, u, p),   0 = g(x, z, u, p)

with z the normal loads of rigid contacts (empty for compliant tyres, where it is an ODE).
State x = [q (non-ignorable coordinates), w (rates; u, v, r for the rear contact in the
body frame), s (tyre slip states)]; inputs u = [steering torque (N m), drive force (N)].

Functions are compiled to C once per structure and cached (docs/numerics.md); the parameters are
an input vector, so overrides never recompile.
"""

import threading
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any, Literal, NamedTuple, cast

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial.transform import Rotation

from mp3_sim.buffered import BufferedFunction
from mp3_sim.codegen import compile_functions, compiler
from mp3_sim.errors import InputError
from mp3_sim.spring import spring_energy
from mp3_sim.state_space import Linearization
from mp3_sim.tyre_adapter import load_vehicle_tyres
from mp3_sim.vehicle_model import (CONTACT_EPS, IGNORABLE, VARIANTS, ModelDefinition,
                                   build_model, structure_key)

if TYPE_CHECKING:
    from mp3_sim.vehicle_params.vehicle import Vehicle

__all__ = ['BodyData', 'Model', 'VARIANTS']

#: A float array (states, inputs, loads, matrices).
FloatArray = NDArray[np.float64]
#: How a model evaluates: compiled C (True), the CasADi virtual machine (False), or C when a
#: compiler exists ('auto').
Compiled = bool | Literal['auto']
#: Ground pose of one body: position (3,) m and quaternion (4,) x, y, z, w.
Pose = tuple[FloatArray, FloatArray]

_DEFINITIONS: dict[str, ModelDefinition] = {}     # structure_key -> definition


_DEFINITIONS_LOCK = threading.Lock()


def _definition(vehicle: 'Vehicle', variant: str, tyres: dict[str, Any]) -> ModelDefinition:
    """Return the symbolic definition of the structure; built only for a new structure.

    The key (:func:`mp3_sim.vehicle_model.structure_key`) is computed from the vehicle's layout
    and tyre kinds without building, so a new parameter set of a known structure costs no
    symbolic work and no compile: its numbers go into p (:meth:`Params.values`).
    """
    key = structure_key(vehicle, variant, tyres)
    definition = _DEFINITIONS.get(key)
    if definition is None:
        definition = build_model(vehicle, variant, tyres)
        with _DEFINITIONS_LOCK:
            definition = _DEFINITIONS.setdefault(key, definition)
    return definition


class BodyData(NamedTuple):
    """A body of a model with numbers: what a 3D view or a URDF needs besides its pose."""

    name: str             #: body name (keys of :meth:`Model.body_poses`)
    mass: float           #: kg
    inertia: FloatArray   #: (3, 3) about the mass centre, body axes, kg m^2
    wheel: str | None     #: wheel label ('rear', 'front', 'left', 'right'), None otherwise
    radius: float         #: unloaded wheel radius (m), 0 for other bodies
    width: float          #: tyre width (m; 0 for thin non-slip wheels and other bodies)


class Model:
    """A vehicle model with numbers: evaluate, linearize and integrate.

    ``compiled``: True compiles to C (cached), False uses the CasADi virtual machine (same
    numbers, slower; no compiler needed), 'auto' compiles when a compiler exists.
    """

    def __init__(self, vehicle: 'Vehicle', variant: str = 'full', *, compiled: Compiled = 'auto',
                 tyres: dict[str, Any] | None = None) -> None:
        """Build the model of a loaded ``vehicle`` in ``variant`` ('full' | 'simplified')."""
        self.vehicle = vehicle
        self.tyres = tyres or load_vehicle_tyres(vehicle)
        self.definition = _definition(vehicle, variant, self.tyres)
        definition = self.definition
        self.variant = definition.variant
        self.architecture = definition.architecture
        self.p = definition.param.values(vehicle, self.tyres)
        if not np.all(np.isfinite(self.p)):
            bad = [n for n, v in zip(definition.param.names, self.p) if not np.isfinite(v)]
            raise InputError(f'parameter {bad[0]} is not finite', vehicle.path)
        self.state_names = list(definition.state_names)
        self.nq = len(definition.q_names)
        self.nw = len(definition.w_names)
        self.ns = len(definition.s_names)
        self.nx = len(self.state_names)
        self.nz = definition.n_z
        self.input_names = list(definition.input_names)
        self.nu = len(self.input_names)
        self._want_compiled = compiled
        self._fun: dict[str, Any] | None = None
        self._buffers = threading.local()     # per thread: name -> BufferedFunction
        self._total_weight: float | None = None

    def __repr__(self) -> str:
        """Vehicle, variant, sizes and how it evaluates.

        Examples
        --------
        >>> from mp3_sim.vehicle_params import load_vehicle
        >>> Model(load_vehicle('mp3'), 'full', compiled=False)
        Model('mp3', 'full': 14 coordinates, 28 states, 0 loads, 2 inputs, virtual machine)
        """
        how: dict[Compiled, str] = {True: 'compiled', False: 'virtual machine',
                                    'auto': 'compiled if possible'}
        return (f'Model({self.vehicle.name!r}, {self.variant!r}: '
                f'{len(self.definition.coords_full)} coordinates, {self.nx} states, {self.nz} '
                f'loads, {self.nu} inputs, {how.get(self._want_compiled, self._want_compiled)})')

    # ---- compiled functions --------------------------------------------------------
    @property
    def defn(self) -> ModelDefinition:
        """The :class:`~mp3_sim.vehicle_model.ModelDefinition` (old name of ``definition``)."""
        return self.definition

    @property
    def name(self) -> str:
        """Short structure name, e.g. ``three_wheeler_full``."""
        return f'{self.architecture}_{self.variant}'

    def functions(self) -> dict[str, Any]:
        """Return the numeric functions (compiled on first use, then cached).

        They belong to the definition, which every Model of the same structure shares, so a
        parameter override or a second Model never forms the Jacobians again.
        """
        if self._fun is None:
            use_c = self._want_compiled is True or (self._want_compiled == 'auto'
                                                    and compiler() is not None)
            cache = self.definition.numeric_functions
            if use_c not in cache:
                cache[use_c] = self._make_functions(use_c)
            self._fun = cache[use_c]
        return self._fun

    def _make_functions(self, use_c: bool) -> dict[str, Any]:
        symbols = self.definition.symbols()
        x, z, u, f, g = symbols.x, symbols.z, symbols.u, symbols.f, symbols.g
        args = symbols.args
        fun = [
            ca.Function('f', args, [f]),
            ca.Function('g', args, [g]),
            ca.Function('lin', args, [ca.jacobian(f, x), ca.jacobian(f, z),
                                      ca.jacobian(g, x), ca.jacobian(g, z),
                                      ca.jacobian(f, u), ca.jacobian(g, u)]),
            ca.Function('outputs', args, [self.definition.outputs(*args)]),
            # g_z alone, for the Newton solve of the contact loads (called per evaluation)
            ca.Function('g_z', args, [ca.jacobian(g, z)]),
        ]
        return compile_functions(f'mp3_{self.name}', fun) if use_c else \
            {fn.name(): fn for fn in fun}

    def _call(self, name: str, x: ArrayLike, z: ArrayLike, u: ArrayLike,
              diss: float) -> list[FloatArray]:
        """Numeric function ``name`` at (x, z, u, p, diss): list of dense arrays.

        Through the function's buffers (:mod:`mp3_sim.buffered`, one set per thread); an
        argument of another size goes to the ordinary call, which reports it as CasADi does.
        """
        u = self.full_input(u)
        table = self._buffers.__dict__.setdefault('functions', {})
        fn = table.get(name)
        if fn is None:
            fn = table[name] = BufferedFunction(self.functions()[name])
        out = fn.evaluate(x, z, u, self.p, diss)
        if out is not None:
            return out
        res = self.functions()[name](x, z, u, self.p, diss)
        return [np.array(r) for r in (res if isinstance(res, (tuple, list)) else [res])]

    # ---- evaluation --------------------------------------------------------------------
    def full_input(self, u: ArrayLike) -> FloatArray:
        """Return ``u`` (N m, N, ...) padded with zeros to :attr:`nu` inputs.

        ``(steering_torque, drive_force)`` stays a valid input of a model that also has a
        rider lean torque (:attr:`input_names`): the missing inputs are 0.
        """
        u = np.asarray(u, float).ravel()
        if u.size > self.nu:
            raise InputError(f'{u.size} inputs given, the model has {self.nu} '
                             f'({", ".join(self.input_names)})')
        return np.concatenate([u, np.zeros(self.nu - u.size)]) if u.size < self.nu else u

    def f(self, x: ArrayLike, z: ArrayLike | None = None, u: ArrayLike = (0.0, 0.0), *,
          diss: float = 1.0) -> FloatArray:
        """Return the state derivative x'.

        Parameters
        ----------
        x : array_like (nx,)
            State, order :attr:`state_names` (m, rad, m/s, rad/s; slip states m).
        z : array_like (nz,), optional
            Rigid-contact normal loads (N); solved by :meth:`solve_z` when None.
        u : array_like (2,)
            Steering torque (N m), drive force at the rear contact (N).
        diss : float
            Dissipation switch: 1, or 0 for energy checks (dampers, drag, tyre slip off).

        Returns
        -------
        numpy.ndarray (nx,)
        """
        z = self._z(x, z, u, diss)
        return self._call('f', x, z, u, diss)[0].ravel()

    def g(self, x: ArrayLike, z: ArrayLike, u: ArrayLike = (0.0, 0.0), *,
          diss: float = 1.0) -> FloatArray:
        """Algebraic residual (N): contact reaction minus the load used by the tyres."""
        return self._call('g', x, z, u, diss)[0].ravel()

    def solve_z(self, x: ArrayLike, z0: ArrayLike | None = None, u: ArrayLike = (0.0, 0.0), *,
                diss: float = 1.0, tol: float = 1e-9, max_iter: int = 20) -> FloatArray:
        """Solve the normal loads of the rigid contacts consistent with state ``x`` (Newton)."""
        if self.nz == 0:
            return np.zeros(0)
        z = np.full(self.nz, self.total_weight() / self.nz) if z0 is None else np.array(z0)
        for _ in range(max_iter):
            r = self.g(x, z, u, diss=diss)
            gz = self._call('g_z', x, z, u, diss)[0]
            dz = np.linalg.solve(gz, -r)
            z = z + dz
            if np.max(np.abs(dz)) < tol * max(1.0, np.max(np.abs(z))):
                return z
        return z

    def _z(self, x: ArrayLike, z: ArrayLike | None, u: ArrayLike, diss: float) -> FloatArray:
        if self.nz == 0:
            return np.zeros(0)
        return self.solve_z(x, z, u, diss=diss) if z is None else np.asarray(z, float)

    def linearize(self, x: ArrayLike, z: ArrayLike | None = None, u: ArrayLike = (0.0, 0.0), *,
                  diss: float = 1.0) -> Linearization:
        """Return the exact state matrix A and input matrix B at (x, z, u), with their names.

        Rigid contacts: the algebraic loads are eliminated by the implicit-function theorem,
        A = f_x - f_z g_z^-1 g_x, so A is the Jacobian of the underlying ODE.

        Parameters
        ----------
        x, z, u, diss
            As :meth:`f`.

        Returns
        -------
        mp3_sim.state_space.Linearization
            ``A`` (nx, nx): d x' / d x (1/s and the units of the state ratios); ``B`` (nx, nu):
            d x' / d u; the state and input names and the operating point. It unpacks as the
            pair: ``A, B = model.linearize(x)``.

        Examples
        --------
        >>> from mp3_sim.trim import straight
        >>> from mp3_sim.vehicle_params import load_vehicle
        >>> model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
        >>> trim = straight(model, 10.0)
        >>> lin = model.linearize(trim.x, trim.z, trim.u)
        >>> A, B = lin
        >>> A.shape == (model.nx, model.nx) and lin.input_names == model.input_names
        True
        """
        z = self._z(x, z, u, diss)
        return self.linearization(self.eliminate_loads(self.jacobians(x, z, u, diss=diss)), x,
                                  z, u, diss=diss)

    def linearization(self, pair: Sequence[ArrayLike], x: ArrayLike, z: ArrayLike | None = None,
                      u: ArrayLike = (0.0, 0.0), *, diss: float = 1.0) -> Linearization:
        """Return an (A, B) pair at (x, z, u) as a :class:`~mp3_sim.state_space.Linearization`."""
        return Linearization(pair[0], pair[1], self.state_names, self.input_names, x, z,
                             self.full_input(u), diss)

    def eliminate_loads(self, jacobians: Sequence[FloatArray]) -> tuple[FloatArray, FloatArray]:
        """State and input matrices (A, B) from the DAE Jacobians of :meth:`jacobians`.

        A = f_x - f_z g_z^-1 g_x and B = f_u - f_z g_z^-1 g_u (implicit-function theorem);
        for a model without rigid contacts, f_x and f_u themselves.
        """
        fx, fz, gx, gz, fu, gu = jacobians
        if self.nz:
            k = np.linalg.solve(gz, np.hstack([gx, gu]))
            fx = fx - fz @ k[:, :self.nx]
            fu = fu - fz @ k[:, self.nx:]
        return fx, fu

    def jacobians(self, x: ArrayLike, z: ArrayLike, u: ArrayLike = (0.0, 0.0), *,
                  diss: float = 1.0) -> tuple[FloatArray, ...]:
        """Partial derivatives of the DAE at (x, z, u), before eliminating the loads.

        Returns
        -------
        tuple of numpy.ndarray
            f_x (nx, nx), f_z (nx, nz), g_x (nz, nx), g_z (nz, nz), f_u (nx, nu), g_u (nz, nu).
        """
        return tuple(self._call('lin', x, z, u, diss))

    def outputs(self, x: ArrayLike, z: ArrayLike | None = None, u: ArrayLike = (0.0, 0.0), *,
                diss: float = 1.0) -> dict[str, Any]:
        """Named diagnostics (tyre forces, energies, penetrations...) as a dict.

        A size-1 output is a NumPy float, any other a (size,) array (a matrix column-major).
        """
        zz = self._z(x, z, u, diss)
        vals = self._call('outputs', x, zz, u, diss)[0].ravel()
        out: dict[str, Any] = {}
        i = 0
        for name, size in zip(self.definition.output_names, self.definition.output_sizes):
            out[name] = vals[i] if size == 1 else vals[i:i + size]
            i += size
        return out

    def energy(self, x: ArrayLike, z: ArrayLike | None = None,
               u: ArrayLike = (0.0, 0.0)) -> float:
        """Total mechanical energy (J): kinetic + gravity + suspension springs + radial tyres.

        The spring energies integrate the same tabulated curves the model uses
        (:func:`mp3_sim.spring.spring_energy`); a radial tyre stores the integral of its
        smoothed force law from zero penetration. Constant for the full models with
        dissipation switched off (``diss=0``): the conservation check of the equations.
        """
        out = self.outputs(x, z, u)
        e = float(out['kinetic_energy'] + out['gravity_energy'])
        for name, val in out.items():
            if name.startswith('stroke'):
                e += self._spring_energy(name.split('.', 1)[1], float(val))
        if self.variant != 'simplified':    # compliant radial tyres
            for i, lab in enumerate(self.definition.tyre_labels):
                which = 'rear' if lab == 'rear' else 'front'
                k = float(self.tyres[which].radial_stiffness)
                pen = float(out[f'penetration{i}'])
                e += _smooth_spring_energy(k, pen, CONTACT_EPS)
        return e

    def _spring_energy(self, key: str, stroke: float) -> float:
        """Energy (J) in spring-damper ``key`` at ``stroke``: its table, or linear stiffness."""
        if self.vehicle.has(f'{key}.spring'):
            table = self.vehicle.get(f'{key}.spring')
            return spring_energy(stroke, table['stroke'], table['force'])
        return 0.5 * float(self.vehicle.get(f'{key}.stiffness')) * stroke ** 2

    # ---- bodies ----------------------------------------------------------------------
    def body_poses(self, x: ArrayLike, z: ArrayLike | None = None, *,
                   pose: Mapping[str, float] | ArrayLike | None = None,
                   u: ArrayLike = (0.0, 0.0), q_full: ArrayLike | None = None
                   ) -> dict[str, Pose]:
        """Ground pose of every body, from the same kinematics the equations use.

        Parameters
        ----------
        x : array_like (nx,)
            Model state.
        z : array_like (nz,), optional
            Rigid-contact loads (solved when None; they do not move the bodies).
        pose : mapping or array_like, optional
            The ignorable coordinates the state leaves out: a mapping ``name -> value`` of
            ``x``, ``y`` (m), ``psi`` and the spin angles ``chi*`` (rad), or the pose part of
            an augmented state (:class:`mp3_sim.integrators.Layout`, order
            ``Layout.pose_names``). Missing ones are 0 (rear contact at the origin, heading x).
        u : array_like (2,), optional
            Inputs (they do not move the bodies).
        q_full : array_like, optional
            ``outputs(x, z, u)['q_full']`` when the caller has it already (saves evaluating
            the outputs again: the simulator publishes both at 100 Hz).

        Returns
        -------
        dict
            body name -> (position (3,) of its mass centre (the wheel centre for a wheel), m,
            ground axes ISO 8855 z up; orientation quaternion (4,) x, y, z, w of the rotation
            body -> ground, the wheel's spin included).
        """
        definition = self.definition
        if q_full is None:
            q_full = self.outputs(x, z, u)['q_full']
        q = np.array(q_full, float).ravel()
        for name, value in self._pose_values(pose).items():
            q[definition.coords_full.index(name)] = value
        positions, rotations = (np.array(a) for a in
                                definition.body_poses(q, self.p))
        quats = Rotation.from_matrix(
            [rotations[:, 3 * i:3 * i + 3] for i in range(len(definition.bodies))]).as_quat()
        return {body.name: (positions[:, i].copy(), quats[i])
                for i, body in enumerate(definition.bodies)}

    def _pose_values(self, pose: Mapping[str, float] | ArrayLike | None) -> Mapping[str, float]:
        if pose is None:
            return {}
        if hasattr(pose, 'items'):
            values = cast(Mapping[str, float], pose)
        else:
            names = ['x', 'y', 'psi'] + [n[:-4] for n in self.definition.w_names
                                         if n.startswith('chi')]
            values = dict(zip(names, np.asarray(pose, float)))
        bad = [n for n in values if n not in IGNORABLE or n not in self.definition.coords_full]
        if bad:
            raise InputError(f'pose coordinate {bad[0]!r} is not an ignorable coordinate of '
                             f'{self.name}')
        return values

    def bodies(self) -> list[BodyData]:
        """Every body with its mass, inertia and wheel geometry (list of :class:`BodyData`)."""
        masses, inertias, radii = (np.array(a) for a in
                                   self.definition.body_properties(self.p))
        out = []
        for i, body in enumerate(self.definition.bodies):
            width = (float(getattr(self.tyres[body.tyre], 'width', 0.0)) if body.tyre
                     else 0.0)
            out.append(BodyData(body.name, float(masses.ravel()[i]),
                                inertias[:, 3 * i:3 * i + 3].copy(), body.wheel,
                                float(radii.ravel()[i]), width))
        return out

    # ---- helpers ---------------------------------------------------------------------
    def index(self, name: str) -> int:
        """Index of a state by name (e.g. 'phi', 'u', 'delta_dot')."""
        try:
            return self.state_names.index(name)
        except ValueError:
            raise InputError(f'no state {name!r} in {self.name}; states: '
                             f'{", ".join(self.state_names)}') from None

    def total_weight(self) -> float:
        """Total weight (N) of the vehicle, from the model's own mass data.

        Computed once: like :attr:`p`, it is fixed when the model is built (the trim
        residual scales the contact equations by it at every evaluation).
        """
        if self._total_weight is None:
            self._total_weight = float(self.vehicle.total_mass() * self.vehicle.get('gravity'))
        return self._total_weight

    def wheel_radius(self, which: str) -> float:
        """Unloaded radius (m) of the 'rear' or 'front' wheel, as the model uses it.

        The vehicle file's radius wins over the tyre file's: the radius of the model's wheel
        bodies (:meth:`bodies`), read by the same parameter the geometry uses.
        """
        radii = np.array(self.definition.body_properties(self.p)[2]).ravel()
        for i, body in enumerate(self.definition.bodies):
            if body.tyre == which:
                return float(radii[i])
        raise InputError(f"no {which!r} wheel in {self.name} (use 'rear' or 'front')")

    def straight_state(self, speed: float) -> FloatArray:
        """Upright straight running at ``speed`` (m/s) with rolling wheels (a first guess)."""
        x = np.zeros(self.nx)
        x[self.index('u')] = speed
        for name in self.definition.w_names:
            if name.startswith('chi2'):
                x[self.index(name)] = speed / self.wheel_radius('rear')
            elif name.startswith('chi1'):
                x[self.index(name)] = speed / self.wheel_radius('front')
        if 'r2' in self.state_names:
            x[self.index('r2')] = self.wheel_radius('rear')
        return x


def _smooth_spring_energy(k: float, pen: float, eps: float) -> float:
    """Integral from 0 to ``pen`` of 0.5 (k s + sqrt((k s)^2 + eps^2)) ds (J)."""
    a = k * pen
    return 0.5 * (0.5 * k * pen ** 2
                  + (0.5 * a * np.sqrt(a * a + eps * eps)
                     + 0.5 * eps * eps * np.arcsinh(a / eps)) / k)
