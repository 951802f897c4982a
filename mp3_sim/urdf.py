# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""URDF of a vehicle model, generated from its vehicle file through the model's own numbers.

One link per body of :meth:`mp3_sim.model.Model.bodies` (main body, rider, rear unit,
handlebar, four-link arms and tubes, steered parts, levers or sliders, wheels), named as the
body: its frame is the body frame of :mod:`mp3_sim.visual` (at the mass centre, body axes), so
``<inertial>`` holds the body's mass and its inertia tensor about the mass centre in body axes
(kg, kg m^2, from the vehicle file), and ``<visual>``/``<collision>`` the shape of
:func:`mp3_sim.visual.body_shapes` (a wheel: a cylinder of the unloaded radius and the tyre
width). The root link is ``main_body``; the rider is a ``fixed`` joint, every other link a
``floating`` joint whose origin is its pose upright at rest: a live pose comes from ``/tf``
(:func:`mp3_sim.visual.body_transforms`), the model's exact kinematics, since the mechanism
(closed four-link loop, contact-solved coordinates) is not a URDF tree.
"""

import xml.etree.ElementTree as ET
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation

from mp3_sim.visual import ROOT, Shape, body_shapes, body_transforms, fixed_bodies, reference_state

if TYPE_CHECKING:
    from mp3_sim.model import Model


def _fmt(values: ArrayLike) -> str:
    return ' '.join(f'{float(v):.17g}' for v in np.ravel(values))


def _origin(parent: ET.Element, translation: ArrayLike, quaternion: ArrayLike) -> None:
    rpy = Rotation.from_quat(quaternion).as_euler('xyz')    # URDF rpy: fixed-axis x, y, z
    ET.SubElement(parent, 'origin', xyz=_fmt(translation), rpy=_fmt(rpy))


def _geometry(parent: ET.Element, shape: Shape) -> None:
    geometry = ET.SubElement(parent, 'geometry')
    if shape.kind == 'cylinder':
        ET.SubElement(geometry, 'cylinder', radius=f'{shape.size[0] / 2:.17g}',
                      length=f'{shape.size[2]:.17g}')
    else:
        ET.SubElement(geometry, 'box', size=_fmt(shape.size))


def _link(robot: ET.Element, shape: Shape) -> None:
    link = ET.SubElement(robot, 'link', name=shape.body)
    inertial = ET.SubElement(link, 'inertial')
    ET.SubElement(inertial, 'origin', xyz='0 0 0', rpy='0 0 0')
    ET.SubElement(inertial, 'mass', value=f'{shape.mass:.17g}')
    i = shape.inertia
    ET.SubElement(inertial, 'inertia', ixx=f'{i[0, 0]:.17g}', ixy=f'{i[0, 1]:.17g}',
                  ixz=f'{i[0, 2]:.17g}', iyy=f'{i[1, 1]:.17g}', iyz=f'{i[1, 2]:.17g}',
                  izz=f'{i[2, 2]:.17g}')
    for tag in ('visual', 'collision'):
        element = ET.SubElement(link, tag)
        _origin(element, shape.translation, shape.rotation)
        _geometry(element, shape)
        if tag == 'visual':
            ET.SubElement(element, 'material', name='wheel' if shape.kind == 'cylinder'
                          else 'body')


def vehicle_urdf(model: 'Model') -> str:
    """Return the URDF (XML text) of ``model`` (a :class:`mp3_sim.model.Model`).

    The robot is named after the vehicle and the variant (e.g. ``mp3_full``).
    """
    robot = ET.Element('robot', name=f'{model.vehicle.name}_{model.variant}'.replace(' ', '_'))
    for name, rgba in (('body', '0.55 0.6 0.7 1'), ('wheel', '0.12 0.12 0.12 1')):
        ET.SubElement(ET.SubElement(robot, 'material', name=name), 'color', rgba=rgba)
    for shape in body_shapes(model):
        _link(robot, shape)
    fixed = set(fixed_bodies(model))
    for tf in body_transforms(model, reference_state(model))[1:]:
        joint = ET.SubElement(robot, 'joint', name=f'{tf.child}_joint',
                              type='fixed' if tf.child in fixed else 'floating')
        ET.SubElement(joint, 'parent', link=ROOT)
        ET.SubElement(joint, 'child', link=tf.child)
        _origin(joint, tf.translation, tf.rotation)
    ET.indent(robot)
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding='unicode') + '\n'
