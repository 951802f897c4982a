# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Symbolic equations of the vehicles: three-wheeler, two-wheeler and Whipple bicycle.

Imports only mp3_sim modules (multibody, tyre, tyre_adapter, spring, symbolic, dotted); start
reading at :mod:`.kinematics`, then :mod:`.bodies`, :mod:`.forces`, :mod:`.equations`.

The kinematic chain follows Sponziello, Frendo & Guiggiani (SAE 2008-32-0062), §"Models":

  P2 = (x, y, 0) rear contact; yaw psi about z, then roll phi about x: the rear-wheel frame F2
  C2 = rear-wheel centre, at r2 from the ground in the wheel plane (radial tyre deflection)
  rear unit (engine + swinging arm): pitch theta2 about the rear axle C2
  main body (frame + rigid rider): pitch theta3 about the swinging-arm pivot
  steering axis on the main body, caster eps; steer delta (equal for both fronts)
  three-wheeler: four-link parallelogram, arms at angle beta about an axis normal to the
  steering axis in the symmetry plane, carrying two tubes that stay parallel to the head;
  front lever-arm suspensions theta11, theta12; wheel spins chi2, chi11, chi12.

Every angle is absolute in the yaw-roll frame F2 except delta, beta and the lever angles, which
are relative to their carrier. Positive pitch is nose down (right-handed about y, left), positive
steer turns left (right-handed about the steering axis, pointing up), positive roll leans
right, beta > 0 lifts the left tube.

Variants (:data:`VARIANTS`):
  ``full``: the paper's model, all coordinates free, rigid frame and rider fixed to the main
  body (14 coordinates for the three-wheeler: x, y, psi, r2, phi, theta2, theta3, beta, delta,
  theta11, theta12, chi2, chi11, chi12), tyres are radial spring-dampers, suspensions with
  tabulated springs, Magic Formula tyres with relaxation.
  ``compliant``: ``full`` plus the compliance joints the vehicle file declares (``rear_twist``,
  ``frame_twist``, ``rider_lean``; the rider lean adds the lean-torque input).
  ``simplified``: suspensions locked (theta2 = theta3, lever angles 0), tyres rigid and thin.
  r2, the pitch and beta become dependent coordinates (all wheels on the ground), solved by
  Newton steps with implicit-function derivatives; the normal loads are the contact reactions
  (algebraic variables ``z`` of a semi-explicit DAE, solved with the accelerations).
  ``whipple`` architecture: the simplified two-wheeler with thin, rigid, non-slipping wheels
  (realised as stiff linear slip dampers; error O(1/gain), docs/numerics.md).

Build pipeline (each step a function returning a named result, no shared state):
  :func:`.kinematics.coordinate_set` -> ``Coordinates``; :func:`.kinematics.vehicle_kinematics`
  -> ``Kinematics`` (named :class:`.kinematics.Frame` s, wheels, spring-damper strokes);
  :func:`.bodies.place_bodies` (the body table) -> ``PlacedBody`` list; :mod:`.forces`
  (spring-dampers, rider inputs, drag, tyres, all through ``System.add_*``); then
  :func:`.assembly.model_definition` (:mod:`.equations`) -> :class:`ModelDefinition`.
  :func:`assemble_system` stops before the reduction (tests, drawing); :func:`build_model`
  runs it all.

How to add a joint (a frame twist at the steering head, a rider lean, a rear-unit
compliance): add its coordinate to ``NAMES_3W``/``NAMES_2W`` in :mod:`.kinematics` (after the
coordinate it sits on; not in ``IGNORABLE``; in ``LOCKED_IN_SIMPLIFIED`` if the simplified
variant locks it), and create its frame with one :func:`.kinematics.revolute` call where its parent
frame is built, e.g. ``kin.frames['rider_upper'] = revolute(kin.frames['main_body'], 'x',
value['rider_lean'], coords.rate('rider_lean'), reader.point('rider.lean_pivot'))``. Frames
built later from the parent (the steering head's, for a frame twist) take the new frame as
their parent; the joint's angular velocity is summed along the chain by ``revolute``.

Then hang the bodies on it: change the ``frame`` of their :class:`.bodies.BodyEntry` row
(``BodyEntry('rider', 'rider', 'rider_upper')``), or add a row for a new body section. Its
compliance is one :class:`.kinematics.SpringDamperSpec` appended to ``kin.springs`` with the
joint angle as the stroke and a file section holding ``stiffness`` (linear, N m/rad) or a
tabulated ``spring``, and ``damping``; :func:`.forces.add_spring_dampers` adds it, the energy
check and the ``stroke<i>.<key>`` output follow. Add the new keys to the vehicle schema
(:mod:`mp3_sim.vehicle_params.schema`). Nothing else changes: the equations, the reduction,
the state names (``<coordinate>``, ``<coordinate>_dot``) and the body poses follow from the
coordinate list, the frames and the body table.
"""

from mp3_sim.vehicle_model.assembly import (VARIANTS, AssembledSystem, assemble_system,
                                            build_model, model_definition)
from mp3_sim.vehicle_model.definition import BodyInfo, ModelDefinition, ModelSymbols
from mp3_sim.vehicle_model.forces import CONTACT_EPS, smooth_pos
from mp3_sim.vehicle_model.kinematics import IGNORABLE, NAMES_2W, NAMES_3W
from mp3_sim.vehicle_model.parameters import Params
from mp3_sim.vehicle_model.structure import structure_key

__all__ = ['AssembledSystem', 'BodyInfo', 'CONTACT_EPS', 'IGNORABLE', 'ModelDefinition',
           'ModelSymbols', 'NAMES_2W', 'NAMES_3W', 'Params', 'VARIANTS', 'assemble_system',
           'build_model', 'model_definition', 'smooth_pos', 'structure_key']
