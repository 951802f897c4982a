# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Step 2 of the build: the body table, hung on the frames of the kinematics.

Each body is one :class:`BodyEntry`: a name, the vehicle-file section holding its mass data
and the frame it rides on. A section missing from the file is a body the vehicle does not
have (the Whipple bicycle has no rear unit, no rider and no suspension parts).
"""

from dataclasses import dataclass
from typing import NamedTuple

import casadi as ca

from mp3_sim.multibody import Body, System, inertia_tensor, rot_y
from mp3_sim.vehicle_model.kinematics import EY, Coordinates, Kinematics, WheelSpec
from mp3_sim.vehicle_model.parameters import BodySection, ParamReader


class BodyEntry(NamedTuple):
    """One rigid body of the table."""

    name: str               #: body name (also its pose's name)
    section: str            #: vehicle-file section with mass, com (or pivot), inertia
    frame: str              #: frame it is fixed to (:attr:`Kinematics.frames`)
    com_key: str = 'com'    #: key of its mass centre in the section


@dataclass
class PlacedBody:
    """A body of the system and what a drawing needs besides its pose."""

    body: Body              #: the multibody body (mass, com, rot, inertia: SX)
    frame: str              #: frame it rides on
    wheel: WheelSpec | None = None  #: its :class:`~.kinematics.WheelSpec` when it is a wheel


def body_table(kin: Kinematics) -> list[BodyEntry]:
    """Return the :class:`BodyEntry` rows of the kinematics' frames, in assembly order.

    Wheels are not rows: they are placed from :attr:`Kinematics.wheels` (their mass data is
    ``<rear|front>_wheel.{mass, ixx, iyy}``). The order is the order of the mass-matrix sums.
    """
    # a rider lean joint carries the whole rider, or the declared upper body (the rest stays)
    leaning = 'rider_upper' in kin.frames and not kin.split_rider
    rows = [BodyEntry('rear_unit', 'rear_unit', 'rear_unit'),
            BodyEntry('main_body', 'main_body', 'main_body'),
            BodyEntry('rider', 'rider', 'rider_upper' if leaning else 'main_body')]
    if kin.split_rider:
        rows.append(BodyEntry('rider_upper', 'rider_lean.upper_body', 'rider_upper'))
    rows.append(BodyEntry('handlebar', 'steering.handlebar', 'steering'))
    for arm in ('upper_arm', 'lower_arm'):
        if arm in kin.frames:
            rows.append(BodyEntry(arm, f'four_link.{arm}', arm, com_key='pivot'))
    return rows


def front_rows(kin: Kinematics, side: str) -> list[BodyEntry]:
    """Rows of one front assembly: outer tube, steered parts, lever or slider."""
    rows = []
    if f'tube_{side}' in kin.frames:
        rows.append(BodyEntry(f'tube_{side}', 'four_link.tube', f'tube_{side}'))
    rows.append(BodyEntry(f'steered_{side}', 'front_suspension.steered', f'steered_{side}'))
    for prefix in ('lever', 'slider'):
        if f'{prefix}_{side}' in kin.frames:
            rows.append(BodyEntry(f'{prefix}_{side}', 'front_suspension.lever',
                                  f'{prefix}_{side}'))
    return rows


def place_bodies(system: System, kin: Kinematics, coords: Coordinates,
                 reader: ParamReader) -> list[PlacedBody]:
    """Add every body of the table and the wheels to ``system``; return the PlacedBody list.

    Parameters
    ----------
    system : System
    kin : Kinematics
    coords : Coordinates
        For the wheels' spin rates.
    reader : ParamReader

    Returns
    -------
    list of PlacedBody
        Rear wheel first, then the table, then per front assembly its rows and wheel.
    """
    placed = [_place_wheel(system, kin, coords, reader, kin.wheels[0])]
    placed += _place_engine_spin(system, kin, coords, reader)
    for row in body_table(kin):
        placed += _place_row(system, kin, reader, row)
    for wheel in kin.wheels[1:]:
        for row in front_rows(kin, wheel.label):
            placed += _place_row(system, kin, reader, row)
        placed.append(_place_wheel(system, kin, coords, reader, wheel))
    return placed


def rider_lower_body(rider: BodySection, upper: BodySection) -> BodySection:
    """Return the :class:`BodySection` of ``rider`` minus its ``upper`` part (parallel axes).

    Both are sections about their own mass centres (vehicle axes); the result has mass
    m - m_u, mass centre (m c - m_u c_u) / (m - m_u) and the inertia about it that, combined
    with the upper body's, gives back the rider's: the rigid-rider model is recovered exactly
    when the lean joint is stiff.
    """
    def steiner(mass: ca.SX, offset: ca.SX) -> ca.SX:
        return mass * (ca.dot(offset, offset) * ca.SX.eye(3) - offset @ offset.T)
    assert rider.com is not None and upper.com is not None, 'the rider parts need mass centres'
    mass = rider.mass - upper.mass
    com = (rider.mass * rider.com - upper.mass * upper.com) / mass
    inertia = (rider.inertia - upper.inertia - steiner(upper.mass, upper.com - rider.com)
               - steiner(mass, com - rider.com))
    return BodySection(mass, com, inertia)


def _place_row(system: System, kin: Kinematics, reader: ParamReader,
               row: BodyEntry) -> list[PlacedBody]:
    y = kin.frame_y.get(row.frame, 0.0)
    section: BodySection | None
    if row.name == 'rider_upper':
        rider = reader.section('rider', y)
        assert rider is not None, 'a rider lean joint needs a rider'
        section = reader.upper_body(rider, row.section, y)
    else:
        section = reader.section(row.section, y=y, com_key=row.com_key)
    if section is None:
        return []
    if row.name == 'rider' and kin.split_rider:
        upper = reader.upper_body(section, 'rider_lean.upper_body')
        assert upper is not None, 'a split rider has an upper body'
        section = rider_lower_body(section, upper)
    assert section.com is not None, f'{row.section}: a body needs its mass centre'
    frame = kin.frames[row.frame]
    body = system.add_body(Body(row.name, section.mass, frame.point(section.com), frame.rot,
                                section.inertia, omega=frame.omega))
    return [PlacedBody(body, row.frame)]


def _place_engine_spin(system: System, kin: Kinematics, coords: Coordinates,
                       reader: ParamReader) -> list[PlacedBody]:
    """Place the parts turning at engine speed (``rear_unit.engine_spin``): gyroscopic.

    A massless body on the rear unit with the spin inertia about its y axis, spinning at
    ``gear_ratio`` times the rear wheel's rate: it adds the angular momentum
    ``inertia * gear_ratio * chi2'`` to the gyroscopic balance. Their mass and their own
    diametral inertia are in ``rear_unit`` (the spin inertia also adds to the rear unit's
    pitch inertia, by ``inertia``: well under 1 % of it). Absent section = no such body.
    """
    if not reader.has('rear_unit.engine_spin'):
        return []
    inertia = reader.scalar('rear_unit.engine_spin.inertia')
    ratio = reader.scalar('rear_unit.engine_spin.gear_ratio')
    frame = kin.frames['rear_unit']
    body = system.add_body(Body('engine_spin', ca.SX(0), frame.origin, frame.rot,
                                inertia_tensor(0, inertia, 0, 0),
                                spin=(ratio * coords.free_rate('chi2'), EY),
                                omega=frame.omega))
    return [PlacedBody(body, 'rear_unit')]


def _place_wheel(system: System, kin: Kinematics, coords: Coordinates, reader: ParamReader,
                 wheel: WheelSpec) -> PlacedBody:
    """Place a wheel: axisymmetric, its spin a rate about the frame's y axis (not in rot)."""
    key = f'{wheel.tyre}_wheel'
    mass, ixx, iyy = reader.wheel(key)
    frame = kin.frames[wheel.frame]
    name = 'rear_wheel' if wheel.label == 'rear' else f'wheel_{wheel.label}'
    body = system.add_body(Body(name, mass, wheel.centre, frame.rot,
                                inertia_tensor(ixx, iyy, ixx, 0),
                                spin=(coords.free_rate(wheel.spin), EY), omega=frame.omega))
    return PlacedBody(body, wheel.frame, wheel)


def body_pose_expressions(placed: list[PlacedBody],
                          coords: Coordinates) -> tuple[ca.SX, ca.SX]:
    """Ground pose of every body as SX: positions (3, n) and rotations (3, 3 n), stacked.

    The position is the body's mass centre (the wheel centre for a wheel); a wheel's
    rotation includes its spin angle about the axle, which the equations leave out.
    """
    positions: list[ca.SX] = []
    rotations: list[ca.SX] = []
    for item in placed:
        rot = item.body.rot
        if item.wheel is not None:
            spin = coords.value.get(item.wheel.spin, ca.SX(0))
            rot = rot @ rot_y(spin)
        positions.append(item.body.com)
        rotations.append(rot)
    return ca.horzcat(*positions), ca.horzcat(*rotations)

