# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Step 1 of the build: coordinates, then the chain of joint frames (kinematics only).

Every frame is a :class:`Frame`: its rotation (frame -> ground), its angular velocity (ground
axes, summed along the joint chain) and a point that it carries (where a reference-
configuration point is now). A joint is one call of :func:`revolute` (or a translation of a
frame); the bodies hang on frames by name (:mod:`.bodies`).
"""

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, NamedTuple

import casadi as ca

from mp3_sim.multibody import rot_axis, rot_x, rot_y, rot_z

if TYPE_CHECKING:
    from mp3_sim.vehicle_model.parameters import ParamReader
    from mp3_sim.vehicle_params.vehicle import Vehicle

NAMES_3W = ['x', 'y', 'psi', 'r2', 'phi', 'theta2', 'theta3', 'beta', 'delta',
            'theta11', 'theta12', 'chi2', 'chi11', 'chi12']
NAMES_2W = ['x', 'y', 'psi', 'r2', 'phi', 'theta2', 'theta3', 'delta', 'theta1', 'chi2',
            'chi1']
#: Coordinates that never enter the equations (planar position, heading, wheel spin angles).
IGNORABLE = ('x', 'y', 'psi', 'chi2', 'chi1', 'chi11', 'chi12')
#: Optional compliance joints, in chain order after theta3: a vehicle file that has the section
#: of the same name declares the joint (``<name>.pivot``, ``.stiffness``, ``.damping``).
#: ``rear_twist``: torsion of the rear unit against the main body about the x axis through the
#: swinging-arm pivot (swing-arm / engine-unit twist); ``frame_twist``: the front frame against
#: the main body about an axis normal to the steering axis through ``frame_twist.pivot`` (Sharp
#: & Limebeer 2001); ``rider_lean``: the rider's upper body about the main body's x axis
#: through ``rider_lean.pivot``.
COMPLIANCE_JOINTS = ('rear_twist', 'frame_twist', 'rider_lean')
#: Coordinates locked at 0 in the simplified variant (front suspensions, compliances).
LOCKED_IN_SIMPLIFIED = ('theta1', 'z1', 'theta11', 'theta12') + COMPLIANCE_JOINTS
EX = ca.DM([1, 0, 0])
EY = ca.DM([0, 1, 0])
EZ = ca.DM([0, 0, 1])
_PRINCIPAL = {'x': (EX, rot_x), 'y': (EY, rot_y), 'z': (EZ, rot_z)}


@dataclass
class Coordinates:
    """The generalized coordinates of one architecture and variant."""

    names: list[str]     #: every coordinate of the architecture, paper order
    full: list[str]      #: the system's coordinates (free and dependent), order of ``q``
    independent: list[str]  #: ``full`` minus ``dependent``
    dependent: list[str]  #: solved from the rigid contacts (simplified variant), else []
    q: ca.SX             #: SX column of the ``full`` coordinates (m, rad)
    qd: ca.SX            #: their rates
    value: dict[str, ca.SX]  #: name -> SX of every coordinate (locked ones: 0 or tied)

    def rate(self, name: str) -> ca.SX:
        """Time derivative of coordinate ``name`` (SX; 0 for a locked one)."""
        return ca.jtimes(self.value[name], self.q, self.qd)

    def free_rate(self, name: str) -> ca.SX:
        """Rate symbol of a free coordinate (spin rates, inputs); 0 when it is not free."""
        return self.qd[self.full.index(name)] if name in self.full else ca.SX(0)


def coordinate_set(vehicle: 'Vehicle', variant: str) -> Coordinates:
    """Return the :class:`Coordinates` of ``vehicle`` (a Vehicle) in ``variant``.

    Parameters
    ----------
    vehicle : Vehicle
        Decides the architecture and the front suspension kind (lever or telescopic).
    variant : {'full', 'simplified', 'compliant'}
        ``full`` is the paper's model: every suspension free, rigid frame, rider fixed to the
        main body (no compliance joint, whatever the file declares). ``compliant`` adds the
        compliance joints the file declares (:data:`COMPLIANCE_JOINTS`). ``simplified`` locks
        the suspensions and the declared joints (theta2 = theta3, front strokes 0) and makes
        r2, theta3 (and beta) dependent on the rigid contacts.

    Returns
    -------
    Coordinates
    """
    three = vehicle.architecture == 'three_wheeler'
    names = list(NAMES_3W if three else NAMES_2W)
    if (vehicle.architecture == 'two_wheeler'
            and vehicle.get('front_suspension.type', 'lever') == 'telescopic'):
        names = [('z1' if n == 'theta1' else n) for n in names]
    after = names.index('theta3') + 1
    if variant != 'full':    # locked at 0 in simplified: the same equations as before the split
        names[after:after] = declared_joints(vehicle)
    rigid = variant == 'simplified'
    if rigid:
        locked = ['theta2'] + [n for n in names if n in LOCKED_IN_SIMPLIFIED]
        full = [n for n in names if n not in locked]
        dependent = ['r2', 'theta3'] + (['beta'] if three else [])
    else:
        full, dependent = names, []
    q = ca.SX.sym('q', len(full))
    qd = ca.SX.sym('qd', len(full))
    value = {n: q[i] for i, n in enumerate(full)}
    if rigid:
        value['theta2'] = value['theta3']
        value.update({n: ca.SX(0) for n in names if n in LOCKED_IN_SIMPLIFIED})
    return Coordinates(names, full, [n for n in full if n not in dependent], dependent,
                       q, qd, value)


def declared_joints(vehicle: 'Vehicle') -> list[str]:
    """Return the compliance joints ``vehicle`` declares, chain order.

    A riderless vehicle (rider mass 0) has nothing to lean: its ``rider_lean`` is ignored.
    """
    return [n for n in COMPLIANCE_JOINTS if vehicle.has(n)
            and (n != 'rider_lean' or float(vehicle.get('rider.mass')) > 0.0)]


class Frame(NamedTuple):
    """A body-fixed frame placed by expressions of the coordinates.

    ``point(p_ref)`` is where the frame's material point that sits at ``p_ref`` in the
    reference configuration (vehicle axes, m) is now: ``origin + rot (p_ref - origin_ref)``.
    """

    rot: ca.SX          #: rotation frame -> ground (3x3)
    omega: ca.SX        #: angular velocity (ground axes, rad/s), from the joint chain
    origin: ca.SX       #: current ground position of ``origin_ref`` (3,), m
    origin_ref: ca.SX   #: a point of the frame in the reference configuration (3,), m

    def point(self, p_ref: ca.SX) -> ca.SX:
        """Ground position (3,) of the frame's point that sits at ``p_ref`` at reference."""
        return self.origin + self.rot @ (p_ref - self.origin_ref)

    def translated(self, shift: ca.SX) -> 'Frame':
        """Return the frame moved by ``shift`` (3,): a prismatic joint or a parallelogram."""
        return self._replace(origin=self.origin + shift)


def revolute(parent: Frame, axis: str | ca.SX | ca.DM, angle: ca.SX, rate: ca.SX,
             pivot_ref: ca.SX, *, orient: Frame | None = None, origin: ca.SX | None = None,
             rotation: ca.SX | None = None) -> Frame:
    """Child frame of a revolute joint.

    Parameters
    ----------
    parent : Frame
        Carries the pivot.
    axis : {'x', 'y', 'z'} or SX (3,)
        Joint axis in the axes of ``orient`` (a unit vector).
    angle, rate : SX
        Joint coordinate (rad) and its rate (rad/s).
    pivot_ref : SX (3,)
        A point on the joint axis in the reference configuration (m).
    orient : Frame, optional
        Frame the angle is measured from (default ``parent``): absolute pitch angles are
        measured from the yaw-roll frame F2 while the pivot rides on another body.
    origin : SX (3,), optional
        The pivot's current position when already known (default ``parent.point(pivot_ref)``).
    rotation : SX (3, 3), optional
        The joint's rotation when already formed (joints sharing one coordinate and axis).

    Returns
    -------
    Frame
    """
    orient = parent if orient is None else orient
    unit: ca.SX | ca.DM
    if isinstance(axis, str):
        unit, principal = _PRINCIPAL[axis]
        rotation = principal(angle) if rotation is None else rotation
    else:
        unit = axis
        rotation = rot_axis(axis, angle) if rotation is None else rotation
    return Frame(orient.rot @ rotation, orient.omega + rate * (orient.rot @ unit),
                 parent.point(pivot_ref) if origin is None else origin, pivot_ref)


@dataclass
class WheelSpec:
    """A wheel of the chain: which tyre, its frame and geometry (radii are parameters)."""

    label: str           #: 'rear', 'front', 'left', 'right' (output names ``<label>.fx``)
    tyre: str            #: 'rear' or 'front': which tyre model and radii
    frame: str           #: frame name in :attr:`Kinematics.frames` (axle = its y axis)
    centre: ca.SX        #: wheel centre now (3,), m
    radius: ca.SX        #: unloaded radius (m)
    crown_radius: ca.SX | float  #: toroid cross-section radius (m; 0 for thin rigid wheels)
    spin: str            #: spin coordinate (chi2, chi1, chi11, chi12)


@dataclass
class SpringDamperSpec:
    """A suspension spring-damper acting along a scalar stroke (m, + = bump)."""

    key: str             #: vehicle-file section (``<key>.spring``, ``<key>.damping``)
    stroke: ca.SX


@dataclass
class Kinematics:
    """Result of :func:`vehicle_kinematics`: named frames, wheels and suspension strokes."""

    frames: dict[str, Frame] = field(default_factory=dict)   #: name -> Frame
    wheels: list[WheelSpec] = field(default_factory=list)    #: WheelSpec, rear first
    springs: list[SpringDamperSpec] = field(default_factory=list)  #: SpringDamperSpec
    #: frame name -> lateral offset of its parts (m)
    frame_y: dict[str, ca.SX | float] = field(default_factory=dict)
    #: unit steering axis, main-body axes (set by :func:`vehicle_kinematics`)
    steering_axis: ca.SX = field(default_factory=lambda: ca.SX(0, 1))
    split_rider: bool = False                        #: the lean joint carries only the
    #: ``rider_lean.upper_body`` section (the rest of ``rider`` stays on the main body)
    #: rear wheel radius R2 (m; set by :func:`vehicle_kinematics`)
    rear_radius: ca.SX = field(default_factory=lambda: ca.SX(0, 1))


def wheel_radii(reader: 'ParamReader', tyre: str,
                rigid: bool) -> tuple[ca.SX, ca.SX | float]:
    """Return (unloaded radius, crown radius) symbols of the ``'rear'``/``'front'`` wheel.

    The vehicle file's wheel radius (its geometry is built around it) wins over the tyre
    file's unloaded radius; the loader warns when they differ. Rigid wheels are thin.
    """
    key = f'{tyre}_wheel.radius'
    radius = reader.scalar(key) if reader.has(key) else reader.tyre(tyre, 'unloaded_radius')
    return radius, (0 if rigid else reader.tyre(tyre, 'crown_radius'))


def vehicle_kinematics(vehicle: 'Vehicle', coords: Coordinates, reader: 'ParamReader',
                       rigid: bool) -> Kinematics:
    """Build every frame of the chain (module docstring of :mod:`mp3_sim.vehicle_model`).

    Parameters
    ----------
    vehicle : Vehicle
        Decides which sections exist (structure only; numbers are parameters).
    coords : Coordinates
    reader : ParamReader
        Registers every number read.
    rigid : bool
        Simplified variant (thin rigid tyres, locked suspensions).

    Returns
    -------
    Kinematics
        Frames ``roll`` (F2), ``rear_unit``, ``main_body``, ``steering``, then per front
        assembly ``steered_<side>`` and ``wheel_<side>`` (plus ``upper_arm``, ``lower_arm``,
        ``tube_<side>`` for the four-link); wheels and suspension strokes.
    """
    kin = Kinematics()
    rear_radius, rear_crown = wheel_radii(reader, 'rear', rigid)
    front_radius, front_crown = wheel_radii(reader, 'front', rigid)
    kin.rear_radius = rear_radius
    wheelbase = reader.scalar('wheelbase')
    caster = reader.scalar('steering.caster')
    trail = reader.scalar('steering.trail')
    _rear_chain(kin, coords, reader, rear_radius, rear_crown)
    # steering axis (pointing up) through the point where it meets the ground
    kin.steering_axis = ca.vertcat(-ca.sin(caster), 0, ca.cos(caster))
    _compliance_joints(kin, coords, reader, caster)
    ground_ref = ca.vertcat(wheelbase + trail, 0, 0)
    kin.frames['steering'] = revolute(kin.frames['head'], kin.steering_axis,
                                      coords.value['delta'], coords.rate('delta'), ground_ref)
    wheel = FrontWheel(wheelbase, front_radius, front_crown)
    if vehicle.architecture == 'three_wheeler':
        _four_link(kin, coords, reader, caster, wheel, rigid)
    else:
        lever = next(n for n in coords.names if n in ('theta1', 'z1'))
        front = FrontSpec('front', 0.0, 0.0, None, lever, 'chi1')
        _front_assembly(kin, vehicle, coords, reader, front, wheel, rigid)
    if not rigid:
        kin.springs.append(_rear_spring(kin, reader))
    return kin


def _rear_chain(kin: Kinematics, coords: Coordinates, reader: 'ParamReader', rear_radius: ca.SX,
                rear_crown: ca.SX | float) -> None:
    """F2 (yaw, roll) at the rear contact, rear wheel centre, rear unit, main body."""
    value = coords.value
    f2 = rot_z(value['psi']) @ rot_x(value['phi'])
    omega_f2 = (coords.rate('psi') * EZ
                + coords.rate('phi') * (rot_z(value['psi']) @ EX))
    contact = ca.vertcat(value['x'], value['y'], 0)
    # the centre sits r2 from the ground in the wheel plane, over the crown circle's centre
    centre = contact + rear_crown * EZ + (value['r2'] - rear_crown) * (f2 @ EZ)
    centre_ref = ca.vertcat(0, 0, rear_radius)
    roll = Frame(f2, omega_f2, centre, centre_ref)
    unit = revolute(roll, 'y', value['theta2'], coords.rate('theta2'), centre_ref,
                    origin=centre)
    # Whipple: the rear frame is one body with the main body, pivoting at the axle
    pivot_ref = (reader.point('rear_unit.pivot') if reader.has('rear_unit.pivot')
                 else centre_ref)
    body = revolute(unit, 'y', value['theta3'], coords.rate('theta3'), pivot_ref,
                    orient=roll)
    kin.frames.update(roll=roll, rear_unit=unit, main_body=body)
    kin.wheels.append(WheelSpec('rear', 'rear', 'rear_unit', centre, rear_radius, rear_crown,
                                'chi2'))


def _compliance_joints(kin: Kinematics, coords: Coordinates, reader: 'ParamReader',
                       caster: ca.SX) -> None:
    """Frames ``head`` (steering head) and ``rider_upper``, twisted when the file says so.

    Without the joints both are the main body. Each declared joint is a revolute with a linear
    torsional spring-damper (``<joint>.stiffness`` N m/rad, ``<joint>.damping`` N m s/rad) on
    its angle; ``rear_twist`` re-hangs the main body itself on the rear unit.
    """
    body = kin.frames['main_body']
    if 'rear_twist' in coords.names:
        pivot_ref = reader.point('rear_unit.pivot')
        body = revolute(body, 'x', coords.value['rear_twist'], coords.rate('rear_twist'),
                        pivot_ref)
        kin.frames['main_body'] = body
    head = body
    if 'frame_twist' in coords.names:
        # normal to the steering axis in the symmetry plane, forward (Sharp & Limebeer 2001)
        axis = ca.vertcat(ca.cos(caster), 0, ca.sin(caster))
        head = revolute(body, axis, coords.value['frame_twist'], coords.rate('frame_twist'),
                        reader.point('frame_twist.pivot'))
    rider = body
    if 'rider_lean' in coords.names:
        rider = revolute(body, 'x', coords.value['rider_lean'], coords.rate('rider_lean'),
                         reader.point('rider_lean.pivot'))
    kin.frames.update(head=head)
    if rider is not body:
        kin.frames['rider_upper'] = rider
        kin.split_rider = reader.has('rider_lean.upper_body')
    for joint in COMPLIANCE_JOINTS:
        if joint in coords.full:   # locked (simplified variant): no spring
            kin.springs.append(SpringDamperSpec(joint, coords.value[joint]))


def _rear_spring(kin: Kinematics, reader: 'ParamReader') -> SpringDamperSpec:
    """Rear spring-damper between the rear unit and the main body (stroke + = compression)."""
    unit_ref = reader.point('rear_suspension.unit_point')
    body_ref = reader.point('rear_suspension.body_point')
    length = ca.norm_2(kin.frames['rear_unit'].point(unit_ref)
                       - kin.frames['main_body'].point(body_ref))
    return SpringDamperSpec('rear_suspension', ca.norm_2(unit_ref - body_ref) - length)


class FrontWheel(NamedTuple):
    """Geometry shared by the front wheels (parameter symbols)."""

    wheelbase: ca.SX     #: x of the front wheel centres in the reference configuration (m)
    radius: ca.SX        #: unloaded radius (m)
    crown_radius: ca.SX | float  #: toroid cross-section radius (m; 0 when rigid)


class FrontSpec(NamedTuple):
    """One front assembly: side label, lateral offsets and its coordinates."""

    side: str            #: 'front' (two-wheeler), 'left', 'right'
    y_tube: ca.SX | float  #: lateral offset of the steering tube axis (m)
    y_wheel: ca.SX | float  #: lateral offset of the wheel plane (m)
    tube_shift: ca.SX | None  #: translation of the tube by the four-link (3,), None for 0
    lever: str           #: suspension coordinate (theta1, z1, theta11, theta12)
    spin: str            #: wheel spin coordinate


def _four_link(kin: Kinematics, coords: Coordinates, reader: 'ParamReader', caster: ca.SX,
               wheel: FrontWheel, rigid: bool) -> None:
    """Parallelogram arms (angle beta) carrying two tubes parallel to the steering head."""
    body = kin.frames['head']
    arm_axis = ca.vertcat(ca.cos(caster), 0, ca.sin(caster))   # normal to the head
    track = reader.scalar('track')
    tube_offset = reader.scalar('four_link.tube_offset')
    half = track / 2 - tube_offset
    beta, beta_rate = coords.value['beta'], coords.rate('beta')
    arm_turn = rot_axis(arm_axis, beta)
    for arm in ('upper_arm', 'lower_arm'):
        key = f'four_link.{arm}'
        if reader.has(key):
            kin.frames[arm] = revolute(body, arm_axis, beta, beta_rate,
                                       reader.point(f'{key}.pivot'), rotation=arm_turn)
    for side, sign, lever, spin in (('left', 1, 'theta11', 'chi11'),
                                    ('right', -1, 'theta12', 'chi12')):
        # the tubes translate with the arms' ends: they keep the main body's orientation
        shift = body.rot @ ((arm_turn - ca.SX.eye(3)) @ ca.vertcat(0, sign * half, 0))
        kin.frames[f'tube_{side}'] = body.translated(shift)
        kin.frame_y[f'tube_{side}'] = sign * half
        front = FrontSpec(side, sign * half, sign * track / 2, shift, lever, spin)
        _front_assembly(kin, reader.vehicle, coords, reader, front, wheel, rigid)


def _steered_frame(kin: Kinematics, front: FrontSpec) -> Frame:
    """Return the frame of one assembly's steered parts: steering about its own tube axis.

    The tube axis is parallel to the central axis at lateral offset ``y_tube``: steering
    about it is the central steering rotation plus a translation (parallelogram).
    """
    steer, body = kin.frames['steering'], kin.frames['head']
    offset = ca.vertcat(0, front.y_tube, 0)
    shift = 0 if front.tube_shift is None else front.tube_shift
    return Frame(steer.rot, steer.omega, steer.origin + shift + body.rot @ offset,
                 steer.origin_ref + offset)


def _front_assembly(kin: Kinematics, vehicle: 'Vehicle', coords: Coordinates,
                    reader: 'ParamReader', front: FrontSpec, wheel_geometry: FrontWheel,
                    rigid: bool) -> None:
    """Steered parts, suspension (lever, telescopic or none) and wheel of one assembly."""
    centre_ref = ca.vertcat(wheel_geometry.wheelbase, front.y_wheel, wheel_geometry.radius)
    steered = _steered_frame(kin, front)
    name = f'steered_{front.side}'
    kin.frames[name] = steered
    kin.frame_y[name] = front.y_wheel
    kind = (vehicle.get('front_suspension.type', 'lever') if vehicle.has('front_suspension')
            else 'none')
    travel = coords.value[front.lever]
    if kind == 'telescopic':
        slide = travel * (steered.rot @ kin.steering_axis)
        carrier, wheel = f'slider_{front.side}', steered.translated(slide)
        stroke = travel
    elif kind == 'lever':
        pivot_ref = reader.point('front_suspension.lever_pivot', front.y_wheel)
        carrier = f'lever_{front.side}'
        wheel = revolute(steered, 'y', travel, coords.rate(front.lever), pivot_ref)
        arm = centre_ref - pivot_ref
        # axle travel along the steered frame's z, + = bump
        stroke = -arm[0] * ca.sin(travel) + arm[2] * (ca.cos(travel) - 1)
    else:  # Whipple: rigid fork
        carrier, wheel, stroke = None, steered, None
    if carrier is not None:
        kin.frames[carrier] = wheel
        kin.frame_y[carrier] = front.y_wheel
    kin.frames[f'wheel_{front.side}'] = wheel
    kin.wheels.append(WheelSpec(front.side, 'front', f'wheel_{front.side}',
                                wheel.point(centre_ref), wheel_geometry.radius,
                                wheel_geometry.crown_radius, front.spin))
    if stroke is not None and not rigid:
        kin.springs.append(SpringDamperSpec('front_suspension', stroke))
