# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""A small symbolic multibody layer: rigid bodies, Lagrange's equations, virtual work.

Everything is CasADi SX. Positions and orientations of bodies are expressions of the
generalized coordinates ``q``; velocities follow by automatic differentiation, never by hand.

Equations (Sponziello et al. 2008, eqs. 1-9):
  T = sum 1/2 m vG.vG + 1/2 Omega.I Omega = 1/2 q'^T B(q) q'            (eqs. 3-4)
  B q'' + dB/dt q' - dT/dq + dV/dq = Q + Phi_q^T lambda                (Lagrange, eq. 1)
  Phi(q) = 0 (rigid contacts; lambda = their normal forces)
with the generalized forces Q from the virtual power of forces at points and torques on bodies
(eqs. 7-9). The ground-plane velocities of the reference point P2 are replaced by body-frame
ones (u, v) through q' = S(psi) w (eq. 5); premultiplying by S^T gives equations autonomous in
x, y and psi (eq. 6).

Axes: ISO 8855 with z up (x forward, y left). Rotations are right-handed.
"""

from typing import Any

import casadi as ca

#: a CasADi SX expression (scalar, vector or matrix); casadi ships no type information
SX = Any


def rot_x(a: SX) -> SX:
    """Rotation matrix about x by angle ``a`` (rad)."""
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(1, 0, 0), ca.horzcat(0, c, -s), ca.horzcat(0, s, c))


def rot_y(a: SX) -> SX:
    """Rotation matrix about y by angle ``a`` (rad)."""
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(c, 0, s), ca.horzcat(0, 1, 0), ca.horzcat(-s, 0, c))


def rot_z(a: SX) -> SX:
    """Rotation matrix about z by angle ``a`` (rad)."""
    c, s = ca.cos(a), ca.sin(a)
    return ca.vertcat(ca.horzcat(c, -s, 0), ca.horzcat(s, c, 0), ca.horzcat(0, 0, 1))


def rot_axis(e: SX, a: SX) -> SX:
    """Rotation matrix about the unit axis ``e`` (3-vector) by ``a`` (rad), Rodrigues."""
    e = ca.vec(ca.SX(e)) if not isinstance(e, ca.SX) else e
    k = skew(e)
    return ca.SX.eye(3) + ca.sin(a) * k + (1 - ca.cos(a)) * (k @ k)


def skew(v: SX) -> SX:
    """Cross-product matrix of the 3-vector ``v``.

    Examples
    --------
    >>> import casadi as ca
    >>> k = skew(ca.DM([1.0, 2.0, 3.0]))
    >>> (k @ ca.DM([4.0, 5.0, 6.0])).full().ravel().tolist()   # (1, 2, 3) x (4, 5, 6)
    [-3.0, 6.0, -3.0]
    >>> vee(k).full().ravel().tolist()
    [1.0, 2.0, 3.0]
    """
    return ca.vertcat(ca.horzcat(0, -v[2], v[1]),
                      ca.horzcat(v[2], 0, -v[0]),
                      ca.horzcat(-v[1], v[0], 0))


def vee(m: SX) -> SX:
    """Inverse of :func:`skew` for a skew-symmetric 3x3 matrix (averaged for robustness)."""
    return 0.5 * ca.vertcat(m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1])


def inertia_tensor(ixx: SX, iyy: SX, izz: SX, ixz: SX, ixy: SX = 0, iyz: SX = 0) -> SX:
    """Inertia tensor (tensor components, kg m^2) as a 3x3 SX matrix."""
    return ca.vertcat(ca.horzcat(ixx, ixy, ixz),
                      ca.horzcat(ixy, iyy, iyz),
                      ca.horzcat(ixz, iyz, izz))


class Body:
    """A rigid body: mass, centre of mass and inertia, placed by expressions of ``q``.

    ``com`` is the centre of mass in ground axes, ``rot`` the rotation body -> ground, and
    ``inertia`` the tensor about the centre of mass in *body* axes. ``omega`` (optional) is the
    angular velocity of the frame ``rot`` in ground axes, when the builder knows it from its
    joint chain (sum of joint rates times joint axes): far cheaper than differentiating the
    rotation matrix, which is the fallback. ``spin`` (optional) is
    ``(rate, axis_body)``: an extra angular velocity about a body-fixed axis of symmetry, used
    for wheels so that their orientation matrices need not contain the spin angle (valid
    because a wheel's inertia is axisymmetric about its axle).
    """

    def __init__(self, name: str, mass: SX, com: SX, rot: SX, inertia: SX,
                 spin: tuple[SX, SX] | None = None, omega: SX | None = None) -> None:
        """Store the body; all arguments may be SX expressions."""
        self.omega = omega
        self.name = name
        self.mass = mass
        self.com = com
        self.rot = rot
        self.inertia = inertia
        self.spin = spin


class System:
    """Collects bodies, potentials and generalized forces, and forms Lagrange's equations.

    Generalized forces are kept in three kinds: ``conservative`` (springs), ``dissipative``
    (dampers, tyre slip forces, drag: scaled by the symbol :attr:`dissipation`, 1 normally and
    0 for energy checks) and ``input`` (rider torque, drive force).
    """

    KINDS = ('conservative', 'dissipative', 'input')

    def __init__(self, q: SX, qd: SX, gravity: SX) -> None:
        """Create a system in coordinates ``q`` with rates ``qd`` (SX column vectors)."""
        self.q = q
        self.qd = qd
        self.g = gravity
        self.bodies: list[Body] = []
        self.potential = ca.SX(0)
        self.forces = {kind: ca.SX.zeros(q.numel()) for kind in self.KINDS}
        #: tag -> (kind, generalized force) of every tagged force: the pieces of ``Q`` a
        #: decomposition reads (:mod:`mp3_sim.steering_torque`); they never enter ``Q`` twice
        self.parts: dict[str, tuple[str, SX]] = {}
        self.dissipation = ca.SX.sym('dissipation')

    @property
    def Q(self) -> SX:
        """Generalized forces (eqs. 7-9): conservative + dissipation * dissipative + input."""
        forces = self.forces
        return (forces['conservative'] + self.dissipation * forces['dissipative']
                + forces['input'])

    # ---- kinematics ------------------------------------------------------------------
    def velocity(self, point: SX) -> SX:
        """Ground-frame velocity of a point given by an expression of ``q``."""
        return ca.jtimes(point, self.q, self.qd)

    def frame_angular_velocity(self, body: Body) -> SX:
        """Angular velocity (ground axes) of the frame ``body.rot``: given, or vee(R' R^T)."""
        if body.omega is not None:
            return body.omega
        rdot = ca.reshape(ca.jtimes(ca.vec(body.rot), self.q, self.qd), 3, 3)
        return vee(rdot @ body.rot.T)

    def angular_velocity(self, body: Body) -> SX:
        """Angular velocity of ``body`` in ground axes: its frame's plus its spin."""
        w = self.frame_angular_velocity(body)
        if body.spin is not None:
            rate, axis = body.spin
            w = w + rate * (body.rot @ axis)
        return w

    def point_velocity_on(self, body: Body, point: SX) -> SX:
        """Velocity of the material point of ``body`` currently at ``point`` (ground axes)."""
        w = self.angular_velocity(body)
        return self.velocity(body.com) + ca.cross(w, point - body.com)

    # ---- model building ----------------------------------------------------------------
    def add_body(self, body: Body) -> Body:
        """Add a body: its kinetic energy and its gravity potential (z up)."""
        self.bodies.append(body)
        self.potential += body.mass * self.g * body.com[2]
        return body

    def add_potential(self, v: SX) -> None:
        """Add a potential energy term (J)."""
        self.potential += v

    def add_generalized_force(self, q_force: SX, kind: str = 'conservative',
                              tag: str | None = None) -> None:
        """Add a generalized force vector directly (for forces on relative coordinates).

        ``tag`` (optional) records it in :attr:`parts` under that name as well.
        """
        self.forces[kind] = self.forces[kind] + q_force
        if tag is not None:
            self._record(tag, kind, q_force)

    def _record(self, tag: str, kind: str, q_force: SX) -> None:
        previous = self.parts.get(tag, (kind, 0))[1]
        self.parts[tag] = (kind, previous + q_force)

    def _record_split(self, jacobian_t: SX, tags: dict[str, SX] | None, kind: str) -> None:
        """Record ``{tag: force part}`` mapped by ``jacobian_t`` (parts sum to the force)."""
        for tag, part in (tags or {}).items():
            self._record(tag, kind, jacobian_t @ part)

    def add_coordinate_force(self, name_index: int, force: SX, kind: str = 'input',
                             tag: str | None = None) -> None:
        """Add a generalized force ``force`` (N or N m) on coordinate number ``name_index``."""
        q_force = ca.SX.zeros(self.q.numel())
        q_force[name_index] = force
        self.add_generalized_force(q_force, kind, tag)

    def add_point_force(self, velocity_of_point: SX, force: SX, kind: str = 'dissipative',
                        parts: dict[str, SX] | None = None) -> None:
        """Add a force (N, ground axes) by its virtual power on the point's velocity.

        ``parts`` (optional) ``{tag: vector}`` splits ``force`` into named pieces that sum to
        it; each is recorded in :attr:`parts` (``Q`` gets the whole force once).
        """
        jacobian_t = ca.jacobian(velocity_of_point, self.qd).T
        self.add_generalized_force(jacobian_t @ force, kind)
        self._record_split(jacobian_t, parts, kind)

    def add_body_torque(self, body: Body, torque: SX, kind: str = 'dissipative',
                        parts: dict[str, SX] | None = None) -> None:
        """Add a torque (N m, ground axes) acting on ``body``; ``parts`` as point forces."""
        jacobian_t = ca.jacobian(self.angular_velocity(body), self.qd).T
        self.add_generalized_force(jacobian_t @ torque, kind)
        self._record_split(jacobian_t, parts, kind)

    def add_stroke_force(self, stroke: SX, spring: SX = 0, damper: SX = 0, *,
                         tag: str | None = None) -> None:
        """Add a force resisting the growth of the scalar ``stroke`` (m or rad).

        ``spring`` (conservative) and ``damper`` (dissipative) are its two parts (N or N m),
        with the virtual power ``-(spring + damper) d(stroke)/dt``: a suspension spring-damper
        along its stroke, a radial tyre force along the penetration. ``tag`` records both
        parts in :attr:`parts` as ``<tag>`` and ``<tag>.damper``.
        """
        gradient = ca.jacobian(stroke, self.q).T
        self.add_generalized_force(-spring * gradient, 'conservative', tag)
        self.add_generalized_force(-damper * gradient, 'dissipative',
                                   None if tag is None else f'{tag}.damper')

    # ---- energies and equations --------------------------------------------------------
    def kinetic_energy(self) -> SX:
        """T = sum 1/2 m vG.vG + 1/2 Omega.I Omega (J)."""
        t = ca.SX(0)
        for b in self.bodies:
            v = self.velocity(b.com)
            w_body = b.rot.T @ self.angular_velocity(b)
            t += 0.5 * b.mass * ca.dot(v, v) + 0.5 * ca.dot(w_body, b.inertia @ w_body)
        return t

    def mass_matrix(self) -> SX:
        """B(q) = d2T/dq'2, assembled from body Jacobians (symmetric by construction)."""
        n = self.q.numel()
        m = ca.SX.zeros(n, n)
        for b in self.bodies:
            jv = ca.jacobian(self.velocity(b.com), self.qd)
            jw = ca.jacobian(b.rot.T @ self.angular_velocity(b), self.qd)
            m += b.mass * (jv.T @ jv) + jw.T @ b.inertia @ jw
        return m

    def equations(self) -> tuple[SX, SX]:
        """Return (B, h) with B q'' = h, by virtual power (Kane's form of Lagrange's equations).

        For each body, v = Jv q' and Omega_b = Jw q' (body axes); their time derivatives are
        J q'' + (dJ/dt) q', with (dJ/dt) q' = d(J q')/dq q' by forward-mode AD. Then

            B = sum m Jv^T Jv + Jw^T I Jw
            h = Q - dV/dq - sum [m Jv^T (dJv/dt q') + Jw^T (I dJw/dt q' + Omega_b x I Omega_b)]

        which equals :meth:`lagrange_terms` identically (a test checks it) but costs a few
        forward sweeps over small expressions instead of differentiating B q' and T: the
        three-wheeler's h drops from ~72k to a fraction of the operations.
        """
        n = self.q.numel()
        m = ca.SX.zeros(n, n)
        h = self.Q - ca.gradient(self.potential, self.q)
        for b in self.bodies:
            # v = J q' with J = d(com)/dq: one Jacobian, not a forward sweep differentiated
            jv = ca.jacobian(b.com, self.q)
            v = jv @ self.qd
            w_body = b.rot.T @ self.angular_velocity(b)
            jw = ca.jacobian(w_body, self.qd)
            m += b.mass * (jv.T @ jv) + jw.T @ b.inertia @ jw
            bias_v = ca.jtimes(v, self.q, self.qd)
            bias_w = ca.jtimes(w_body, self.q, self.qd)
            # Euler's equations in the body's frame R, which turns at the frame rate: for a
            # wheel R does not spin, so the gyroscopic term uses R's rate, not the wheel's.
            w_frame = w_body if b.spin is None else b.rot.T @ self.frame_angular_velocity(b)
            h -= b.mass * (jv.T @ bias_v) + jw.T @ (
                b.inertia @ bias_w + ca.cross(w_frame, b.inertia @ w_body))
        return m, h

    def lagrange_terms(self) -> tuple[SX, SX]:
        """Return (B, h) with B q'' = h the unconstrained equations of motion.

        h = Q - dV/dq - (d/dq (B q')) q' + dT/dq, all by automatic differentiation.
        """
        b = self.mass_matrix()
        t = 0.5 * ca.dot(self.qd, b @ self.qd)
        p = b @ self.qd
        h = (self.Q - ca.gradient(self.potential, self.q)
             - ca.jtimes(p, self.q, self.qd) + ca.gradient(t, self.q))
        return b, h
