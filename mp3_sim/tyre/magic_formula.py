# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Magic Formula 5.2 (PAC2002), 6.1 and 6.2 from a ``.tir`` file: steady state and relaxation.

Equations as restated in ``docs/magic_formula.md`` §2 from Pacejka, *Tire and
Vehicle Dynamics* 3rd ed. (2012) §4.3.2 (MF 6.1, eqs. 4.E1-4.E78) and the 2nd ed. (2006) /
MF-Tyre PAC2002 manual (MF 5.2); no turn slip (all zeta_i = 1), forward rolling (sgn Vcx = 1).

The coefficient files are in ISO-W with the ISO slip angle: for an ordinary file PKY1 < 0, so a
positive alpha gives a negative Fy, and the camber thrust for PKY6 < 0 (MF 6.x) or PVY3 < 0
(MF 5.2) points to the lean side. No sign is changed on the way in or out.

Where this implementation deliberately departs from the book (each to keep the function smooth
or finite, never active for ordinary files):

* the sign of the equivalent slips of the combined-slip aligning moment,
  ``alpha_eq = sqrt(alpha^2 + (Kxk/Kya)^2 kappa^2) sgn(alpha)``, which jumps at alpha = 0 when
  kappa != 0, is written ``alpha sqrt(1 + (Kxk kappa / Kya)^2 / (alpha^2 + EQ_EPS^2))``: equal
  to the book for |alpha| >> EQ_EPS (0.01 rad) and exactly alpha at kappa = 0;
* the curvature factors E are limited to <= 1 as in the TNO manual, the peak factors D are kept
  >= 1e-3 Fz so that camber up to 0.8 rad with a large PDY3 cannot flip the force.
* ``F'_y`` in ``Mz = -t F'_y + Mzr + s Fx`` is ``Fy - SVyk`` (the kappa-induced ply-steer side
  force removed), for every version.

MF 6.1 and 6.2 share the steady-state equations here (their differences are in turn slip, the
effective rolling radius and the contact-patch model, none of which is used).

Pure slip (Pacejka 2012 eqs. 4.E1-4.E49, :meth:`MagicFormulaTyre.pure_slip_forces`): Fx0(kappa),
Fy0(alpha, gamma) and Mz0 = -t0 Fy0 + Mzr0, with the pressure terms PPX*/PPY*/PPZ* (``dpi`` from
``[OPERATING_CONDITIONS] INFLPRES`` against ``NOMPRES``, or a pressure given to
:meth:`MagicFormulaTyre.at_pressure`), every lambda scaling factor, and the friction decay with
slip speed ``LMUX* = LMUX / (1 + LMUV V_s / LONGVL)`` (4.E7; ``V_s = |V_x| sqrt(kappa^2 +
tan^2 alpha)``, only when LMUV != 0 and a speed is given) with ``LMU' = 10 LMU* / (1 + 9 LMU*)``
(4.E8). The epsilons of 4.E16/4.E26/4.E39 are left out: with positive peak factors they change
nothing measurable. ``test/test_tyre_mf61_reference.py`` checks all of this against a separate
transcription of the equations to 1e-9 Fz.

Relaxation lengths: MF 5.2 from PTX1-3 / PTY1-2; MF 6.x from the carcass stiffnesses of
``[STRUCTURAL]`` (``sigma_kappa = Kxk / C_Fx``, ``sigma_alpha = |Kya| / C_Fy``).

Crown radius: the extension key ``[DIMENSION] CROWN_RADIUS`` (m) if present; otherwise, for a
motorcycle MF 6.x file with ``[VERTICAL] MC_CONTOUR_A/B``, the crown curvature radius of that
ellipse taken as semi-axes ``A WIDTH / 2`` (lateral) and ``B`` x section height
(``ASPECT_RATIO WIDTH``): ``(A WIDTH/2)^2 / (B ASPECT_RATIO WIDTH)`` - our reading, the TNO
definition of MC_CONTOUR is not public; otherwise 0 (thin disc, car tyre).
"""

import copy
import math
from typing import Any
from collections.abc import Mapping

from mp3_sim.errors import InputError
from mp3_sim.tyre.base import TyreModel
from mp3_sim.symbolic import Backend, Value
from mp3_sim.tyre.tir import TirFile

__all__ = ['MagicFormulaTyre', 'FITTYP_VERSIONS', 'SCALING_KEYS']

# FITTYP -> version. 6 and 21 are old PAC2002 / MF-Tyre 5.x codes read as 5.2 by common readers.
FITTYP_VERSIONS = {6: 'MF52', 21: 'MF52', 52: 'MF52', 61: 'MF61', 62: 'MF62'}
# Multiplicative scaling factors (default 1). LMUV is not one: it is the rate of the friction
# decay with slip speed (4.E7) and defaults to 0, no decay.
SCALING_KEYS = ('LFZO LCX LMUX LEX LKX LHX LVX LCY LMUY LEY LKY LHY LVY LTR LRES LXAL LYKA '
                'LVYKA LS LKYC LKZC LVMX LMX LMY LMP LGAX LGAY LGAZ LSGKP LSGAL LGYR '
                'LCZ').split()
EQ_EPS = 0.01
_REQUIRED = ('UNLOADED_RADIUS', 'FNOMIN', 'PCX1', 'PDX1', 'PKX1', 'PCY1', 'PDY1', 'PKY1',
             'PKY2', 'QBZ1', 'QCZ1', 'QDZ1')


def version_of(tir: TirFile) -> str:
    """Return 'MF52' | 'MF61' | 'MF62' from FITTYP (or PROPERTY_FILE_FORMAT); InputError."""
    if tir.has('FITTYP'):
        raw = tir.get('FITTYP')
        code = None
        if isinstance(raw, float) and raw == int(raw):
            code = int(raw)
        elif isinstance(raw, str) and raw.upper() in ('PAC2002', 'MF_05', 'MF52'):
            code = 52
        if code not in FITTYP_VERSIONS:
            raise InputError(f'unknown FITTYP {raw!r} (accepted: 6, 21, 52 = MF 5.2, '
                             f'61 = MF 6.1, 62 = MF 6.2)', tir.where('FITTYP'))
        return FITTYP_VERSIONS[code]
    fmt = tir.get('PROPERTY_FILE_FORMAT')
    if isinstance(fmt, str) and fmt.upper() in ('PAC2002', 'MF_05'):
        return 'MF52'
    raise InputError('missing key FITTYP', tir.path)


class MagicFormulaTyre(TyreModel):
    """A Magic Formula 5.2 / 6.1 / 6.2 tyre read from a ``.tir`` file (see module docstring).

    ``p`` holds every coefficient as a float (absent coefficients 0, absent scaling factors
    1, LMUV 0). ``use_mode`` follows USE_MODE: units digit 0 no forces, 1 Fx only, 2
    Fy/Mx/My/Mz only, 3 pure slip (uncombined), 4 combined (5, combined with turn slip, is read
    as 4); tens digit >= 1 = transient (relaxation) requested. :meth:`pure_slip_forces`
    ignores USE_MODE.
    """

    def __init__(self, tir: TirFile, name: str | None = None) -> None:
        self.tir = tir
        self.version = version_of(tir)
        self.model = self.version
        tir.require(*_REQUIRED)
        vals = tir.values()
        p = {}
        for key, value in vals.items():
            if isinstance(value, float):
                p[key] = value
        for key in SCALING_KEYS:
            p.setdefault(key, 1.0)
        p.setdefault('LMUV', 0.0)
        self._check_numbers(tir)
        self.p = p
        mode = p.get('USE_MODE', 4.0)
        if mode != int(mode) or mode < 0 or int(mode) % 10 > 5:
            raise InputError(f'USE_MODE {mode:g} not supported (accepted: an integer whose '
                             'units digit is 0-5)', tir.where('USE_MODE'))
        # Units digit 5 (combined slip with turn slip) is evaluated as 4: no turn slip here.
        mode = int(mode) - (1 if int(mode) % 10 == 5 else 0)
        self.use_mode = mode
        r0 = p['UNLOADED_RADIUS']
        fz0 = p['FNOMIN']
        if r0 <= 0 or fz0 <= 0:
            key = 'UNLOADED_RADIUS' if r0 <= 0 else 'FNOMIN'
            raise InputError(f'{key} must be > 0', tir.where(key))
        if self.version != 'MF52':
            p.setdefault('NOMPRES', p.get('INFLPRES', 2e5) or 2e5)
            p.setdefault('INFLPRES', p['NOMPRES'])
        crown = self._crown_radius(p)
        width = p.get('WIDTH', 0.0)
        side = tir.get('TYRESIDE', 'SYMMETRIC')
        side = side.upper() if isinstance(side, str) else 'SYMMETRIC'
        if side not in ('LEFT', 'RIGHT', 'SYMMETRIC'):
            raise InputError(f"TYRESIDE {side!r} (accepted: 'LEFT', 'RIGHT')",
                             tir.where('TYRESIDE'))
        k0 = None
        if 'DAMP_VLOW' in p and 'LATERAL_STIFFNESS' in p and p['DAMP_VLOW'] > 0:
            k0 = p['DAMP_VLOW'] * p['LATERAL_STIFFNESS']
        super().__init__(
            name=name or tir.path, path=tir.path, unloaded_radius=r0, crown_radius=crown,
            width=width, radial_stiffness=p.get('VERTICAL_STIFFNESS', 2e5),
            radial_damping=p.get('VERTICAL_DAMPING', 50.0), fz_nominal=fz0, tyreside=side,
            transient=(mode // 10) % 10 >= 1, low_speed_damping=k0,
            v_low=p.get('VXLOW', 1.0) or 1.0)

    @staticmethod
    def _check_numbers(tir: TirFile) -> None:
        for sec_name, sec in tir.sections.items():
            if sec_name in ('MDI_HEADER', 'UNITS', 'MODEL'):
                continue
            for key, value in sec.items():
                if isinstance(value, str) and not key.startswith(('FILE', 'FUNCTION')):
                    raise InputError(f'bad number {value!r} for {key}', tir.where(key, sec_name))

    @staticmethod
    def _crown_radius(p: Mapping[str, float]) -> float:
        if 'CROWN_RADIUS' in p:
            return p['CROWN_RADIUS']
        a, b = p.get('MC_CONTOUR_A', 0.0), p.get('MC_CONTOUR_B', 0.0)
        w, ar = p.get('WIDTH', 0.0), p.get('ASPECT_RATIO', 0.0)
        if a > 0 and b > 0 and w > 0 and ar > 0:
            return (a * w / 2) ** 2 / (b * ar * w)
        return 0.0

    # --- shared pieces ------------------------------------------------------------------
    def _common(self, fz: Value, ops: Backend) -> Any:
        p = self.p
        fz0p = p['LFZO'] * p['FNOMIN']
        dfz = (fz - fz0p) / fz0p
        if self.version == 'MF52' or p['NOMPRES'] <= 0:
            dpi = 0.0      # MF 5.2 has no pressure terms; NOMPRES = 0 switches them off
        else:
            dpi = (p['INFLPRES'] - p['NOMPRES']) / p['NOMPRES']
        return fz0p, dfz, dpi

    @staticmethod
    def _mf(b: Value, c: Value, d: Value, e: Value, x: Value, ops: Backend) -> Any:
        bx = b * x
        return d * ops.sin(c * ops.atan(bx - e * (bx - ops.atan(bx))))

    def _lmu(self, key: str, vs: Value = None) -> Any:
        # LMU* (4.E7, decay with the slip speed vs when LMUV != 0) and LMU' (4.E8, A_mu = 10).
        lm = self.p[key]
        if self.p.get('LMUV', 0.0) and vs is not None:
            lm = lm / (1.0 + self.p['LMUV'] * vs / (self.p.get('LONGVL') or 16.7))
        return lm, 10.0 * lm / (1.0 + 9.0 * lm)

    def _slip_speed(self, kappa: Value, alpha: Value, vx: Value, ops: Backend) -> Any:
        """Return V_s (m/s) for the LMUV decay, or None when the file has no decay (LMUV 0)."""
        if self.version == 'MF52' or not self.p.get('LMUV', 0.0) or vx is None:
            return None
        # |Vx| exact (not smoothed): the book's V_s; the 1e-16 keeps sqrt differentiable at 0.
        return ops.fabs(vx) * ops.sqrt(kappa * kappa + ops.tan(alpha) ** 2 + 1e-16)

    def _fx0(self, fz: Value, kappa: Value, gamma: Value, ops: Backend, vs: Value = None) -> Any:
        p, v52 = self.p, self.version == 'MF52'
        fz0p, dfz, dpi = self._common(fz, ops)
        g = gamma * p['LGAX'] if v52 else gamma
        lmus, lmup = (p['LMUX'], p['LMUX']) if v52 else self._lmu('LMUX', vs)
        shx = (p.get('PHX1', 0) + p.get('PHX2', 0) * dfz) * p['LHX']
        svx = fz * (p.get('PVX1', 0) + p.get('PVX2', 0) * dfz) * p['LVX'] * lmup
        kx = kappa + shx
        cx = p['PCX1'] * p['LCX']
        mux = (p['PDX1'] + p.get('PDX2', 0) * dfz) * (1 - p.get('PDX3', 0) * g * g) * lmus
        kxk = fz * (p['PKX1'] + p.get('PKX2', 0) * dfz) * ops.exp(p.get('PKX3', 0) * dfz) \
            * p['LKX']
        if not v52:
            mux = mux * (1 + p.get('PPX3', 0) * dpi + p.get('PPX4', 0) * dpi ** 2)
            kxk = kxk * (1 + p.get('PPX1', 0) * dpi + p.get('PPX2', 0) * dpi ** 2)
        dx = ops.fmax(mux * fz, 1e-3 * fz)
        ex = (p.get('PEX1', 0) + p.get('PEX2', 0) * dfz + p.get('PEX3', 0) * dfz ** 2) \
            * (1 - p.get('PEX4', 0) * ops.sign(kx)) * p['LEX']
        ex = ops.fmin(ex, 1.0)
        bx = kxk / (cx * dx)
        return self._mf(bx, cx, dx, ex, kx, ops) + svx, kxk

    def _fy0(self, fz: Value, alpha: Value, gamma: Value, ops: Backend, vs: Value = None) -> Any:
        """Return (Fy0, Kya, By, Cy, muy, SHy, SVy, alpha_star, gamma_star, LMUY*)."""
        p, v52 = self.p, self.version == 'MF52'
        fz0p, dfz, dpi = self._common(fz, ops)
        cy = p['PCY1'] * p['LCY']
        if v52:
            g = gamma * p['LGAY']
            a = alpha
            lmus = lmup = p['LMUY']
            muy = (p['PDY1'] + p.get('PDY2', 0) * dfz) * (1 - p.get('PDY3', 0) * g * g) * lmus
            kya = p['PKY1'] * p['FNOMIN'] * p['LFZO'] * p['LKY'] \
                * ops.sin(2 * ops.atan(fz / (p['PKY2'] * fz0p))) \
                * (1 - p.get('PKY3', 0) * ops.fabs(g))
            shy = (p.get('PHY1', 0) + p.get('PHY2', 0) * dfz) * p['LHY'] + p.get('PHY3', 0) * g
            svy = fz * ((p.get('PVY1', 0) + p.get('PVY2', 0) * dfz) * p['LVY']
                        + (p.get('PVY3', 0) + p.get('PVY4', 0) * dfz) * g) * lmus
            e_cam = 0.0
        else:
            g = ops.sin(gamma)
            a = ops.tan(alpha)
            lmus, lmup = self._lmu('LMUY', vs)
            muy = (p['PDY1'] + p.get('PDY2', 0) * dfz) \
                * (1 + p.get('PPY3', 0) * dpi + p.get('PPY4', 0) * dpi ** 2) \
                * (1 - p.get('PDY3', 0) * g * g) * lmus
            kya = p['PKY1'] * fz0p * (1 + p.get('PPY1', 0) * dpi) \
                * (1 - p.get('PKY3', 0) * ops.fabs(g)) * p['LKY'] \
                * ops.sin(p.get('PKY4', 2.0) * ops.atan(
                    fz / ((p['PKY2'] + p.get('PKY5', 0) * g * g)
                          * (1 + p.get('PPY2', 0) * dpi) * fz0p)))
            kyg0 = fz * (p.get('PKY6', 0) + p.get('PKY7', 0) * dfz) \
                * (1 + p.get('PPY5', 0) * dpi) * p['LKYC']
            svyg = fz * (p.get('PVY3', 0) + p.get('PVY4', 0) * dfz) * g * p['LKYC'] * lmup
            svy = fz * (p.get('PVY1', 0) + p.get('PVY2', 0) * dfz) * p['LVY'] * lmup + svyg
            shy = (p.get('PHY1', 0) + p.get('PHY2', 0) * dfz) * p['LHY'] \
                + (kyg0 * g - svyg) / kya
            e_cam = p.get('PEY5', 0) * g * g
        ay = a + shy
        dy = ops.fmax(muy * fz, 1e-3 * fz)
        ey = (p.get('PEY1', 0) + p.get('PEY2', 0) * dfz) \
            * (1 + e_cam - (p.get('PEY3', 0) + p.get('PEY4', 0) * g) * ops.sign(ay)) * p['LEY']
        ey = ops.fmin(ey, 1.0)
        by = kya / (cy * dy)
        fy0 = self._mf(by, cy, dy, ey, ay, ops) + svy
        return fy0, kya, by, cy, muy, shy, svy, a, g, lmus

    # --- TyreModel hooks ------------------------------------------------------------------
    def _pure(self, fz: Value, kappa: Value, alpha: Value, gamma: Value,
              ops: Backend) -> tuple[Value, Value]:
        return self._fx0(fz, kappa, gamma, ops)[0], self._fy0(fz, alpha, gamma, ops)[0]

    def _pure_slip(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, vx: Value,
                   ops: Backend) -> tuple[Value, Value, Value]:
        """Return (Fx0, Fy0, Mz0) of pure slip (4.E9-4.E49): Mz0 = -t0 Fy0 + Mzr0."""
        vs = self._slip_speed(kappa, alpha, vx, ops)
        fx0, kxk = self._fx0(fz, kappa, gamma, ops, vs)
        fy0, kya, by, cy, muy, shy, svy, a, g, lmuy = self._fy0(fz, alpha, gamma, ops, vs)
        zero = 0.0 * (fz + kappa + alpha + gamma)
        mz0 = self._mz(fz, zero, alpha, gamma, zero, fy0, fy0, kxk, kya, by, cy, shy, svy, a, g,
                       lmuy, ops)
        return fx0, fy0, mz0

    def at_pressure(self, pressure: float) -> 'MagicFormulaTyre':
        """Return a copy of this tyre at inflation pressure ``pressure`` (Pa), not INFLPRES."""
        if self.version == 'MF52':
            raise InputError('MF 5.2 (PAC2002) has no inflation-pressure terms', self.path)
        if not (pressure > 0 and math.isfinite(pressure)):
            raise InputError(f'inflation pressure {pressure!r} Pa must be > 0', '--pressure')
        other = copy.copy(self)
        other.p = dict(self.p, INFLPRES=float(pressure))
        return other

    def _slip_stiffness(self, fz: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        kxk = self._fx0(fz, 0.0 * fz, gamma, ops)[1]
        kya = self._fy0(fz, 0.0 * fz, gamma, ops)[1]
        return ops.fabs(kxk), ops.fabs(kya)

    def cornering_stiffness(self, fz: Value, gamma: Value = 0.0) -> Value:
        """Return the closed-form Kya (N/rad, ISO sign: negative) at load ``fz``, camber."""
        from mp3_sim.symbolic import ops_for
        ops = ops_for(fz, gamma)
        return self._odd(self._fy0(self.clamp_load(fz, ops), 0.0 * fz, self._odd(gamma),
                                   ops)[1])

    def _relaxation(self, fz: Value, vx: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        p = self.p
        fz0p, dfz, dpi = self._common(fz, ops)
        r0 = p['UNLOADED_RADIUS']
        if self.version == 'MF52' and p.get('PTY1', 0) and p.get('PTX1', 0):
            g = gamma * p['LGAY']
            sa = p['PTY1'] * ops.sin(2 * ops.atan(fz / (p['PTY2'] * fz0p))) \
                * (1 - p.get('PKY3', 0) * ops.fabs(g)) * r0 * p['LFZO'] * p['LSGAL']
            sk = fz * (p['PTX1'] + p.get('PTX2', 0) * dfz) * ops.exp(-p.get('PTX3', 0) * dfz) \
                * (r0 / p['FNOMIN']) * p['LSGKP']
            return sk, ops.fabs(sa)
        ck, ca = self._slip_stiffness(fz, gamma, ops)
        cfx = p.get('LONGITUDINAL_STIFFNESS')
        cfy = p.get('LATERAL_STIFFNESS')
        if not cfx or not cfy:
            raise InputError('relaxation lengths need PTX1/PTY1 (MF 5.2) or '
                             'LONGITUDINAL_STIFFNESS and LATERAL_STIFFNESS ([STRUCTURAL])',
                             self.path)
        cfx = cfx * (1 + p.get('PCFX1', 0) * dfz + p.get('PCFX2', 0) * dfz ** 2) \
            * (1 + p.get('PCFX3', 0) * dpi)
        cfy = cfy * (1 + p.get('PCFY1', 0) * dfz + p.get('PCFY2', 0) * dfz ** 2) \
            * (1 + p.get('PCFY3', 0) * dpi)
        return ck / cfx, ca / cfy

    def _forces(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, vx: Value,
                ops: Backend) -> tuple[Value, Value, Value, Value, Value]:
        p, v52 = self.p, self.version == 'MF52'
        mode = self.use_mode % 10
        zero = 0.0 * (fz + kappa + alpha + gamma)
        fz0p, dfz, dpi = self._common(fz, ops)
        r0 = p['UNLOADED_RADIUS']
        vs = self._slip_speed(kappa, alpha, vx, ops)
        fx0, kxk = self._fx0(fz, kappa, gamma, ops, vs)
        fy0, kya, by, cy, muy, shy, svy, a, g, lmuy = self._fy0(fz, alpha, gamma, ops, vs)
        if mode == 4:
            gx = gamma * p['LGAX'] if v52 else g
            # longitudinal force reduced by side slip (4.E50-4.E57)
            bxa = (p.get('RBX1', 0) + (0.0 if v52 else p.get('RBX3', 0) * gx * gx)) \
                * ops.cos(ops.atan(p.get('RBX2', 0) * kappa)) * p['LXAL']
            cxa = p.get('RCX1', 1.0)
            exa = ops.fmin(p.get('REX1', 0) + p.get('REX2', 0) * dfz, 1.0)
            shxa = p.get('RHX1', 0)
            gxa = self._cosmf(bxa, cxa, exa, a + shxa, ops) / self._cosmf(bxa, cxa, exa, shxa,
                                                                           ops)
            fx = gxa * fx0
            # lateral force reduced by longitudinal slip, plus kappa-induced side force
            gy = gamma * p['LGAY'] if v52 else g
            byk = (p.get('RBY1', 0) + (0.0 if v52 else p.get('RBY4', 0) * gy * gy)) \
                * ops.cos(ops.atan(p.get('RBY2', 0) * (a - p.get('RBY3', 0)))) * p['LYKA']
            cyk = p.get('RCY1', 1.0)
            eyk = ops.fmin(p.get('REY1', 0) + p.get('REY2', 0) * dfz, 1.0)
            shyk = p.get('RHY1', 0) + p.get('RHY2', 0) * dfz
            gyk = self._cosmf(byk, cyk, eyk, kappa + shyk, ops) / self._cosmf(byk, cyk, eyk,
                                                                               shyk, ops)
            dvyk = muy * fz * (p.get('RVY1', 0) + p.get('RVY2', 0) * dfz + p.get('RVY3', 0) * gy) \
                * ops.cos(ops.atan(p.get('RVY4', 0) * a))
            svyk = dvyk * ops.sin(p.get('RVY5', 0) * ops.atan(p.get('RVY6', 0) * kappa)) \
                * p['LVYKA']
            fy = gyk * fy0 + svyk
        else:
            # uncombined (USE_MODE 3): the aligning moment sees no longitudinal slip
            fx, fy, svyk, kappa = fx0, fy0, zero, zero
        mz = self._mz(fz, kappa, alpha, gamma, fx, fy, fy - svyk, kxk, kya, by, cy, shy, svy,
                      a, g, lmuy, ops)
        fzn = fz / p['FNOMIN']
        if v52:
            mx = r0 * fz * (p.get('QSX1', 0) * p['LVMX'] - p.get('QSX2', 0) * gamma
                            + p.get('QSX3', 0) * fy / p['FNOMIN']) * p['LMX']
        else:
            gam = gamma
            mx = r0 * fz * p['LMX'] * (
                p.get('QSX1', 0) * p['LVMX'] - p.get('QSX2', 0) * gam * (1 + p.get('PPMX1', 0)
                                                                         * dpi)
                - p.get('QSX12', 0) * gam * ops.fabs(gam) + p.get('QSX3', 0) * fy / p['FNOMIN']
                + p.get('QSX4', 0) * ops.cos(p.get('QSX5', 0) * ops.atan(
                    (p.get('QSX6', 0) * fzn) ** 2))
                * ops.sin(p.get('QSX7', 0) * gam + p.get('QSX8', 0) * ops.atan(
                    p.get('QSX9', 0) * fy / p['FNOMIN']))
                + p.get('QSX10', 0) * ops.atan(p.get('QSX11', 0) * fzn) * gam) \
                + r0 * fy * p['LMX'] * (p.get('QSX13', 0) + p.get('QSX14', 0) * ops.fabs(gam))
        vref = p.get('LONGVL', 16.7) or 16.7
        vabs = ops.smooth_abs(vx, self.v_eps)
        rr = p.get('QSY1', 0) + p.get('QSY2', 0) * fx / p['FNOMIN'] \
            + p.get('QSY3', 0) * vabs / vref + p.get('QSY4', 0) * (vx / vref) ** 4
        if not v52:
            rr = (rr + (p.get('QSY5', 0) + p.get('QSY6', 0) * fzn) * gamma * gamma) \
                * ops.exp(p.get('QSY7', 0) * ops.log(fzn)) \
                * (p['INFLPRES'] / p['NOMPRES']) ** p.get('QSY8', 0)
        # Rolling resistance opposes the spin (positive about +y when rolling forward).
        my = -r0 * fz * rr * p['LMY'] * ops.tanh(vx / self.v_eps)
        if mode == 0:
            return zero, zero, zero, zero, zero
        if mode == 1:
            return fx, zero, zero, zero, zero
        if mode == 2:
            return zero, fy, mz, mx, my
        return fx, fy, mz, mx, my

    def _cosmf(self, b: Value, c: Value, e: Value, x: Value, ops: Backend) -> Any:
        bx = b * x
        return ops.cos(c * ops.atan(bx - e * (bx - ops.atan(bx))))

    def _mz(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, fx: Value, fy: Value,
            fyp: Value, kxk: Value, kya: Value, by: Value, cy: Value, shy: Value, svy: Value,
            a: Value, g: Value, lmuy: Value, ops: Backend) -> Any:
        p, v52 = self.p, self.version == 'MF52'
        fz0p, dfz, dpi = self._common(fz, ops)
        r0 = p['UNLOADED_RADIUS']
        gz = gamma * p['LGAZ'] if v52 else g
        cos_a = ops.cos(alpha)
        sht = p.get('QHZ1', 0) + p.get('QHZ2', 0) * dfz + (p.get('QHZ3', 0)
                                                          + p.get('QHZ4', 0) * dfz) * gz
        at = a + sht
        ar = a + shy + svy / kya
        bt0 = (p['QBZ1'] + p.get('QBZ2', 0) * dfz + p.get('QBZ3', 0) * dfz ** 2) \
            * p['LKY'] / lmuy
        ct = p['QCZ1']
        dt = fz * (p['QDZ1'] + p.get('QDZ2', 0) * dfz) * (r0 / fz0p) * p['LTR']
        if v52:
            bt = bt0 * (1 + p.get('QBZ4', 0) * gz + p.get('QBZ5', 0) * ops.fabs(gz))
            dt = dt * (1 + p.get('QDZ3', 0) * gz + p.get('QDZ4', 0) * gz * gz)
            dr = fz * ((p.get('QDZ6', 0) + p.get('QDZ7', 0) * dfz) * p['LRES']
                       + (p.get('QDZ8', 0) + p.get('QDZ9', 0) * dfz) * gz) * r0 * lmuy * cos_a
        else:
            bt = bt0 * (1 + p.get('QBZ5', 0) * ops.fabs(gz) + p.get('QBZ6', 0) * gz * gz)
            dt = dt * (1 - p.get('PPZ1', 0) * dpi) \
                * (1 + p.get('QDZ3', 0) * ops.fabs(gz) + p.get('QDZ4', 0) * gz * gz)
            dr = fz * r0 * ((p.get('QDZ6', 0) + p.get('QDZ7', 0) * dfz) * p['LRES']
                            + ((p.get('QDZ8', 0) + p.get('QDZ9', 0) * dfz)
                               * (1 + p.get('PPZ2', 0) * dpi)
                               + (p.get('QDZ10', 0) + p.get('QDZ11', 0) * dfz) * ops.fabs(gz))
                            * gz * p['LKZC']) * lmuy * cos_a
        et = (p.get('QEZ1', 0) + p.get('QEZ2', 0) * dfz + p.get('QEZ3', 0) * dfz ** 2) \
            * (1 + (p.get('QEZ4', 0) + p.get('QEZ5', 0) * gz) * (2 / math.pi)
               * ops.atan(bt * ct * at))
        et = ops.fmin(et, 1.0)
        br = p.get('QBZ9', 0) * p['LKY'] / lmuy + p.get('QBZ10', 0) * by * cy
        ratio2 = (kxk * kappa / kya) ** 2
        at_eq = at * ops.sqrt(1 + ratio2 / (at * at + EQ_EPS ** 2))
        ar_eq = ar * ops.sqrt(1 + ratio2 / (ar * ar + EQ_EPS ** 2))
        t = self._cosmf(bt, ct, et, at_eq, ops) * dt * cos_a
        mzr = dr * ops.cos(ops.atan(br * ar_eq))
        s = r0 * (p.get('SSZ1', 0) + p.get('SSZ2', 0) * fy / fz0p
                  + (p.get('SSZ3', 0) + p.get('SSZ4', 0) * dfz) * gamma) * p['LS']
        return -t * fyp + mzr + s * fx
