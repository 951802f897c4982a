# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The model contract: :class:`ModelDefinition`, what a built model declares to its users."""

from dataclasses import dataclass, field
from typing import Any, NamedTuple

import casadi as ca

from mp3_sim.vehicle_model.parameters import Params

#: Names of the inputs u (N m, N); a model with a rider lean joint adds LEAN_INPUT (N m).
INPUT_NAMES = ('steering_torque', 'drive_force')
LEAN_INPUT = 'rider_lean_torque'
#: Names of the arguments of every model function.
ARG_NAMES = ['x', 'z', 'u', 'p', 'diss']


class ModelSymbols(NamedTuple):
    """One set of fresh SX arguments of a definition and f, g evaluated on them."""

    x: ca.SX       #: state (nx,)
    z: ca.SX       #: algebraic normal loads (nz,), N
    u: ca.SX       #: inputs (2,): steering torque (N m), drive force (N)
    p: ca.SX       #: parameters (np,)
    diss: ca.SX    #: dissipation switch (1 normally, 0 for energy checks)
    f: ca.SX       #: x' (nx,)
    g: ca.SX       #: algebraic residual (nz,), N

    @property
    def args(self) -> list[ca.SX]:
        """The argument list ``[x, z, u, p, diss]``."""
        return [self.x, self.z, self.u, self.p, self.diss]


class BodyInfo(NamedTuple):
    """A body of the model for drawing: name, frame, and wheel data (None otherwise)."""

    name: str            #: e.g. 'main_body', 'rider', 'wheel_left'
    frame: str           #: frame of the kinematic chain it rides on
    wheel: str | None = None    #: wheel label ('rear', 'front', 'left', 'right') for a wheel
    tyre: str | None = None     #: 'rear' or 'front' (which tyre model) for a wheel


@dataclass
class ModelDefinition:
    """The symbolic model of one vehicle architecture and variant (no numbers inside).

    Every function takes ``(x, z, u, p, diss)``: state (nx,), rigid-contact normal loads
    (nz,; empty for compliant tyres), inputs (2,), parameters (np,) and the dissipation
    switch (1 normally, 0 turns dampers, drag and tyre slip off for energy checks).
    """

    vehicle_name: str           #: vehicle the structure was built from
    architecture: str           #: 'three_wheeler' | 'two_wheeler' | 'whipple'
    variant: str                #: 'full' | 'simplified'
    coords_full: list[str]      #: coordinates of the multibody system (free and dependent)
    coords_independent: list[str]  #: free coordinates (``coords_full`` minus dependent)
    coords_dependent: list[str]  #: solved from the rigid contacts (simplified), else []
    q_names: list[str]          #: position states: independent minus ignorable coordinates
    w_names: list[str]          #: rate states: 'u', 'v', 'r' then '<coordinate>_dot'
    rate_coords: list[str]      #: coordinate of each rate state
    s_names: list[str]          #: tyre slip states '<wheel>.slip_x', '<wheel>.slip_y' (m)
    state_names: list[str]      #: q_names + w_names + s_names (order of x)
    z_names: list[str]          #: algebraic loads '<wheel>.fz' (N)
    input_names: list[str]      #: 'steering_torque' (N m), 'drive_force' (N)
    param: Params               #: :class:`~.parameters.Params` (names and getters of p)
    tyre_labels: list[str]      #: wheel labels, rear first
    f: ca.Function              #: (x, z, u, p, diss) -> x'
    g: ca.Function              #: (x, z, u, p, diss) -> contact reaction - load used (nz,)
    outputs: ca.Function        #: (x, z, u, p, diss) -> stacked diagnostics (below)
    output_names: list[str]     #: names of the stacked outputs (tyre forces, energies...)
    output_sizes: list[int]     #: their sizes (a matrix is column-major)
    spring_keys: list[str]      #: vehicle-file section of each 'stroke<i>.<key>' output
    bodies: list[BodyInfo]      #: :class:`BodyInfo` of every body, order of the poses
    body_poses: ca.Function     #: (q_full (n,), p) -> (positions (3, nb), rotations (3, 3nb))
    body_properties: ca.Function  #: p -> (masses (nb,), inertias (3, 3nb), wheel radii (nb,))
    #: filled by mp3_sim.model
    numeric_functions: dict[object, Any] = field(default_factory=dict)

    @property
    def n_z(self) -> int:
        """Number of algebraic variables (rigid contacts)."""
        return len(self.z_names)

    def symbols(self) -> ModelSymbols:
        """Return fresh :class:`ModelSymbols` with f and g evaluated on them.

        The one place the numeric layers (:mod:`mp3_sim.model`, :mod:`mp3_sim.integrators`)
        get the symbols of the model's arguments.
        """
        x = ca.SX.sym('x', len(self.state_names))
        z = ca.SX.sym('z', self.n_z)
        u = ca.SX.sym('u', len(self.input_names))
        p = ca.SX.sym('p', len(self.param.names))
        diss = ca.SX.sym('diss')
        return ModelSymbols(x, z, u, p, diss, self.f(x, z, u, p, diss),
                            self.g(x, z, u, p, diss))
