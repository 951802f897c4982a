# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The tyre model interface every tyre of the simulator implements (ISO-W axes, SI units).

Axes and signs (ISO 8855 / TYDEX W, docs/conventions.md):

* contact-point axes: x along the wheel heading (intersection of wheel plane and ground),
  z up (ground normal), y to the left;
* ``kappa`` longitudinal slip, ``kappa = -V_sx / |V_x|`` (> 0 driving, < 0 braking);
* ``alpha`` slip angle, ``tan(alpha) = V_sy / |V_x|`` (ISO 8855): a positive slip angle
  (contact moving to the left) gives a **negative** Fy, so the cornering stiffness
  ``dFy/dalpha`` is negative;
* ``gamma`` inclination (camber) angle: rotation of the wheel about the x axis, positive when
  the top of the wheel leans to the right (-y); the camber thrust points to the lean side,
  so positive gamma gives a negative Fy;
* ``fz`` >= 0 normal load (N); outputs ``fx, fy`` (N) and ``mz`` (aligning moment, positive
  counter-clockwise seen from above), ``mx`` (overturning), ``my`` (rolling resistance,
  negative when rolling forward) in N m, about the contact point.

The contact point is the one returned by :func:`mp3_sim.tyre.contact.toroidal_contact` with
the tyre's ``crown_radius``: for a toroidal (motorcycle) tyre it migrates across the tread by
``crown_radius * sin(gamma)``, so the lateral offset of the normal load is carried by the
geometry, not by ``mx``.

Every method works elementwise on floats, NumPy arrays (broadcasting) and CasADi SX/MX (one
implementation through :mod:`mp3_sim.symbolic`).
"""

from typing import Self

from mp3_sim.errors import InputError
from mp3_sim.symbolic import ops_for
from mp3_sim.tyre import relaxation
from mp3_sim.symbolic import Backend, Value

__all__ = ['TyreModel']


class TyreModel:
    """Base class: common attributes, load clamping, mirroring and the transient states.

    Attributes (SI): ``unloaded_radius`` (m), ``crown_radius`` (m, toroid cross-section
    radius, 0 = thin disc), ``width`` (m), ``radial_stiffness`` (N/m), ``radial_damping``
    (N s/m), ``fz_nominal`` (N), ``name``, ``path``, ``model`` (``'MF52'``, ``'MF61'``,
    ``'MF62'`` or ``'MF-MC'``), ``tyreside`` (side the data were measured on) and
    ``mirrored`` (True when used on the other side: Fy, Mz, Mx and the odd inputs are
    mirrored), ``transient`` (the file asks for relaxation), ``v_eps`` (m/s, smoothing of
    |V_x|), ``low_speed_damping`` (N s/m, k0 of :mod:`mp3_sim.tyre.relaxation`), ``v_low``
    (m/s).
    """

    model = 'abstract'
    v_eps = 0.1
    #: The load is clamped smoothly at FZ_MIN_REL * fz_nominal (width FZ_EPS_REL * fz_nominal).
    FZ_MIN_REL = 1e-3
    FZ_EPS_REL = 3e-4
    #: Relaxation lengths are floored smoothly at SIGMA_MIN (m, width SIGMA_EPS). Sharp's and
    #: the carcass laws shrink sigma with the load, so a wheel that lifts off would get
    #: sigma -> 0 and a relaxation rate |V|/sigma without bound: a stiff, RK4-unstable state
    #: for a tyre that carries no force. 3 cm keeps |V|/sigma <= 1700 1/s at 50 m/s (RK4 at
    #: 1 ms needs < 2800) and is below every working-load value of the shipped tyres
    #: (0.13-0.22 m at nominal load).
    SIGMA_MIN = 0.03
    SIGMA_EPS = 1e-4

    def __init__(self, *, name: str | None, path: str, unloaded_radius: float,
                 crown_radius: float, width: float, radial_stiffness: float,
                 radial_damping: float, fz_nominal: float, tyreside: str = 'SYMMETRIC',
                 transient: bool = True, low_speed_damping: float | None = None,
                 v_low: float = 1.0) -> None:
        self.name = name
        self.path = path
        self.unloaded_radius = float(unloaded_radius)
        self.crown_radius = float(crown_radius)
        self.width = float(width)
        self.radial_stiffness = float(radial_stiffness)
        self.radial_damping = float(radial_damping)
        self.fz_nominal = float(fz_nominal)
        self.tyreside = tyreside
        self.mirrored = False
        self.transient = bool(transient)
        self.v_low = float(v_low)
        if low_speed_damping is None:
            # Estimate when the file gives none: 0.002 s times the lateral carcass stiffness
            # K/sigma at Fz0 (about 200 N s/m for these tyres), of the order of TNO's DAMP_VLOW.
            ca, sa = self._slip_stiffness(self.fz_nominal, 0.0, ops_for(1.0))[1], \
                self._relaxation(self.fz_nominal, 0.0, 0.0, ops_for(1.0))[1]
            low_speed_damping = 0.002 * float(ca / sa)
        self.low_speed_damping = float(low_speed_damping)

    def __repr__(self) -> str:
        return f'<{type(self).__name__} {self.model} {self.name!r}>'

    # --- to be provided by the models (inputs already clamped and mirrored) --------------
    def _forces(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, vx: Value,
                ops: Backend) -> tuple[Value, Value, Value, Value, Value]:
        raise NotImplementedError

    def _pure(self, fz: Value, kappa: Value, alpha: Value, gamma: Value,
              ops: Backend) -> tuple[Value, Value]:
        raise NotImplementedError

    def _relaxation(self, fz: Value, vx: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        raise NotImplementedError

    def _twisting(self, fz: Value, kappa: Value, alpha: Value, gamma: Value,
                  ops: Backend) -> Value | None:
        """Camber (twisting) part of mz, ISO-W sign; None when the model does not split it."""
        return None

    def _slip_stiffness(self, fz: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        raise NotImplementedError

    def _pure_slip(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, vx: Value,
                   ops: Backend) -> tuple[Value, Value, Value]:
        # Models without a separate pure-slip moment: Mz0 is the moment at kappa = 0.
        fx0, fy0 = self._pure(fz, kappa, alpha, gamma, ops)
        mz0 = self._forces(fz, 0.0 * kappa, alpha, gamma, 10.0 if vx is None else vx, ops)[2]
        return fx0, fy0, mz0

    def at_pressure(self, pressure: float) -> Self:
        """Return the tyre at inflation pressure ``pressure`` (Pa); only MF 6.x has the terms."""
        raise InputError(f'{self.model} tyres have no inflation-pressure terms', self.path)

    # --- public interface ----------------------------------------------------------------
    def mirror(self, side: str) -> Self:
        """Mount the tyre on ``side`` ('left'/'right'); return self.

        The model is mirrored (Fy, Mz, Mx and the inputs alpha, gamma change sign) when the
        file's TYRESIDE is the other side; SYMMETRIC files are never mirrored.
        """
        side = side.upper()
        ts = str(self.tyreside).upper()
        self.mirrored = ts in ('LEFT', 'RIGHT') and side in ('LEFT', 'RIGHT') and side != ts
        return self

    def clamp_load(self, fz: Value, ops: Backend | None = None) -> Value:
        """Return the load clamped smoothly at a small positive value (N).

        ``0.5 (fz + f0 + sqrt((fz - f0)^2 + e^2))`` with ``f0 = FZ_MIN_REL * fz_nominal``
        and ``e = FZ_EPS_REL * fz_nominal``: C-infinity, equal to ``fz`` to a relative
        1e-7 at working loads, and ``f0`` when the tyre is off the ground.
        """
        ops = ops or ops_for(fz)
        return ops.smooth_max(fz, self.FZ_MIN_REL * self.fz_nominal,
                              self.FZ_EPS_REL * self.fz_nominal)

    def _load(self, fz: Value, ops: Backend, exact: bool) -> Value:
        # exact: the load as given (floored hard at FZ_MIN_REL Fz0), for tables of the formulas;
        # otherwise the smooth clamp that simulations and Jacobians need.
        if exact:
            return ops.fmax(fz, self.FZ_MIN_REL * self.fz_nominal)
        return self.clamp_load(fz, ops)

    def _odd(self, x: Value) -> Value:
        return -x if self.mirrored else x

    def forces(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, vx: Value = 10.0, *,
               exact_load: bool = False) -> tuple[Value, Value, Value, Value, Value]:
        """Return steady-state, combined-slip ``(fx, fy, mz, mx, my)`` (N, N, N m, N m, N m).

        ``fz`` (N) normal load, ``kappa`` (-) longitudinal slip, ``alpha`` (rad, ISO: > 0 gives
        fy < 0), ``gamma`` (rad, ISO inclination, > 0 = top leaning right), ``vx`` (m/s)
        forward speed of the contact (used by the speed-dependent terms only). ISO-W axes, see
        the module docstring. ``exact_load``: use ``fz`` as given (floored hard at
        ``FZ_MIN_REL fz_nominal``) instead of the smooth clamp (``clamp_load``).

        Examples
        --------
        Sharp's (1971) linear front tyre at its own load: the side force grows at the cornering
        stiffness C_f1 = 11174 N/rad (ISO sign: a positive slip angle gives a negative fy):

        >>> from mp3_sim.tyre import load_tyre
        >>> tyre = load_tyre('sharp1971_front')
        >>> fx, fy, mz, mx, my = tyre.forces(1005.3, 0.0, 1e-4, 0.0)
        >>> round(fy / 1e-4)
        -11174

        The same call on CasADi symbols gives an expression, here differentiated exactly:

        >>> import casadi as ca
        >>> alpha = ca.SX.sym('alpha')
        >>> fy = tyre.forces(1005.3, 0.0, alpha, 0.0)[1]
        >>> round(float(ca.Function('dfy', [alpha], [ca.jacobian(fy, alpha)])(0.0)), 6)
        -11174.0
        """
        ops = ops_for(fz, kappa, alpha, gamma, vx)
        fz = self._load(fz, ops, exact_load)
        fx, fy, mz, mx, my = self._forces(fz, kappa, self._odd(alpha), self._odd(gamma),
                                          vx, ops)
        return fx, self._odd(fy), self._odd(mz), self._odd(mx), my

    def twisting_moment(self, fz: Value, kappa: Value, alpha: Value, gamma: Value) -> Value | None:
        """Return the residual (camber, twisting) part of ``mz`` (N m, ISO-W), or None.

        The rest of ``mz`` (pneumatic trail times the side force) is the aligning moment.
        Arguments as :meth:`forces`; None when the model keeps ``mz`` in one piece.
        """
        ops = ops_for(fz, kappa, alpha, gamma)
        mzr = self._twisting(self.clamp_load(fz, ops), kappa, self._odd(alpha),
                             self._odd(gamma), ops)
        return None if mzr is None else self._odd(mzr)

    def pure_forces(self, fz: Value, kappa: Value, alpha: Value,
                    gamma: Value) -> tuple[Value, Value]:
        """Return the pure-slip forces ``(fx0(kappa), fy0(alpha, gamma))`` (N), ISO-W."""
        ops = ops_for(fz, kappa, alpha, gamma)
        fz = self.clamp_load(fz, ops)
        fx0, fy0 = self._pure(fz, kappa, self._odd(alpha), self._odd(gamma), ops)
        return fx0, self._odd(fy0)

    def pure_slip_forces(self, fz: Value, kappa: Value, alpha: Value, gamma: Value,
                         vx: Value = None, *,
                         exact_load: bool = False) -> tuple[Value, Value, Value]:
        """Return pure-slip ``(fx0, fy0, mz0)`` (N, N, N m), ISO-W: Fx0(kappa), Fy0 and Mz0(alpha).

        The Magic Formula's pure-slip functions (Pacejka 2012 eqs. 4.E9-4.E49): ``fx0`` ignores
        ``alpha``; ``fy0`` and ``mz0`` ignore ``kappa``. ``vx`` (m/s) enters only through the
        friction decay with slip speed (LMUV) of MF 6.x files; None = no decay. Arguments as in
        :meth:`forces`.
        """
        ops = ops_for(fz, kappa, alpha, gamma)
        fz = self._load(fz, ops, exact_load)
        fx0, fy0, mz0 = self._pure_slip(fz, kappa, self._odd(alpha), self._odd(gamma), vx, ops)
        return fx0, self._odd(fy0), self._odd(mz0)

    def relaxation_lengths(self, fz: Value, vx: Value, gamma: Value) -> tuple[Value, Value]:
        """Return ``(sigma_kappa, sigma_alpha)`` (m), the relaxation lengths at this state."""
        ops = ops_for(fz, vx, gamma)
        sk, sa = self._relaxation(self.clamp_load(fz, ops), vx, self._odd(gamma), ops)
        return (ops.smooth_max(sk, self.SIGMA_MIN, self.SIGMA_EPS),
                ops.smooth_max(sa, self.SIGMA_MIN, self.SIGMA_EPS))

    def slip_stiffnesses(self, fz: Value, gamma: Value = 0.0) -> tuple[Value, Value]:
        """Return ``(C_kappa, C_alpha)``: |dFx/dkappa| and |dFy/dalpha| at zero slip (N).

        Examples
        --------
        >>> from mp3_sim.tyre import load_tyre
        >>> tyre = load_tyre('sharp2004_front_120_70_ZR17_mf61.tir')
        >>> tyre.model, tyre.fz_nominal
        ('MF61', 1100.0)
        >>> [round(float(c)) for c in tyre.slip_stiffnesses(tyre.fz_nominal)]
        [28538, 16858]
        """
        ops = ops_for(fz, gamma)
        return self._slip_stiffness(self.clamp_load(fz, ops), self._odd(gamma), ops)

    def steady_slips(self, vsx: Value, vsy: Value, vx: Value) -> tuple[Value, Value]:
        """Return the steady-state ``(kappa, alpha)`` from slip velocities (smoothed |V_x|)."""
        ops = ops_for(vsx, vsy, vx)
        speed = relaxation.smoothed_speed(vx, self.v_eps, ops)
        return -vsx / speed, ops.atan(vsy / speed)

    def slip_state_rhs(self, state: Value, vsx: Value, vsy: Value, vx: Value, fz: Value,
                       gamma: Value) -> Value:
        """Return d(state)/dt for ``state = [u, v]``, the contact deflections (m).

        ``vsx, vsy`` (m/s) slip velocities of the contact point in ISO-W axes, ``vx`` (m/s)
        forward speed of the wheel centre along the heading, ``fz`` (N), ``gamma`` (rad).
        Equations in :mod:`mp3_sim.tyre.relaxation`; well posed at ``vx -> 0``. Returns a
        NumPy array of shape (2, ...) or a CasADi column.
        """
        ops = ops_for(state, vsx, vsy, vx, fz, gamma)
        sk, sa = self.relaxation_lengths(fz, vx, gamma)
        du, dv = relaxation.deflection_rhs(state[0], state[1], vsx, vsy, vx, sk, sa,
                                           self.v_eps, ops)
        return ops.vec(du, dv)

    def transient_slips(self, state: Value, vx: Value, fz: Value, gamma: Value, vsx: Value = None,
                        vsy: Value = None) -> tuple[Value, Value]:
        """Return ``(kappa_t, alpha_t)``, the slips to feed into :meth:`forces`.

        ``kappa' = u / sigma_kappa``, ``alpha' = atan(v / sigma_alpha)``. If the slip
        velocities ``vsx, vsy`` are given, the low-speed damping term of
        :mod:`mp3_sim.tyre.relaxation` is added (recommended whenever the vehicle can
        approach standstill; it vanishes above ``v_low``).
        """
        ops = ops_for(state, vx, fz, gamma, vsx, vsy)
        sk, sa = self.relaxation_lengths(fz, vx, gamma)
        kappa, alpha = relaxation.deflection_to_slips(state[0], state[1], sk, sa, ops)
        if vsx is not None or vsy is not None:
            ck, cal = self.slip_stiffnesses(fz, gamma)
            k = relaxation.low_speed_gain(vx, self.low_speed_damping, self.v_low, ops)
            if vsx is not None:
                kappa = kappa - k * vsx / ck
            if vsy is not None:
                alpha = alpha + k * vsy / cal
        return kappa, alpha

    def state_for_slips(self, kappa: Value, alpha: Value, fz: Value, vx: Value,
                        gamma: Value) -> Value:
        """Return the deflection state ``[u, v]`` (m) in equilibrium with the given slips."""
        ops = ops_for(kappa, alpha, fz, vx, gamma)
        sk, sa = self.relaxation_lengths(fz, vx, gamma)
        return ops.vec(kappa * sk, ops.tan(alpha) * sa)
