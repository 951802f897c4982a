# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Contact geometry of a toroidal tyre on flat ground (z = 0, z up; ISO 8855 axes).

The tyre is a torus: its cross-section is a circle of radius ``rho`` (the crown radius) whose
centre runs on a circle of radius ``R - rho`` in the wheel plane (``R`` = unloaded radius).
With the wheel centre ``C`` and the unit spin axis ``a`` (the axle, pointing to the left of
the heading for a wheel rolling forward), the direction in the wheel plane that points most
downward is

    d = -(e_z - (e_z . a) a) / |e_z - (e_z . a) a|,     |e_z - (e_z . a) a| = cos(gamma)

The crown-circle centre is ``P = C + (R - rho) d``; the lowest point of the crown circle lies
straight below it, so the contact point is ``(P_x, P_y, 0)`` and the penetration (radial
deflection of the crown, positive when pressed into the ground) is ``rho - P_z``. Compared
with a thin disc (whose contact lies ``R sin(gamma)`` from the centre, away from the lean side),
the contact point migrates across the tread by ``rho sin(gamma)`` towards the lean side, and the
effective height of the centre over the ground is ``(R - rho) cos(gamma) + rho``. ``rho = 0``
is the thin-disc limit (penetration ``R cos(gamma) - C_z``).

Inclination (ISO-W camber) ``gamma = atan2(a_z, sqrt(a_x^2 + a_y^2))``: positive when the
top of the wheel leans to the right (the left end of the axle rises). Contact frame (ISO-W):
``x_c = (a x e_z) / |a x e_z|`` along the heading, ``y_c = e_z x x_c`` in the ground plane.

References: Sharp, Evangelou & Limebeer (2004) §2; Pacejka (2012) ch. 11; Cossalter,
*Motorcycle Dynamics* (2006) ch. 2.
"""

from typing import Any, Protocol

from mp3_sim.symbolic import Backend, Value

__all__ = ['toroidal_contact']


class Indexable(Protocol):
    """A 3-vector read by index: a tuple, a NumPy array (3,) or (3, N), a CasADi column."""

    def __getitem__(self, index: int, /) -> Any:
        """Return component ``index``."""


def toroidal_contact(center: Indexable, spin_axis: Indexable, radius: Value,
                     crown_radius: Value,
                     ops: Backend) -> tuple[Any, Any, Any, tuple[Any, Any]]:
    """Return ``(point, penetration, camber, (x_c, y_c))`` of a toroidal tyre on z = 0.

    ``center`` wheel centre (m) and ``spin_axis`` unit axle vector: anything indexable by 0..2
    (tuple, NumPy array (3,) or (3, N), CasADi column). ``radius`` unloaded radius (m),
    ``crown_radius`` toroid cross-section radius (m, 0 = thin disc), ``ops`` a backend from
    :func:`mp3_sim.symbolic.ops_for`. Returns ``point`` (3-vector on the ground, backend
    native: NumPy array or CasADi column), ``penetration`` (m, > 0 in contact), ``camber``
    (rad, ISO-W inclination) and the ISO-W contact unit vectors ``x_c`` (heading) and ``y_c``
    (lateral), as 3-vectors of the same kind as ``point``.
    """
    cx, cy, cz = center[0], center[1], center[2]
    ax, ay, az = spin_axis[0], spin_axis[1], spin_axis[2]
    horiz = ops.sqrt(ax * ax + ay * ay)           # = cos(gamma) for a unit axle
    # d = -(e_z - az a) / cos(gamma)
    dx = az * ax / horiz
    dy = az * ay / horiz
    dz = -(1 - az * az) / horiz
    r_c = radius - crown_radius
    px, py, pz = cx + r_c * dx, cy + r_c * dy, cz + r_c * dz
    zero = 0.0 * px
    point = ops.vec(px, py, zero)
    penetration = crown_radius - pz
    camber = ops.atan2(az, horiz)
    # a x e_z = (ay, -ax, 0); |.| = horiz
    xcx, xcy = ay / horiz, -ax / horiz
    x_c = ops.vec(xcx, xcy, zero)
    y_c = ops.vec(-xcy, xcx, zero)
    return point, penetration, camber, (x_c, y_c)
