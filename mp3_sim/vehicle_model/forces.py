# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Step 3 of the build: the forces, each added through :class:`~mp3_sim.multibody.System`.

Suspension spring-dampers act along their strokes, the rider's steering torque and the drive
force on their coordinates, drag at the centre of pressure, and the tyres at their contact
points (:func:`mp3_sim.tyre.toroidal_contact`, the one contact geometry of the project).
"""

from dataclasses import dataclass, field
from typing import Any

import casadi as ca

from mp3_sim.multibody import System
from mp3_sim.spring import hermite_force
from mp3_sim.symbolic import ops_for
from mp3_sim.tyre.base import TyreModel
from mp3_sim.tyre.contact import toroidal_contact
from mp3_sim.vehicle_model.bodies import PlacedBody
from mp3_sim.vehicle_model.kinematics import (EX, EY, EZ, Coordinates, Kinematics,
                                              SpringDamperSpec, WheelSpec)
from mp3_sim.vehicle_model.parameters import ParamReader

#: Width (N) over which a radial tyre force is rounded off at lift-off (smooth max(F, 0)).
CONTACT_EPS = 0.1
#: Rounding of |u| in the drag law (m/s)^2: keeps the drag force differentiable at rest.
DRAG_EPS = 1e-4


def smooth_pos(x: ca.SX, eps: float) -> ca.SX:
    """max(x, 0) rounded over ``eps`` (for contact forces that may not pull)."""
    return 0.5 * (x + ca.sqrt(x * x + eps * eps))


def add_spring_dampers(system: System, reader: ParamReader,
                       springs: list[SpringDamperSpec]) -> list[tuple[str, ca.SX]]:
    """Add each :class:`~.kinematics.SpringDamperSpec`: spring + linear damper on its stroke.

    The spring is the tabulated curve ``<key>.spring`` (Hermite, :mod:`mp3_sim.spring`) when
    the file has one, else linear ``<key>.stiffness`` (N/m or N m/rad); the damper is
    ``<key>.damping``. Returns ``[(key, stroke)]`` in order (the ``stroke<i>.<key>`` outputs).
    """
    strokes = []
    for spec in springs:
        if reader.has(f'{spec.key}.spring'):
            table = reader.spring_table(f'{spec.key}.spring')
            spring = hermite_force(spec.stroke, table.stroke, table.force, table.slope)
        else:
            spring = reader.scalar(f'{spec.key}.stiffness') * spec.stroke
        damping = reader.scalar(f'{spec.key}.damping')
        rate = ca.jtimes(spec.stroke, system.q, system.qd)
        system.add_stroke_force(spec.stroke, spring=spring, damper=damping * rate,
                                tag=f'spring.{spec.key}')
        strokes.append((spec.key, spec.stroke))
    return strokes


def add_rider_inputs(system: System, coords: Coordinates, reader: ParamReader,
                     rear_radius: ca.SX) -> ca.SX:
    """Steering torque (N m) on delta with the steering damper, drive force (N) at the rear.

    With a rider lean joint, the rider's lean torque (N m, between the upper body and the
    main body, + = upper body leaning right) acts on ``rider_lean``.

    Returns the input symbols ``[steering_torque, drive_force(, rider_lean_torque)]``.
    """
    steering_torque = ca.SX.sym('steering_torque')
    drive_force = ca.SX.sym('drive_force')
    steer = coords.full.index('delta')
    system.add_coordinate_force(steer, steering_torque, 'input')
    damping = reader.scalar('steering.damping', default=0.0)
    system.add_coordinate_force(steer, -damping * coords.qd[steer], 'dissipative',
                                tag='steering_damping')
    system.add_coordinate_force(coords.full.index('chi2'), drive_force * rear_radius, 'input')
    if 'rider_lean' not in coords.full:
        return ca.vertcat(steering_torque, drive_force)
    lean_torque = ca.SX.sym('rider_lean_torque')
    system.add_coordinate_force(coords.full.index('rider_lean'), lean_torque, 'input')
    return ca.vertcat(steering_torque, drive_force, lean_torque)


def add_drag(system: System, reader: ParamReader, kin: Kinematics) -> None:
    """Aerodynamic drag along the heading at the centre of pressure (section ``aero``)."""
    if not reader.has('aero'):
        return
    rho = reader.scalar('aero.rho')
    cd_area = reader.scalar('aero.cd_area')
    centre = kin.frames['main_body'].point(reader.point('aero.centre_of_pressure'))
    heading = kin.frames['roll'].rot @ EX
    heading = ca.vertcat(heading[0], heading[1], 0)
    velocity = system.velocity(centre)
    speed = ca.dot(velocity, heading)
    drag = -0.5 * rho * cd_area * speed * ca.sqrt(speed * speed + DRAG_EPS) * heading
    system.add_point_force(velocity, drag, 'dissipative', parts={'drag': drag})


@dataclass
class TyreForces:
    """Result of :func:`add_tyre_forces`."""

    penetrations: list[ca.SX] = field(default_factory=list)  #: per wheel (m, > 0 pressed in)
    #: symbols [u, v] per wheel (m), empty for non-slip wheels
    slip_states: ca.SX = field(default_factory=lambda: ca.SX(0, 1))
    #: their derivatives (relaxation), same shape
    slip_rates: ca.SX = field(default_factory=lambda: ca.SX(0, 1))
    #: symbols of the rigid contacts' normal loads z (N)
    loads: ca.SX = field(default_factory=lambda: ca.SX(0, 1))
    outputs: dict[str, ca.SX] = field(default_factory=dict)   #: '<label>.fx' ... -> SX


def add_tyre_forces(system: System, reader: ParamReader, placed: list[PlacedBody],
                    tyres: dict[str, Any], rigid: bool, noslip: bool) -> TyreForces:
    """Contact, slip and tyre forces of every wheel of ``placed``.

    Parameters
    ----------
    system : System
    reader : ParamReader
    placed : list of PlacedBody
        The wheels among them (``wheel`` set) get tyres, in that order.
    tyres : dict
        'rear', 'front' -> tyre model (:class:`mp3_sim.tyre.TyreModel` or a non-slip wheel).
    rigid : bool
        Rigid contacts: the normal loads are algebraic variables (``loads``).
    noslip : bool
        Whipple wheels: stiff linear slip dampers instead of tyres.

    Returns
    -------
    TyreForces
    """
    wheels = [item for item in placed if item.wheel is not None]
    result = TyreForces()
    result.loads = (ca.SX.sym('z', len(wheels)) if rigid and not noslip else ca.SX(0, 1))
    result.slip_states = ca.SX.sym('s', 0 if noslip else 2 * len(wheels))
    slip_rates = []
    if not noslip:     # coefficients as parameters: one symbolic copy per tyre model
        tyres = {which: reader.symbolic_tyre(which, tyres[which]) for which in ('rear', 'front')}
    for i, item in enumerate(wheels):
        contact = _contact(system, item)
        result.penetrations.append(contact.penetration)
        if noslip:
            _no_slip_forces(system, reader, item, contact, result.outputs)
            continue
        load = result.loads[i] if rigid else _radial_force(system, reader, item, contact)
        states = result.slip_states[2 * i:2 * i + 2]
        slip_rates.append(_slip_forces(system, tyres[_wheel(item).tyre], item, contact, load,
                                       states, result.outputs))
    result.slip_rates = ca.vertcat(*slip_rates) if slip_rates else ca.SX(0, 1)
    return result


@dataclass
class _Contact:
    point: ca.SX          # contact point on the ground (3,)
    penetration: ca.SX    # m
    camber: ca.SX         # ISO-W inclination (rad)
    e_long: ca.SX         # ISO-W contact x (heading)
    e_lat: ca.SX          # ISO-W contact y
    slip_velocity: ca.SX  # velocity of the wheel's material point at the contact (3,)
    speed: ca.SX          # forward speed of the wheel centre (m/s)


def _wheel(item: PlacedBody) -> WheelSpec:
    assert item.wheel is not None, f'{item.body.name} is not a wheel'
    return item.wheel


def _contact(system: System, item: PlacedBody) -> _Contact:
    wheel, body = _wheel(item), item.body
    axle = body.rot @ EY
    point, penetration, camber, (e_long, e_lat) = toroidal_contact(
        wheel.centre, axle, wheel.radius, wheel.crown_radius, ops_for(axle))
    slip_velocity = system.point_velocity_on(body, point)
    speed = ca.dot(system.velocity(wheel.centre), e_long)
    return _Contact(point, penetration, camber, e_long, e_lat, slip_velocity, speed)


def _no_slip_forces(system: System, reader: ParamReader, item: PlacedBody, contact: _Contact,
                    outputs: dict[str, ca.SX]) -> None:
    """Non-slipping thin wheel: linear dampers on the contact's slip velocity (N s/m)."""
    gain = reader.params.add('noslip_gain', lambda vehicle, tyres: float(tyres['noslip_gain']))
    fx = -gain * ca.dot(contact.slip_velocity, contact.e_long)
    fy = -gain * ca.dot(contact.slip_velocity, contact.e_lat)
    label = _wheel(item).label
    system.add_point_force(contact.slip_velocity, fx * contact.e_long + fy * contact.e_lat,
                           parts={f'tyre_longitudinal.{label}': fx * contact.e_long,
                                  f'tyre_lateral.{label}': fy * contact.e_lat})
    outputs[f'{label}.fx'], outputs[f'{label}.fy'] = fx, fy


def _radial_force(system: System, reader: ParamReader, item: PlacedBody,
                  contact: _Contact) -> ca.SX:
    """Radial spring-damper of a compliant tyre; return its normal load (N).

    The load acts through the penetration's gradient (envelope theorem), so the radial
    spring is exactly conservative.
    """
    which = _wheel(item).tyre
    stiffness = reader.tyre(which, 'radial_stiffness')
    damping = reader.tyre(which, 'radial_damping')
    pen = contact.penetration
    rate = ca.jtimes(pen, system.q, system.qd)
    elastic = smooth_pos(stiffness * pen, CONTACT_EPS)
    load = smooth_pos(stiffness * pen + damping * rate, CONTACT_EPS)
    system.add_stroke_force(pen, spring=elastic, damper=load - elastic,
                            tag=f'tyre_normal.{_wheel(item).label}')
    return load


def _slip_forces(system: System, tyre: TyreModel, item: PlacedBody, contact: _Contact,
                 load: ca.SX, states: ca.SX, outputs: dict[str, ca.SX]) -> ca.SX:
    """Tyre forces and moments from the transient slips; return the slip-state rates."""
    vsx = ca.dot(contact.slip_velocity, contact.e_long)
    vsy = ca.dot(contact.slip_velocity, contact.e_lat)
    rates = tyre.slip_state_rhs(states, vsx, vsy, contact.speed, load, contact.camber)
    kappa, alpha = tyre.transient_slips(states, contact.speed, load, contact.camber)
    fx, fy, mz, mx, my = tyre.forces(load, kappa, alpha, contact.camber, contact.speed)
    label = _wheel(item).label
    system.add_point_force(contact.slip_velocity, fx * contact.e_long + fy * contact.e_lat,
                           parts={f'tyre_longitudinal.{label}': fx * contact.e_long,
                                  f'tyre_lateral.{label}': fy * contact.e_lat})
    twisting = tyre.twisting_moment(load, kappa, alpha, contact.camber)
    twisting = 0 if twisting is None else twisting
    system.add_body_torque(item.body, mx * contact.e_long + my * contact.e_lat + mz * EZ,
                           parts={f'tyre_aligning.{label}': (mz - twisting) * EZ,
                                  f'tyre_twisting.{label}': twisting * EZ,
                                  f'tyre_rolling.{label}': mx * contact.e_long
                                  + my * contact.e_lat})
    for name, value in (('fx', fx), ('fy', fy), ('fz', load), ('mz', mz), ('mx', mx),
                        ('my', my), ('alpha', alpha), ('kappa', kappa),
                        ('gamma', contact.camber)):
        outputs[f'{label}.{name}'] = value
    return rates
