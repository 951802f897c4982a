# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Transient slip: first-order relaxation written as state equations (Pacejka 2012, ch. 7-8).

States are the longitudinal and lateral *deflections* ``u`` and ``v`` (m) of a massless
contact point connected to the wheel rim by the carcass (the "stretched string" lag):

    du/dt = -V_sx - |V_x|_s u / sigma_kappa            kappa' = u / sigma_kappa
    dv/dt =  V_sy - |V_x|_s v / sigma_alpha            alpha' = atan(v / sigma_alpha)

with ISO-W slip velocities ``V_sx`` (longitudinal, positive when the contact slides forward,
i.e. braking) and ``V_sy`` (lateral, positive to the left), so that in the steady state
``kappa' = -V_sx/|V_x|`` and ``tan alpha' = V_sy/|V_x|``, the ISO 8855 slips. Written with
deflections (not with the slips themselves) the equations stay well posed when V_x -> 0:
``|V_x|_s = sqrt(V_x^2 + v_eps^2)`` is a smoothed speed (>= v_eps), so the right-hand side
never divides by the speed, and at standstill the tyre becomes a spring of stiffness
``K / sigma`` (the carcass stiffness) that slowly creeps back.

Low-speed damping (Pacejka 2012 §8.6, "k_Vlow"): near standstill the spring above is
undamped, so the slips fed to the force model get an extra term proportional to the slip
velocity:

    kappa_t = kappa' - k_low(V_x) V_sx / C_kappa,     alpha_t = alpha' + k_low(V_x) V_sy / C_alpha

with ``k_low = k0 exp(-(V_x / v_low)^2)`` (N s/m) a smooth version of the book's raised
cosine that vanishes above ``v_low``; C_kappa, C_alpha are the slip stiffnesses (N per unit
slip). The extra force is then about ``-k_low V_s``: a viscous damper at the contact.

Distance travelled after a step in slip: ``alpha'(s) = alpha (1 - exp(-s / sigma))`` for a
constant sigma, i.e. 1 - 1/e of the final value after one relaxation length.
"""

from mp3_sim.symbolic import Backend, Value

__all__ = ['deflection_rhs', 'deflection_to_slips', 'low_speed_gain', 'smoothed_speed']


def smoothed_speed(vx: Value, v_eps: float, ops: Backend) -> Value:
    """Return |V_x| smoothed as sqrt(V_x^2 + v_eps^2) (m/s), never below ``v_eps``."""
    return ops.smooth_abs(vx, v_eps)


def deflection_rhs(u: Value, v: Value, vsx: Value, vsy: Value, vx: Value, sigma_kappa: Value,
                   sigma_alpha: Value, v_eps: float, ops: Backend) -> tuple[Value, Value]:
    """Return (du/dt, dv/dt) (m/s) of the contact deflections, see the module docstring."""
    speed = smoothed_speed(vx, v_eps, ops)
    return -vsx - speed * u / sigma_kappa, vsy - speed * v / sigma_alpha


def low_speed_gain(vx: Value, k0: Value, v_low: float, ops: Backend) -> Value:
    """Return the low-speed contact damping k_low(V_x) = k0 exp(-(V_x/v_low)^2) (N s/m)."""
    return k0 * ops.exp(-(vx / v_low) ** 2)


def deflection_to_slips(u: Value, v: Value, sigma_kappa: Value, sigma_alpha: Value,
                        ops: Backend) -> tuple[Value, Value]:
    """Return the relaxed slips (kappa', alpha') from the deflections (u, v)."""
    return u / sigma_kappa, ops.atan(v / sigma_alpha)
