# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Motorcycle Magic Formula ("MF-MC") of Sharp, Evangelou & Limebeer (2004) / Pacejka ch. 11.

References: R.S. Sharp, S. Evangelou, D.J.N. Limebeer, Multibody Syst. Dyn. 12 (2004) 251-283;
S. Evangelou, PhD thesis, Imperial College (2004) ch. 9; H.B. Pacejka, *Tire and Vehicle
Dynamics* (2006/2012) ch. 11. Equations as restated in ``docs/magic_formula.md`` §3 and
``config/reference/sharp2004.yaml`` ``key_formulae``; the aligning moment follows the complete
form of MBSim's ``magic_formula_sharp.cc`` (read, not copied), with the ``qEz3 dfz^2`` term of
the MF 5.2 layout added (MBSim omits qEz3; the coefficient is in the published set).

In the model's own frame (Sharp's: slip and camber both give positive force) with
``dfz = (Fz - Fz0)/Fz0``::

    Kya = pKy1 Fz0 sin(pKy2 atan(Fz / ((pKy3 + pKy4 g^2) Fz0))) / (1 + pKy5 g^2)
    Kyg = (pKy6 + pKy7 dfz) Fz
    Dy  = pDy1 Fz exp(pDy2 dfz) / (1 + pDy3 g^2),   Ey = pEy1 + pEy2 g^2 + pEy4 g sgn(a)
    Fy0 = Dy sin(Cy atan(By a - Ey (By a - atan By a)) + Cg atan(Bg g - Eg (Bg g - atan Bg g)))
          By = Kya / (Cy Dy),  Bg = Kyg / (Cg Dy)
    Fy  = Fy0 cos(Cyk atan(Byk k)),   Byk = rBy1 cos(atan(rBy2 (a - rBy3)))
    Fx0 = Dx sin(Cx atan(Bx k - Ex (Bx k - atan Bx k))),  Dx = (pDx1 + pDx2 dfz) Fz,
          Kxk = Fz (pKx1 + pKx2 dfz) exp(pKx3 dfz),
          Ex = (pEx1 + pEx2 dfz + pEx3 dfz^2)(1 - pEx4 sgn k)
    Fx  = Fx0 cos(Cxa atan(Bxa a)),  Bxa = rBx1 cos(atan(rBx2 k))
    Mz  = -t F'y + Mzr   (pneumatic trail t from qBz*, Ct, qDz1-4, qEz*, equivalent slips with
          Kxk/Kya0; residual Mzr = Dr cos(atan(Br a_r,eq)), Dr from qDz8-11, Br = qBz9 + qBz10
          By0 Cy, shift qHz3-4; F'y = Fy at zero camber). The length that normalises them is
          Sharp's R0 = the CROWN radius rc: Dt = Fz (rc/Fz0)(qDz1 + qDz2 dfz)(...),
          Dr = Fz rc ((qDz8 + qDz9 dfz) g + (qDz10 + qDz11 dfz) g|g|) cos(a) (issue 13 audit:
          config/vehicles/CHANGES.md)
    sigma_alpha = Kya (c1 + c2 V + c3 V^2)    (V forward speed, m/s)

Mapping to ISO-W (y left, ISO slip angle and inclination): the model frame is ISO mirrored in
y, so ``Fy_iso = -Fy(alpha, gamma)``, ``Mz_iso = -Mz(alpha, gamma)``, with the ISO alpha and
gamma fed in unchanged. Check: a slip to the left (alpha > 0) and a lean to the right
(gamma > 0) both push the tyre to the right (Fy < 0).

Outside the published model (documented extensions): ``Mx = 0`` about the toroidal contact
point (the camber offset of the load is carried by the contact geometry, crown radius), the
rolling resistance ``My = -qSy1 R0 Fz tanh(V/v_eps)``, and ``sigma_kappa = Kxk / C_Fx`` with a
longitudinal carcass stiffness C_Fx from the file. ``sgn`` in Ey, Ex and the equivalent slips
as in :mod:`mp3_sim.tyre.magic_formula`.

File format (YAML, ``format: mp3_stability/mf-mc/1``; documented in config/tyres/README.md).
Every number is either bare or a mapping ``{value: x, estimate: "why"}`` /
``{value: x, source: "where"}``; estimates are therefore machine-visible.
"""

import math
from typing import Any
from collections.abc import Mapping

import yaml

from mp3_sim.errors import InputError
from mp3_sim.parameter_ranges import section_file_ranges
from mp3_sim.tyre.base import TyreModel
from mp3_sim.tyre.magic_formula import EQ_EPS
from mp3_sim.yaml_io import load_yaml_file
from mp3_sim.symbolic import Backend, Value

__all__ = ['MFMCTyre', 'read_mfmc', 'write_mfmc', 'FORMAT', 'SCHEMA']

FORMAT = 'mp3_stability/mf-mc/1'
# Section -> (required keys, optional keys with defaults).
SCHEMA: dict[str, tuple[tuple[str, ...], dict[str, float | None]]] = {
    'dimensions': (('unloaded_radius', 'crown_radius'), {'width': 0.0}),
    'vertical': (('fz0', 'radial_stiffness'), {'radial_damping': 200.0}),
    'lateral': (('Cy', 'pDy1', 'pDy2', 'pDy3', 'pEy1', 'pEy2', 'pEy4', 'pKy1', 'pKy2', 'pKy3',
                 'pKy4', 'pKy5', 'pKy6', 'pKy7', 'Cg', 'Eg'), {}),
    'longitudinal': (('Cx', 'pDx1', 'pDx2', 'pEx1', 'pEx2', 'pEx3', 'pEx4', 'pKx1', 'pKx2',
                      'pKx3'), {}),
    'combined': (('rBx1', 'rBx2', 'Cxa', 'rBy1', 'rBy2', 'rBy3', 'Cyk'), {}),
    'aligning': (('Ct', 'qBz1', 'qBz2', 'qBz5', 'qBz6', 'qBz9', 'qBz10', 'qDz1', 'qDz2', 'qDz3',
                  'qDz4', 'qDz8', 'qDz9', 'qDz10', 'qDz11', 'qEz1', 'qEz2', 'qEz5', 'qHz3',
                  'qHz4'), {'qEz3': 0.0}),
    'relaxation': (('c1', 'c2', 'c3', 'longitudinal_carcass_stiffness'), {}),
    'rolling': ((), {'qSy1': 0.0}),
    'low_speed': ((), {'damping': None, 'v_low': 1.0}),
}


def _number(node: Mapping[str, Any], key: str, where: str) -> Any:
    value = node.get('value') if isinstance(node, dict) else node
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f'bad number {value!r} for {key}', where)
    value = float(value)
    if not math.isfinite(value):
        raise InputError(f'{key} must be finite, got {value}', where)
    return value


def read_mfmc(path: str) -> tuple[dict[str, dict[str, Any]], dict[str, Any]]:
    """Read an MF-MC YAML file; return ``(params, doc)`` with ``params[section][key]`` floats.

    ``doc`` is the parsed YAML (kept for writing back, with its notes and estimate flags).
    Raises InputError naming the file and the key (also for a bad ``range``, see
    ``config/tyres/README.md``).
    """
    doc = read_tyre_document(path, FORMAT, 'an MF-MC')
    params = {}
    for section, (required, optional) in SCHEMA.items():
        node = doc.get(section, {}) or {}
        if not isinstance(node, dict):
            raise InputError(f'{section} must be a mapping', str(path))
        out = {}
        for key in required:
            if key not in node:
                raise InputError(f'missing key {section}.{key}', str(path))
            out[key] = _number(node[key], f'{section}.{key}', str(path))
        for key, default in optional.items():
            out[key] = default if key not in node or node[key] is None else \
                _number(node[key], f'{section}.{key}', str(path))
        params[section] = out
    for key in ('unloaded_radius',):
        if params['dimensions'][key] <= 0:
            raise InputError(f'dimensions.{key} must be > 0', str(path))
    if params['vertical']['fz0'] <= 0:
        raise InputError('vertical.fz0 must be > 0', str(path))
    section_file_ranges(doc, str(path))     # a nominal outside its range is refused
    return params, doc


def read_tyre_document(path: str, fmt: str, kind: str) -> dict[str, Any]:
    """Parse a YAML tyre file and check its ``format:`` marker; return the mapping.

    ``kind`` names the format in the error (``'an MF-MC'``). Raises InputError naming the
    file (and the line of a YAML syntax error).
    """
    try:
        doc = load_yaml_file(str(path))
    except OSError as exc:
        raise InputError(f'cannot read tyre file: {exc.strerror}', str(path)) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, 'problem_mark', None)
        where = f'{path}:{mark.line + 1}' if mark else str(path)
        raise InputError(f'malformed YAML ({getattr(exc, "problem", exc)})', where) from None
    if not isinstance(doc, dict) or doc.get('format') != fmt:
        raise InputError(f"not {kind} tyre file: expected 'format: {fmt}'", str(path))
    return doc


def write_mfmc(doc: dict[str, Any] | None, path: str | None = None) -> str:
    """Write an MF-MC document (as returned by :func:`read_mfmc`); return the YAML text."""
    text = yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=99)
    if path is not None:
        with open(path, 'w', encoding='utf-8') as fh:
            fh.write(text)
    return text


class MFMCTyre(TyreModel):
    """Sharp 2004 motorcycle Magic Formula tyre (see the module docstring for the equations)."""

    model = 'MF-MC'

    def __init__(self, params: Mapping[str, Mapping[str, Any]],
                 doc: dict[str, Any] | None = None, name: str | None = None,
                 path: str = '<mf-mc>') -> None:
        self.params = params
        self.doc = doc
        self.p = {k: v for sec in params.values() for k, v in sec.items()}
        d, v = params['dimensions'], params['vertical']
        side = str((doc or {}).get('tyreside', 'SYMMETRIC')).upper()
        super().__init__(
            name=name or (doc or {}).get('name', path), path=path,
            unloaded_radius=d['unloaded_radius'], crown_radius=d['crown_radius'],
            width=d['width'], radial_stiffness=v['radial_stiffness'],
            radial_damping=v['radial_damping'], fz_nominal=v['fz0'], tyreside=side,
            low_speed_damping=params['low_speed']['damping'],
            v_low=params['low_speed']['v_low'])

    @classmethod
    def from_file(cls, path: str, name: str | None = None) -> 'MFMCTyre':
        """Load an MF-MC YAML file."""
        params, doc = read_mfmc(path)
        return cls(params, doc, name=name, path=str(path))

    # --- model-frame pieces (alpha, gamma as in Sharp's frame) -------------------------
    def _kya(self, fz: Value, g: Value, ops: Backend) -> Any:
        p = self.p
        fz0 = p['fz0']
        return p['pKy1'] * fz0 * ops.sin(p['pKy2'] * ops.atan(
            fz / ((p['pKy3'] + p['pKy4'] * g * g) * fz0))) / (1 + p['pKy5'] * g * g)

    def _kyg(self, fz: Value, ops: Backend) -> Any:
        p = self.p
        return (p['pKy6'] + p['pKy7'] * (fz - p['fz0']) / p['fz0']) * fz

    def _fy0_model(self, fz: Value, a: Value, g: Value, ops: Backend) -> Any:
        p = self.p
        dfz = (fz - p['fz0']) / p['fz0']
        dy = p['pDy1'] * fz * ops.exp(p['pDy2'] * dfz) / (1 + p['pDy3'] * g * g)
        ey = p['pEy1'] + p['pEy2'] * g * g + p['pEy4'] * g * ops.sign(a)
        by = self._kya(fz, g, ops) / (p['Cy'] * dy)
        bg = self._kyg(fz, ops) / (p['Cg'] * dy)
        ba, bgg = by * a, bg * g
        return dy * ops.sin(p['Cy'] * ops.atan(ba - ey * (ba - ops.atan(ba)))
                            + p['Cg'] * ops.atan(bgg - p['Eg'] * (bgg - ops.atan(bgg))))

    def _fx0_model(self, fz: Value, k: Value, ops: Backend) -> Any:
        p = self.p
        dfz = (fz - p['fz0']) / p['fz0']
        dx = (p['pDx1'] + p['pDx2'] * dfz) * fz
        ex = (p['pEx1'] + p['pEx2'] * dfz + p['pEx3'] * dfz * dfz) * (1 - p['pEx4'] * ops.sign(k))
        kxk = self._kxk(fz, ops)
        bk = kxk / (p['Cx'] * dx) * k
        return dx * ops.sin(p['Cx'] * ops.atan(bk - ex * (bk - ops.atan(bk))))

    def _kxk(self, fz: Value, ops: Backend) -> Any:
        p = self.p
        dfz = (fz - p['fz0']) / p['fz0']
        return fz * (p['pKx1'] + p['pKx2'] * dfz) * ops.exp(p['pKx3'] * dfz)

    # --- TyreModel hooks (ISO in, ISO out) -----------------------------------------------
    def _pure(self, fz: Value, kappa: Value, alpha: Value, gamma: Value,
              ops: Backend) -> tuple[Value, Value]:
        return self._fx0_model(fz, kappa, ops), -self._fy0_model(fz, alpha, gamma, ops)

    def _slip_stiffness(self, fz: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        return self._kxk(fz, ops), self._kya(fz, gamma, ops)

    def cornering_stiffness(self, fz: Value, gamma: Value = 0.0) -> Value:
        """Return the closed-form Kya in ISO sign (N/rad, negative) at ``fz``, ``gamma``."""
        from mp3_sim.symbolic import ops_for
        ops = ops_for(fz, gamma)
        return -self._kya(self.clamp_load(fz, ops), self._odd(gamma), ops)

    def camber_stiffness(self, fz: Value) -> Value:
        """Return the closed-form Kyg in ISO sign (N/rad, negative: thrust to the lean side)."""
        from mp3_sim.symbolic import ops_for
        ops = ops_for(fz)
        return -self._kyg(self.clamp_load(fz, ops), ops)

    def _relaxation(self, fz: Value, vx: Value, gamma: Value, ops: Backend) -> tuple[Value, Value]:
        p = self.p
        # |V| smoothed so that it vanishes at V = 0 (Sharp's law is quoted at V = 0 exactly):
        # V^2 / sqrt(V^2 + eps^2) differs from |V| by < eps^2 / (2|V|).
        speed = vx * vx / ops.sqrt(vx * vx + self.v_eps ** 2)
        sa = self._kya(fz, gamma, ops) * (p['c1'] + p['c2'] * speed + p['c3'] * speed * speed)
        sk = self._kxk(fz, ops) / p['longitudinal_carcass_stiffness']
        return sk, sa

    def _zero_camber_lateral(self, fz: Value, ops: Backend) -> Any:
        """Peak Dy0, cornering stiffness Kya0 and stiffness factor By0 at zero camber."""
        p = self.p
        dy0 = p['pDy1'] * fz * ops.exp(p['pDy2'] * (fz - p['fz0']) / p['fz0'])
        kya0 = self._kya(fz, 0.0, ops)
        return dy0, kya0, kya0 / (p['Cy'] * dy0)

    def _residual_moment(self, fz: Value, k: Value, a: Value, g: Value, ops: Backend) -> Any:
        """Residual (twisting) moment Mzr = Dr cos(atan(Br a_r,eq)), model frame (N m).

        Sharp et al. (2004) eq. for Mzr: Dr from qDz8-11 (camber, normalised by the crown
        radius), Br = qBz9 + qBz10 By0 Cy, a_r = a + SHr with SHr = (qHz3 + qHz4 dfz) g.
        """
        p = self.p
        fz0, rc = p['fz0'], p['crown_radius']
        dfz = (fz - fz0) / fz0
        _dy0, kya0, by0 = self._zero_camber_lateral(fz, ops)
        br = p['qBz9'] + p['qBz10'] * by0 * p['Cy']
        dr = fz * rc * ((p['qDz8'] + p['qDz9'] * dfz) * g
                        + (p['qDz10'] + p['qDz11'] * dfz) * g * ops.fabs(g)) \
            * (1 / ops.sqrt(1 + a * a))
        ratio2 = (self._kxk(fz, ops) * k / kya0) ** 2
        ar = a + (p['qHz3'] + p['qHz4'] * dfz) * g
        ar_eq = ar * ops.sqrt(1 + ratio2 / (ar * ar + EQ_EPS ** 2))
        return dr * ops.cos(ops.atan(br * ar_eq))

    def _twisting(self, fz: Value, kappa: Value, alpha: Value, gamma: Value,
                  ops: Backend) -> Value | None:
        # ISO-W sign as _forces returns mz (model frame -> ISO: -Mz)
        return -self._residual_moment(fz, kappa, alpha, gamma, ops)

    def _forces(self, fz: Value, kappa: Value, alpha: Value, gamma: Value, vx: Value,
                ops: Backend) -> tuple[Value, Value, Value, Value, Value]:
        p = self.p
        a, g, k = alpha, gamma, kappa
        fz0, r0 = p['fz0'], p['unloaded_radius']
        # The trail and the residual (twisting) moment are normalised by the CROWN radius
        # (the torus cross-section), not the unloaded radius: Sharp 2004's R0 in Mz, as in the
        # two public implementations (MBSim magic_formula_sharp.cc, PoliMi MotorcycleDynamics)
        # and as the physics requires (front: pneumatic trail 12 mm at fz0, Cossalter's
        # self-aligning coefficient gives 12.5 mm; with the unloaded radius it would be 59 mm).
        rc = p['crown_radius']
        dfz = (fz - fz0) / fz0
        fx0 = self._fx0_model(fz, k, ops)
        fy0 = self._fy0_model(fz, a, g, ops)
        bxa = p['rBx1'] * ops.cos(ops.atan(p['rBx2'] * k))
        fx = fx0 * ops.cos(p['Cxa'] * ops.atan(bxa * a))
        byk = p['rBy1'] * ops.cos(ops.atan(p['rBy2'] * (a - p['rBy3'])))
        gyk = ops.cos(p['Cyk'] * ops.atan(byk * k))
        fy = fy0 * gyk
        # aligning moment (model frame)
        dy0, kya0, by0 = self._zero_camber_lateral(fz, ops)
        ba0 = by0 * a
        fy00 = dy0 * ops.sin(p['Cy'] * ops.atan(ba0 - p['pEy1'] * (ba0 - ops.atan(ba0))))
        fyp = gyk * fy00
        bt = (p['qBz1'] + p['qBz2'] * dfz) * (1 + p['qBz5'] * ops.fabs(g) + p['qBz6'] * g * g)
        ct = p['Ct']
        dt = fz * (rc / fz0) * (p['qDz1'] + p['qDz2'] * dfz) \
            * (1 + p['qDz3'] * ops.fabs(g) + p['qDz4'] * g * g)
        et = (p['qEz1'] + p['qEz2'] * dfz + p['qEz3'] * dfz * dfz) \
            * (1 + p['qEz5'] * g * (2 / math.pi) * ops.atan(bt * ct * a))
        cos_a = 1 / ops.sqrt(1 + a * a)
        ratio2 = (self._kxk(fz, ops) * k / kya0) ** 2
        at_eq = a * ops.sqrt(1 + ratio2 / (a * a + EQ_EPS ** 2))
        bte = bt * at_eq
        t = dt * ops.cos(ct * ops.atan(bte - et * (bte - ops.atan(bte)))) * cos_a
        mz = -t * fyp + self._residual_moment(fz, k, a, g, ops)
        zero = 0.0 * (fz + k + a + g)
        my = -p['qSy1'] * r0 * fz * ops.tanh(vx / self.v_eps)
        return fx, -fy, -mz, zero, my
