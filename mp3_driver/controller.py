# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The paper's virtual driver: steering torque and drive force that hold a speed and a path.

No rclpy here: the ROS driver node wraps :class:`VirtualDriver` (contract below, fixed):

    drv = VirtualDriver(model, speed=10.0, radius=math.inf, gains=None)
    drv.set_target(speed=None, radius=None, acceleration=None)
    tau, force = drv.command(t, pose, x)    # N m, N; always finite and saturated
    drv.reset()
    drv.hold()                              # a pause: the next call integrates nothing

Path: the straight line y = 0 heading +x (radius inf), or the circle of radius |R| centred at
(0, R), so that a vehicle at the origin heading +x is on it (R > 0 a left turn, R < 0 right).
Signs (README): positive roll leans right, positive steer (and steering torque) turns left;
a left turn has positive yaw rate and negative roll.

Design (cascade, outer loops slower than inner ones):

1. Path -> curvature. Lateral offset e (m, positive to the left of the path) and course
   error h (rad: the direction of the rear contact's velocity, heading plus sideslip
   ``atan2(v, u)``, against the path's tangent) give the commanded curvature
   ``k = k_path - 2 h / L - e / L^2`` with a preview length ``L = max(T v, L_min)``: the
   kinematics e' = v h, h' = v (k - k_path) then close with a double pole at -v / L, i.e.
   a critically damped path loop of time constant T, whatever the speed. It is the course
   and not the heading that makes e' = v h exact: in a steady turn the rear contact slips
   sideways (v != 0), and a loop on the heading would settle where ``2 h / L`` balances
   that slip angle, off the circle (+1.6 % on 20 m at 10 m/s).
2. Curvature -> roll. Yaw-rate target r* = v k; the steady-turn relation of a point mass,
   ``tan(phi) = -v r* / g``, gives the roll reference, and an integral of the yaw-rate error
   (scaled by v / g, the local slope of that relation) absorbs what the point-mass relation
   misses (mass centre off the contact line, gyroscopic and tyre moments: up to ~3 deg at
   R = 13 m), so the radius is tracked without steady error. The roll reference is rate
   limited (``max_roll_rate``) from the measured roll on the first call after a reset: a
   step to the turn's roll (0.47 rad on 20 m at 10 m/s) saturates the steering torque and
   excites the lightly damped steering-head wobble of the compliant full models (frame
   twist) past the steering lock; 1.2 rad/s is fast enough that the roll loop (time
   constant kd / kp ~ 0.5 s) does not drift far off the circle while rolling in.
3. Roll -> steering torque. ``tau = tau_ff - kp (phi - phi*) - ki int(phi - phi*) - kd phi'
   - cs delta'``. The integral holds the steady steering torque of a turn (tens of N m)
   without a standing roll error; ``tau_ff`` is the trim torque when one is given
   (:meth:`set_feedforward`), else 0. The gains are scheduled with speed (table
   :data:`SCHEDULE`, linear interpolation, held constant outside 3-40 m/s). They were chosen
   on the exact linearizations of straight running of mp3 and scooter_2w, simplified and
   full, at 3, 5, 8, 12, 20, 30 and 40 m/s: at each speed, the gains that maximise the
   stability margin of the closed loop over all four models at once, with the slow modes
   damped (zeta >= 0.2 where reachable). Low speed needs heavy roll-rate damping (capsize
   and weave are unstable open loop); high speed needs light gains (the loop would
   otherwise destabilise weave / wobble).
4. Speed -> drive force. ``F = F_ff + m (kv (v* - v) + kiv int(v* - v))`` with the
   feed-forward ``F_ff = 1/2 rho CdA v*^2 + crr m g + m a*``: aerodynamic drag, rolling
   resistance and the ramp's inertia; the integral picks up the turning losses (tyre slip:
   in a 13 m turn at 8 m/s the drive force is ~6x the straight-running value). The speed
   reference ramps at ``acceleration`` (m/s^2) when one is set (the quasi-steady method),
   else it steps.

Every integrator is clamped (anti-windup) and both outputs are saturated, so the driver
never commands a non-finite or absurd input; non-finite targets raise InputError.
"""

import math
from collections.abc import Mapping, Sequence
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_sim.errors import InputError


class DriverModel(Protocol):
    """What the driver reads of its model; :class:`mp3_sim.model.Model` is one.

    A protocol rather than an import of ``Model``: an import, even a type-checking one, is an
    arrow of the import graph, and ``mp3_sim.model`` reaches ``ament_index_python`` through
    ``mp3_sim.paths`` (issue 22), which the contracts forbid to ``mp3_driver``.
    """

    state_names: list[str]      #: state order (names of :attr:`mp3_sim.model.Model.state_names`)
    vehicle: Any                #: the :class:`mp3_sim.vehicle_params.Vehicle` it was built from

#: Gain schedule against speed (m/s): kp (N m/rad), kd (N m s/rad), cs (N m s/rad on the
#: steer rate). See the module docstring for how the numbers were chosen.
SCHEDULE = {
    'speed': (3.0, 5.0, 8.0, 12.0, 20.0, 30.0, 40.0),
    'kp': (400.0, 400.0, 400.0, 400.0, 200.0, 67.0, 60.0),
    'kd': (300.0, 183.0, 150.0, 220.0, 50.0, 3.3, 1.0),
    'cs': (15.0, 12.0, 8.0, 4.0, 2.0, 1.0, 0.5),
}

#: Scalar gains and limits (SI units); any of them can be overridden with ``gains={...}``.
DEFAULTS = {
    'ki_roll': 0.3,         # integral of roll error, as a fraction of kp (1/s)
    'preview_time': 1.2,    # T (s): time constant of the path loop
    'preview_min': 3.0,     # L_min (m): keeps the path loop gentle at walking speed
    'sideslip_time': 2.0,   # low-pass time constant of the sideslip in the course (s)
    'sideslip_band': 0.5,   # |lateral offset| (m) within which the course is steered
    'ki_yaw': 0.3,          # integral of yaw-rate error -> roll reference (1/s), times v/g
    'kv': 1.5,              # speed error -> acceleration (1/s)
    'kiv': 0.4,             # integral of speed error -> acceleration (1/s^2)
    'crr': 0.012,           # rolling-resistance coefficient for the feed-forward (-)
    'max_torque': 200.0,    # |steering torque| limit (N m)
    'max_force_g': 0.8,     # |drive force| limit as a fraction of the weight (-)
    'max_roll_ref': 0.9,    # |roll reference| limit (rad)
    'max_roll_rate': 1.2,   # |rate of the roll reference| limit (rad/s)
    'max_lat_acc_g': 1.0,   # |v^2 k| limit on the commanded curvature, in g (-)
    'max_speed': 60.0,      # speed targets are clamped to [0, max_speed] (m/s)
    'min_radius': 2.0,      # |R| targets below this are clamped to it (m)
    'max_dt': 0.05,         # longer gaps between calls are integrated as this (s)
}


#: Largest lean of the MP3 (rad): 40 deg, Piaggio's launch claim (quoted by newatlas.com, 2006,
#: and popsci.com, 2007). The point-mass turn needs tan(roll) = v^2 / (g R).
MAX_LEAN = math.radians(40.0)


def lean_limited_speed(radius: float, gravity: float = 9.81, max_lean: float = MAX_LEAN) -> float:
    """Highest speed (m/s) at which a turn of ``radius`` (m) needs at most ``max_lean`` (rad).

    Point-mass steady turn: v^2 / (g |R|) = tan(roll). ``inf`` for straight running.

    Examples
    --------
    At 45 deg, v^2 = g R: a 10 m turn at g = 9.81 m/s^2 allows sqrt(98.1) = 9.9 m/s:

    >>> import math
    >>> round(lean_limited_speed(10.0, max_lean=math.radians(45.0)), 6)
    9.904544
    >>> lean_limited_speed(math.inf)
    inf
    """
    if math.isinf(radius):
        return math.inf
    return math.sqrt(gravity * abs(radius) * math.tan(max_lean))


def _wrap(a: float) -> float:
    """Angle wrapped to (-pi, pi] (rad)."""
    return math.atan2(math.sin(a), math.cos(a))


def _finite(x: Any, default: float = 0.0) -> float:
    x = float(x)
    return x if math.isfinite(x) else default


class VirtualDriver:
    """Closed-loop rider: steering torque (N m) and drive force (N) for a speed and a path.

    ``model``: a :class:`mp3_sim.model.Model` (state names and vehicle data are read from
    it). ``speed``: target speed (m/s, of the rear contact point). ``radius``: path radius
    (m; inf straight, R > 0 left, R < 0 right). ``gains``: optional dict overriding
    :data:`DEFAULTS` and/or the schedule columns ``kp``, ``kd``, ``cs`` (a number fixes that
    gain at every speed).
    """

    # set by reset(): None until the first command after it
    acceleration: float | None
    _t_prev: float | None
    _v_ref: float | None
    _phi_ref: float | None
    last: dict[str, float]

    def __init__(self, model: DriverModel, speed: float = 10.0, radius: float = math.inf, *,
                 gains: Mapping[str, float] | None = None) -> None:
        """Read the model's indices and vehicle data, set the targets, reset the loops."""
        self.model = model
        self.gains = dict(DEFAULTS)
        self.schedule = {k: np.asarray(v, float) for k, v in SCHEDULE.items()}
        for key, val in (gains or {}).items():
            if key in ('kp', 'kd', 'cs'):
                self.schedule[key] = np.full(len(self.schedule['speed']), float(val))
            elif key in self.gains:
                self.gains[key] = float(val)
            else:
                raise InputError(f'gains: unknown key {key!r}; known: '
                                 f'{", ".join(sorted(list(self.gains) + ["kp", "kd", "cs"]))}')
        names = model.state_names
        self._i = {n: names.index(n) for n in ('phi', 'phi_dot', 'u', 'v', 'r')}
        self._i_ddot = names.index('delta_dot') if 'delta_dot' in names else None
        veh = model.vehicle
        self.mass = float(veh.total_mass())
        self.g = float(veh.get('gravity'))
        rho = float(veh.get('aero.rho', 1.225)) if hasattr(veh, 'get') else 1.225
        cda = float(veh.get('aero.cd_area', 0.0)) if veh.has('aero.cd_area') else 0.0
        self._drag = 0.5 * rho * cda                 # N / (m/s)^2
        self.target_speed = 0.0
        self.radius = math.inf
        self.acceleration = None
        self.ff_torque = 0.0
        self.set_target(speed=speed, radius=radius)
        self.reset()

    # ---- targets -------------------------------------------------------------------
    def set_target(self, speed: float | None = None, radius: float | None = None, *,
                   acceleration: float | None = None) -> None:
        """Change the target speed (m/s), path radius (m) and/or ramp acceleration (m/s^2).

        ``acceleration`` > 0 makes the speed reference ramp towards the target at that rate
        (the quasi-steady method); 0 or None steps it. Targets are clamped to the driver's
        range (speed 0 .. max_speed, |radius| >= min_radius); non-finite ones raise
        InputError (inf is a valid radius: straight running).
        """
        if speed is not None:
            speed = float(speed)
            if not math.isfinite(speed):
                raise InputError(f'speed target {speed!r}: a finite speed in m/s')
            self.target_speed = min(max(speed, 0.0), self.gains['max_speed'])
        if radius is not None:
            radius = float(radius)
            if math.isnan(radius) or radius == 0.0:
                raise InputError(f'radius target {radius!r}: |R| > 0 m, or inf (straight)')
            if not math.isinf(radius):
                radius = math.copysign(max(abs(radius), self.gains['min_radius']), radius)
            else:
                radius = math.inf
            self.radius = radius
        if acceleration is not None:
            acceleration = float(acceleration)
            if not math.isfinite(acceleration):
                raise InputError(f'acceleration {acceleration!r}: a finite m/s^2')
            self.acceleration = abs(acceleration) if acceleration != 0 else None

    def set_feedforward(self, torque: float = 0.0) -> None:
        """Steering-torque feed-forward (N m), e.g. the trim's ``u[0]`` for the target turn.

        Optional: the roll integral finds the steady torque by itself; the feed-forward only
        shortens the transient.
        """
        self.ff_torque = _finite(torque)

    def hold(self) -> None:
        """Forget the time of the last call, so the next one integrates nothing (a pause)."""
        self._t_prev = None

    def reset(self) -> None:
        """Clear the integrators and the speed ramp (the next call starts afresh)."""
        self._t_prev = None
        self._v_ref = None
        self._int_roll = 0.0
        self._phi_ref = None
        self._int_yaw = 0.0
        self._int_speed = 0.0
        self._beta: float | None = None
        self.last_acceleration = 0.0     # the speed reference's ramp rate (m/s^2)
        self.last = {}

    # ---- helpers ---------------------------------------------------------------------
    def scheduled(self, speed: float) -> tuple[float, ...]:
        """Return (kp, kd, cs) at ``speed`` (m/s) from the schedule (linear interpolation)."""
        s = self.schedule
        v = min(max(speed, s['speed'][0]), s['speed'][-1])
        return tuple(float(np.interp(v, s['speed'], s[k])) for k in ('kp', 'kd', 'cs'))

    def path_error(self, pose: Sequence[float]) -> tuple[float, float, float]:
        """Return (lateral offset e (m, + left of the path), angle error (rad), curvature).

        ``pose`` = (x, y, angle): the angle error is that of ``pose[2]`` (the course, in
        :meth:`command`) against the path's tangent.
        """
        px, py, psi = (float(c) for c in pose[:3])
        if math.isinf(self.radius):
            return py, _wrap(psi), 0.0
        r = self.radius
        d = math.hypot(px, py - r)
        sgn = 1.0 if r > 0 else -1.0
        # tangent direction of travel: counter-clockwise about the centre for a left turn
        theta = math.atan2(py - r, px)
        psi_path = theta + sgn * 0.5 * math.pi
        return sgn * (abs(r) - d), _wrap(psi - psi_path), 1.0 / r

    # ---- the control law -------------------------------------------------------------
    def command(self, t: float, pose: Sequence[float] | NDArray[np.float64],
                x: ArrayLike) -> tuple[float, float]:
        """Return (steering torque N m, drive force N) for time ``t`` (s), ``pose`` and state.

        ``pose`` = (x, y, psi) of the rear contact (m, m, rad); ``x`` = model state vector.
        Integrators advance by the time since the previous call (0 on the first call, at most
        ``max_dt``). The outputs are always finite and saturated; a non-finite state gives
        the feed-forward only.
        """
        gn = self.gains
        t = _finite(t, 0.0 if self._t_prev is None else self._t_prev)
        dt = 0.0 if self._t_prev is None else min(max(t - self._t_prev, 0.0), gn['max_dt'])
        self._t_prev = t
        x = np.asarray(x, float)
        i = self._i
        vals = [x[i['phi']], x[i['phi_dot']], x[i['u']], x[i['v']], x[i['r']]]
        ddot = x[self._i_ddot] if self._i_ddot is not None else 0.0
        pose = [float(c) for c in pose[:3]]
        if not (all(math.isfinite(c) for c in vals + pose) and math.isfinite(ddot)):
            return self._saturate(self.ff_torque, 0.0)
        phi, phid, u, v_lat, r = vals
        speed = math.hypot(u, v_lat)
        v_ref, a_ref = self._speed_reference(speed, dt)
        # the path loop steers the course (the velocity's direction), not the heading
        course = pose[2] + self._sideslip(u, v_lat, speed, dt)
        e, h, k_cmd = self._curvature_command((pose[0], pose[1], course), speed)
        r_cmd = speed * k_cmd
        phi_ref = self._roll_reference(speed, r_cmd, r, dt, phi)
        tau = self._steering_torque(speed, phi - phi_ref, phid, ddot, dt)
        force = self._drive_force(speed, v_ref, a_ref, dt)
        self.last_acceleration = a_ref
        self.last = {'speed_ref': v_ref, 'lateral_error': e, 'heading_error': h,
                     'curvature_cmd': k_cmd, 'yaw_rate_cmd': r_cmd, 'roll_ref': phi_ref}
        return self._saturate(tau, force)

    def _sideslip(self, u: float, v_lat: float, speed: float, dt: float) -> float:
        """Sideslip of the rear contact, atan2(v, u) (rad), low-passed (``sideslip_time``).

        The path loop needs its steady part (the slip of a turn); the raw value also carries
        the steer and tyre oscillations, which the loop would feed back into the steering.
        It is taken in once the vehicle is within ``sideslip_band`` of the path (0 before):
        entering a turn from straight running, the compliant full models are on the edge of
        a steer oscillation past the lock, and the entry stays the heading loop's.
        """
        near = abs(self.last.get('lateral_error', math.inf)) < self.gains['sideslip_band']
        raw = math.atan2(v_lat, u) if speed > 0.1 and near else 0.0
        if self._beta is None:
            self._beta = 0.0
        else:
            self._beta += (raw - self._beta) * min(1.0, dt / self.gains['sideslip_time'])
        return self._beta

    def _speed_reference(self, speed: float, dt: float) -> tuple[float, float]:
        """Advance the speed reference (a ramp or a step); return (v_ref m/s, a_ref m/s^2)."""
        if self._v_ref is None:
            self._v_ref = speed if self.acceleration else self.target_speed
        a_ref = 0.0
        if self.acceleration:
            step = self.acceleration * dt
            dv = self.target_speed - self._v_ref
            if abs(dv) > step:
                a_ref = math.copysign(self.acceleration, dv)
                self._v_ref += math.copysign(step, dv)
            else:
                self._v_ref = self.target_speed
        else:
            self._v_ref = self.target_speed
        return self._v_ref, a_ref

    def _curvature_command(self, pose: Sequence[float],
                           speed: float) -> tuple[float, float, float]:
        """Loop 1, path -> curvature: (lateral error m, heading error rad, curvature 1/m)."""
        gn = self.gains
        e, h, k_path = self.path_error(pose)
        v_ctl = max(speed, 0.5)
        preview = max(gn['preview_time'] * v_ctl, gn['preview_min'])     # m
        k_cmd = k_path - 2.0 * h / preview - e / preview ** 2
        k_max = gn['max_lat_acc_g'] * self.g / v_ctl ** 2
        k_max = min(k_max, 1.0 / gn['min_radius'])
        return e, h, min(max(k_cmd, -k_max), k_max)

    def _roll_reference(self, speed: float, r_cmd: float, r: float, dt: float,
                        roll: float) -> float:
        """Loop 2, curvature -> roll reference (rad): point-mass relation + yaw-rate integral.

        ``roll`` (rad): the measured roll, where the rate-limited reference starts after a
        :meth:`reset` (not at the target: that step is what the rate limit is there to stop).
        """
        gn = self.gains
        if self._phi_ref is None:
            self._phi_ref = min(max(roll, -gn['max_roll_ref']), gn['max_roll_ref'])
        v_ctl = max(speed, 0.5)
        lim_yaw = 0.5 * gn['max_roll_ref'] * self.g / v_ctl   # integral clamp (rad)
        int_yaw = self._int_yaw
        self._int_yaw = min(max(self._int_yaw + dt * (r_cmd - r), -lim_yaw), lim_yaw)
        phi_ref = -math.atan(speed * r_cmd / self.g) \
            - gn['ki_yaw'] * v_ctl / self.g * self._int_yaw
        phi_ref = min(max(phi_ref, -gn['max_roll_ref']), gn['max_roll_ref'])
        # rate limit: entering a turn from upright asks for a step in roll, which would
        # saturate the torque and, at speed, throw the vehicle over
        step = gn['max_roll_rate'] * dt
        limited = min(max(phi_ref, self._phi_ref - step), self._phi_ref + step)
        if limited != phi_ref:
            self._int_yaw = int_yaw       # no wind-up while the rate limit acts
        phi_ref = limited
        self._phi_ref = phi_ref
        return phi_ref

    def _steering_torque(self, speed: float, roll_error: float, roll_rate: float,
                         steer_rate: float, dt: float) -> float:
        """Loop 3, roll -> steering torque (N m, before saturation)."""
        kp, kd, cs = self.scheduled(speed)
        ki = self.gains['ki_roll'] * kp
        lim_roll = self.gains['max_torque'] / max(ki, 1e-9)     # integral clamp (rad s)
        self._int_roll = min(max(self._int_roll + dt * roll_error, -lim_roll), lim_roll)
        return (self.ff_torque - kp * roll_error - ki * self._int_roll - kd * roll_rate
                - cs * steer_rate)

    def _drive_force(self, speed: float, v_ref: float, a_ref: float, dt: float) -> float:
        """Loop 4, speed -> drive force (N, before saturation): feed-forward + PI."""
        gn = self.gains
        ev = v_ref - speed
        lim_v = gn['max_force_g'] * self.g / max(gn['kiv'], 1e-9)
        self._int_speed = min(max(self._int_speed + dt * ev, -lim_v), lim_v)
        f_ff = self._drag * v_ref ** 2 + gn['crr'] * self.mass * self.g + self.mass * a_ref
        return f_ff + self.mass * (gn['kv'] * ev + gn['kiv'] * self._int_speed)

    def _saturate(self, tau: float, force: float) -> tuple[float, float]:
        tmax = self.gains['max_torque']
        fmax = self.gains['max_force_g'] * self.mass * self.g
        tau = min(max(_finite(tau), -tmax), tmax)
        force = min(max(_finite(force), -fmax), fmax)
        return tau, force
