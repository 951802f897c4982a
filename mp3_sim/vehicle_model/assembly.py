# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The build pipeline: coordinates -> kinematics -> bodies -> forces -> equations."""

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import casadi as ca

from mp3_sim.errors import InputError
from mp3_sim.multibody import System
from mp3_sim.tyre_adapter import load_vehicle_tyres
from mp3_sim.vehicle_model.bodies import PlacedBody, body_pose_expressions, place_bodies
from mp3_sim.vehicle_model.definition import (ARG_NAMES, INPUT_NAMES, LEAN_INPUT, BodyInfo,
                                              ModelDefinition)
from mp3_sim.vehicle_model.equations import (PLANAR_RATES, ReducedState, Substitution,
                                             accelerations, reduced_state)
from mp3_sim.vehicle_model.forces import (TyreForces, add_drag, add_rider_inputs,
                                          add_spring_dampers, add_tyre_forces)
from mp3_sim.vehicle_model.kinematics import (Coordinates, Kinematics, coordinate_set,
                                              vehicle_kinematics)
from mp3_sim.vehicle_model.parameters import ParamReader, Params

if TYPE_CHECKING:
    from mp3_sim.vehicle_params.vehicle import Vehicle

#: Model variants: the paper's 14-DOF ``full`` model (rigid frame, rider fixed), the
#: ``simplified`` one (locked suspensions, rigid thin tyres) and ``compliant`` (``full`` plus
#: the compliance joints the vehicle file declares: frame_twist, rear_twist, rider_lean).
VARIANTS = ('full', 'simplified', 'compliant')


@dataclass
class AssembledSystem:
    """The multibody system of one vehicle and variant, before reduction to x' = f."""

    vehicle: 'Vehicle'     #: the Vehicle it was built from
    variant: str           #: 'full' | 'simplified' (the Whipple bicycle is always simplified)
    tyres: dict[str, Any]  #: 'rear', 'front' -> tyre model ('noslip_gain' for Whipple)
    coords: Coordinates    #: :class:`~.kinematics.Coordinates`
    reader: ParamReader    #: the parameters read, :attr:`params`
    kinematics: Kinematics  #: :class:`~.kinematics.Kinematics` (frames, wheels, springs)
    system: System         #: bodies and forces, :meth:`System.equations`
    bodies: list[PlacedBody]  #: :class:`~.bodies.PlacedBody`, order of the system's bodies
    inputs: ca.SX          #: input symbols [steering torque (N m), drive force (N)]
    strokes: list[tuple[str, ca.SX]]  #: (file section, stroke SX) of each spring-damper
    tyre_forces: TyreForces  #: :class:`~.forces.TyreForces`

    @property
    def params(self) -> Params:
        """The symbolic parameter vector (:class:`~.parameters.Params`)."""
        return self.reader.params

    @property
    def rigid(self) -> bool:
        """Simplified variant: locked suspensions and rigid contacts."""
        return self.variant == 'simplified'


def assemble_system(vehicle: 'Vehicle', variant: str = 'full',
                    tyres: dict[str, Any] | None = None) -> AssembledSystem:
    """Build the multibody system of ``vehicle`` (kinematics, bodies, forces).

    Parameters
    ----------
    vehicle : Vehicle
        A loaded vehicle (:func:`mp3_sim.vehicle_params.load_vehicle`).
    variant : {'full', 'simplified', 'compliant'}
        See :data:`VARIANTS`; ignored for the Whipple bicycle (always simplified).
    tyres : dict, optional
        'rear', 'front' -> tyre models; loaded from the vehicle file when None.

    Returns
    -------
    AssembledSystem
    """
    if variant not in VARIANTS:
        raise InputError(f"model variant {variant!r} is not one of "
                         f"{', '.join(repr(v) for v in VARIANTS)}")
    if vehicle.architecture == 'whipple':
        variant = 'simplified'
    if variant != 'simplified' and vehicle.get('frame', 'suspended') == 'rigid':
        raise InputError("a 'frame: rigid' vehicle has no suspensions: use the simplified "
                         'model', vehicle.path)
    tyres = load_vehicle_tyres(vehicle) if tyres is None else tyres
    rigid = variant == 'simplified'
    noslip = vehicle.architecture == 'whipple'
    reader = ParamReader(vehicle)
    system_gravity = reader.scalar('gravity')
    coords = coordinate_set(vehicle, variant)
    kin = vehicle_kinematics(vehicle, coords, reader, rigid)
    system = System(coords.q, coords.qd, system_gravity)
    bodies = place_bodies(system, kin, coords, reader)
    strokes = add_spring_dampers(system, reader, kin.springs)
    inputs = add_rider_inputs(system, coords, reader, kin.rear_radius)
    add_drag(system, reader, kin)
    tyre_forces = add_tyre_forces(system, reader, bodies, tyres, rigid, noslip)
    return AssembledSystem(vehicle, variant, tyres, coords, reader, kin, system, bodies,
                           inputs, strokes, tyre_forces)


def build_model(vehicle: 'Vehicle', variant: str = 'full',
                tyres: dict[str, Any] | None = None) -> ModelDefinition:
    """Build the symbolic model (:class:`ModelDefinition`) of ``vehicle`` in ``variant``.

    Parameters are as :func:`assemble_system`; the result holds no numbers (they are the
    parameter input ``p``, read by ``definition.param.values(vehicle, tyres)``).

    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> definition = build_model(load_vehicle('scooter_2w'), 'simplified')
    >>> definition.architecture, definition.z_names    # rigid contacts: their normal loads
    ('two_wheeler', ['rear.fz', 'front.fz'])
    >>> definition.f.size1_out(0) == len(definition.state_names)
    True
    """
    return model_definition(assemble_system(vehicle, variant, tyres))


def model_definition(assembled: AssembledSystem) -> ModelDefinition:
    """Reduce an :class:`AssembledSystem` to first-order equations and declare the model."""
    state = reduced_state(assembled)
    sub = Substitution(assembled, state)
    mass, bias = assembled.system.equations()
    acc, reactions, mass_s = accelerations(assembled, state, sub, mass, bias)
    index = {name: i for i, name in enumerate(assembled.coords.full)}
    xdot = ca.vertcat(*[state.qd_full[index[name]] for name in state.q_names],
                      *[acc[index[name]] for name in state.rate_coords],
                      sub(assembled.tyre_forces.slip_rates))
    # algebraic residual: the rear constraint R2 - r2 = 0 has q-gradient -1 on r2, so the
    # multiplier is the load; the tyres must use the loads the contacts carry
    residual = reactions - sub.z if sub.z.numel() else ca.SX(0, 1)
    outputs = _outputs(assembled, state, sub, mass, mass_s, reactions)
    args = [state.x, sub.z, assembled.inputs, assembled.params.vector(),
            assembled.system.dissipation]
    return _declare(assembled, state, args, xdot, residual, outputs)


def _outputs(assembled: AssembledSystem, state: ReducedState, sub: Substitution, mass: ca.SX,
             mass_s: ca.SX, reactions: ca.SX) -> dict[str, ca.SX]:
    """Named diagnostics: tyre forces, energies, penetrations, strokes, full coordinates."""
    coords = assembled.coords
    outputs = {name: sub(value) for name, value in assembled.tyre_forces.outputs.items()}
    # energies (for the conservation check): kinetic, gravity (springs: numeric, in Model)
    outputs['kinetic_energy'] = sub(0.5 * ca.dot(coords.qd, mass @ coords.qd))
    outputs['mass_matrix'] = mass_s      # B(q) of eq. 4, full coordinates (column-major)
    outputs['gravity_energy'] = sub(assembled.system.potential)
    for i, pen in enumerate(assembled.tyre_forces.penetrations):
        outputs[f'penetration{i}'] = sub(pen)
    for i, (key, stroke) in enumerate(assembled.strokes):
        outputs[f'stroke{i}.{key}'] = sub(stroke)
    outputs['q_full'] = state.q_full
    outputs['qd_full'] = state.qd_full
    if reactions.numel():
        outputs['contact_loads'] = reactions
    return outputs


def _declare(assembled: AssembledSystem, state: ReducedState, args: list[ca.SX], xdot: ca.SX,
             residual: ca.SX, outputs: dict[str, ca.SX]) -> ModelDefinition:
    """Fill the :class:`ModelDefinition` of the reduced equations."""
    coords = assembled.coords
    labels = [wheel.label for wheel in assembled.kinematics.wheels]
    slipping = assembled.tyre_forces.slip_states.numel() > 0
    n_z = assembled.tyre_forces.loads.numel()
    w_names = [PLANAR_RATES.get(name, f'{name}_dot') for name in state.rate_coords]
    s_names = ([f'{label}.{k}' for label in labels for k in ('slip_x', 'slip_y')]
               if slipping else [])
    stacked = ca.vertcat(*[ca.vec(v) for v in outputs.values()])
    return ModelDefinition(
        vehicle_name=assembled.vehicle.name, architecture=assembled.vehicle.architecture,
        variant=assembled.variant, coords_full=list(coords.full),
        coords_independent=list(coords.independent), coords_dependent=list(coords.dependent),
        q_names=state.q_names, w_names=w_names, rate_coords=state.rate_coords,
        s_names=s_names, state_names=state.q_names + w_names + s_names,
        z_names=[f'{label}.fz' for label in labels] if n_z else [],
        input_names=list(INPUT_NAMES) + ([LEAN_INPUT] if assembled.inputs.numel() > 2 else []),
        param=assembled.params, tyre_labels=labels,
        f=ca.Function('f', args, [xdot], ARG_NAMES, ['xdot']),
        g=ca.Function('g', args, [residual], ARG_NAMES, ['res']),
        outputs=ca.Function('outputs', args, [stacked]),
        output_names=list(outputs), output_sizes=[ca.vec(v).numel() for v in outputs.values()],
        spring_keys=[key for key, _ in assembled.strokes],
        bodies=[BodyInfo(item.body.name, item.frame,
                         item.wheel.label if item.wheel else None,
                         item.wheel.tyre if item.wheel else None) for item in assembled.bodies],
        body_poses=_pose_function(assembled), body_properties=_property_function(assembled))


def _pose_function(assembled: AssembledSystem) -> ca.Function:
    """(q_full, p) -> ground positions (3, nb) and rotations (3, 3 nb) of the bodies."""
    positions, rotations = body_pose_expressions(assembled.bodies, assembled.coords)
    return ca.Function('body_poses', [assembled.coords.q, assembled.params.vector()],
                       [positions, rotations], ['q_full', 'p'], ['positions', 'rotations'])


def _property_function(assembled: AssembledSystem) -> ca.Function:
    """Map p to masses (nb,), inertia tensors (3, 3 nb; body axes, kg m^2), wheel radii (nb,)."""
    masses = ca.vertcat(*[item.body.mass for item in assembled.bodies])
    inertias = ca.horzcat(*[item.body.inertia for item in assembled.bodies])
    radii = ca.vertcat(*[item.wheel.radius if item.wheel else 0 for item in assembled.bodies])
    return ca.Function('body_properties', [assembled.params.vector()],
                       [masses, inertias, radii],
                       ['p'], ['masses', 'inertias', 'radii'])
