# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""What a 3D view needs: the frame tree of the bodies and a shape per body (no ROS).

Frames are the model's own body poses (:meth:`mp3_sim.model.Model.body_poses`, the very
expressions the equations are built from): a frame per body, at its mass centre (the wheel
centre for a wheel), with the body's axes. The tree is

- ``odom`` -> ``main_body``: the main body's ground pose (ISO 8855 ground axes, z up);
- ``main_body`` -> every other body: the relative pose ``T_main^-1 T_body``. A body on the same
  kinematic frame as the main body (the rider) has a constant relative pose: a *fixed* link
  (``/tf_static``, a fixed URDF joint); the others move (``/tf``, floating URDF joints).

The mechanism is not a tree (the four-link parallelogram is a closed loop, the simplified
variant's coordinates are solved from the contacts), so the links hang from the main body by
their exact relative poses rather than by re-derived joints: there is one kinematics, the
model's.

Shapes: a wheel is a cylinder of its unloaded radius and tyre width (its axle along the body
y axis); any other body a box of the same mass and principal moments of inertia as the body
(the uniform box with those moments: ``a_x = sqrt(6 (I_y + I_z - I_x) / m)`` and
permutations), oriented along the principal axes.
"""

import functools
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import linear_sum_assignment
from scipy.spatial.transform import Rotation

from mp3_sim.integrators import Layout

if TYPE_CHECKING:
    from mp3_sim.model import BodyData, Model

# One Layout per model (built once: the frame tree is asked for at every publish).
_layout = functools.lru_cache(maxsize=8)(Layout)

ROOT = 'main_body'
WORLD = 'odom'
MIN_SIZE = 0.02          # m, smallest box edge drawn (a point mass or a thin rod stays visible)
THIN_WHEEL_WIDTH = 0.2   # wheel width drawn for a thin (non-slip) wheel, as a fraction of r


class Transform(NamedTuple):
    """A child frame's pose in its parent frame."""

    parent: str
    child: str
    translation: np.ndarray   #: (3,) m, the child origin in parent axes
    rotation: np.ndarray      #: (4,) quaternion x, y, z, w of child -> parent


class Shape(NamedTuple):
    """A body's drawing: a box or a cylinder, placed in the body frame."""

    body: str
    kind: str                 #: 'box' or 'cylinder' (axis along the shape's z)
    size: np.ndarray          #: (3,) m: box edges x, y, z; cylinder diameter, diameter, width
    translation: np.ndarray   #: (3,) m, shape centre in the body frame (0: at the mass centre)
    rotation: np.ndarray      #: (4,) quaternion x, y, z, w of shape axes -> body axes
    mass: float               #: kg
    inertia: np.ndarray       #: (3, 3) kg m^2 about the mass centre, body axes


def fixed_bodies(model: 'Model') -> list[str]:
    """Names of the bodies rigidly fixed to the main body (they ride on its frame)."""
    frames = {b.name: b.frame for b in model.definition.bodies}
    return [name for name, frame in frames.items()
            if name != ROOT and frame == frames.get(ROOT)]


def body_transforms(model: 'Model', state: ArrayLike,
                    q_full: NDArray[np.float64] | None = None) -> list['Transform']:
    """Return the frame tree of the module docstring at an augmented state.

    Parameters
    ----------
    model : mp3_sim.model.Model
    state : array_like, shape (Layout(model).size,)
        Augmented state (pose, model state, contact loads; :class:`mp3_sim.integrators.Layout`).
    q_full : array_like, optional
        The model's ``q_full`` output at ``state`` when already evaluated
        (:meth:`mp3_sim.model.Model.body_poses`).

    Returns
    -------
    list of Transform
        ``odom -> main_body`` first, then ``main_body -> body`` in the model's body order.
    """
    pose, x, z = _layout(model).split(np.asarray(state, float))
    poses = model.body_poses(x, z if model.nz else None, pose=pose, q_full=q_full)
    return transforms_from_poses(poses)


def transforms_from_poses(
        poses: Mapping[str, tuple[Sequence[float] | NDArray[np.float64],
                                  Sequence[float] | NDArray[np.float64]]]) -> list[Transform]:
    """Return the frame tree from ``{body: (position (3,), quaternion xyzw (4,))}`` poses.

    Examples
    --------
    A rider 0.3 m above a main body that sits 0.5 m up, both level:

    >>> level = (0.0, 0.0, 0.0, 1.0)
    >>> tree = transforms_from_poses({'main_body': ((1.0, 0.0, 0.5), level),
    ...                               'rider': ((1.0, 0.0, 0.8), level)})
    >>> [(tf.parent, tf.child) for tf in tree]
    [('odom', 'main_body'), ('main_body', 'rider')]
    >>> tree[1].translation.round(12).tolist()
    [0.0, 0.0, 0.3]
    """
    names = list(poses)
    positions = np.array([poses[n][0] for n in names], float)
    rotations = Rotation.from_quat([poses[n][1] for n in names])
    root = names.index(ROOT)
    root_inv = rotations[root].inv()
    rel_p = root_inv.apply(positions - positions[root])
    rel_q = (root_inv * rotations).as_quat()
    out = [Transform(WORLD, ROOT, positions[root], np.asarray(poses[ROOT][1], float))]
    out += [Transform(ROOT, name, rel_p[i], rel_q[i]) for i, name in enumerate(names)
            if i != root]
    return out


def body_shapes(model: 'Model') -> list[Shape]:
    """Return a :class:`Shape` per body of ``model`` (order of :meth:`Model.bodies`)."""
    return [_wheel_shape(b) if b.wheel is not None else _box_shape(b) for b in model.bodies()]


def _wheel_shape(body: 'BodyData') -> Shape:
    width = body.width if body.width > 0 else THIN_WHEEL_WIDTH * body.radius
    # the cylinder's axis (its z) along the axle, the body's y: a quarter turn about x
    turn = Rotation.from_euler('x', -np.pi / 2).as_quat()
    return Shape(body.name, 'cylinder', np.array([2 * body.radius, 2 * body.radius, width]),
                 np.zeros(3), turn, body.mass, body.inertia)


def _box_shape(body: 'BodyData') -> Shape:
    moments, axes = np.linalg.eigh(0.5 * (body.inertia + body.inertia.T))
    # principal axis k drawn as the box axis nearest body axis k (a small tilt, not a swap)
    _rows, order = linear_sum_assignment(-np.abs(axes))
    moments, axes = moments[order], axes[:, order] * np.sign(np.diag(axes[:, order]) + 1e-300)
    if np.linalg.det(axes) < 0:
        axes[:, 2] = -axes[:, 2]        # a proper rotation
    size = np.full(3, MIN_SIZE)
    if body.mass > 0:
        total = moments.sum()
        size = np.sqrt(np.maximum(6.0 * (total - 2.0 * moments) / body.mass, 0.0))
        size = np.maximum(size, MIN_SIZE)
    return Shape(body.name, 'box', size, np.zeros(3), Rotation.from_matrix(axes).as_quat(),
                 body.mass, body.inertia)


def reference_state(model: 'Model') -> NDArray[np.float64]:
    """Return an augmented state at rest, upright, at the origin (a URDF's joint origins)."""
    layout = Layout(model)
    x = model.straight_state(0.0)
    z = model.solve_z(x) if model.nz else np.zeros(0)
    return layout.pack(np.zeros(layout.npose), x, z)
