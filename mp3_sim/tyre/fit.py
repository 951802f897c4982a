# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Least-squares fit of an MF 6.1 ``.tir`` to the forces of any tyre model (scipy).

``fit_tir(source)`` samples ``source.forces`` (any :class:`mp3_sim.tyre.base.TyreModel`, e.g.
an MF-MC motorcycle tyre) on a grid of loads, slips and cambers and fits, group by group with
``scipy.optimize.least_squares`` (trust-region reflective, bounds):

1. pure longitudinal force (PCX1, PDX1-2, PEX1-4, PKX1-3) on Fz x kappa;
2. pure lateral force with camber (PCY1, PDY1-3, PEY1-2, PEY4-5, PKY1-7, PVY3-4) on
   Fz x alpha x gamma, |gamma| up to ``gamma_max``;
3. aligning moment (QBZ1-3, QBZ5-6, QBZ9-10, QCZ1, QDZ1-4, QDZ8-11, QEZ1-2, QEZ5, QHZ3-4);
4. combined slip (RBX1-2, RCX1, REX1, RBY1-3, RCY1, REY1) on Fz x kappa x alpha;
5. carcass stiffnesses (LATERAL_/LONGITUDINAL_STIFFNESS, PCFY1-2, PCFX1-2) so that the MF 6.x
   relaxation lengths |K|/C_F match the source's at ``v_ref``.

The coefficients that would break the odd symmetry Fy(alpha, gamma) = -Fy(-alpha, -gamma)
(PHY*, PVY1-2, PEY3, QHZ1-2, RHX1, RHY*, RVY*) are kept at zero, as the sources here are
symmetric. Errors are reported as RMS and max of the residual divided by Fz (forces) or by
Fz R0 (moments), and in metres for the relaxation length.
"""

from typing import Any
from collections.abc import Sequence

import numpy as np
from scipy.optimize import least_squares
from numpy.typing import NDArray

from mp3_sim.tyre.magic_formula import MagicFormulaTyre, SCALING_KEYS
from mp3_sim.tyre.tir import TirFile
from mp3_sim.symbolic import Value
from mp3_sim.tyre.base import TyreModel

__all__ = ['fit_tir', 'GROUPS']

INF = np.inf
# group -> [(key, initial guess, lower, upper)]
GROUPS = {
    'fx': [('PCX1', 1.6, 1.0, 3.0), ('PDX1', 1.3, 0.3, 3.0), ('PDX2', 0.0, -1, 1),
           ('PEX1', 0.0, -10, 1), ('PEX2', 0.0, -10, 10), ('PEX3', 0.0, -10, 10),
           ('PEX4', 0.0, -1, 1), ('PKX1', 25.0, 1, 100), ('PKX2', 0.0, -50, 50),
           ('PKX3', 0.0, -5, 5)],
    'fy': [('PCY1', 1.2, 0.5, 3.0), ('PDY1', 1.3, 0.3, 3.0), ('PDY2', 0.0, -1, 1),
           ('PDY3', 0.0, -1, 5), ('PEY1', -1.0, -10, 1), ('PEY2', 0.0, -10, 10),
           ('PEY4', 0.0, -20, 20), ('PEY5', 0.0, -20, 20), ('PKY1', -20.0, -100, -1),
           ('PKY2', 2.5, 0.2, 10), ('PKY3', 0.0, -1.0, 1.0), ('PKY4', 2.0, 1.05, 3.0),
           ('PKY5', 0.0, -5, 20), ('PKY6', -0.7, -5, 0), ('PKY7', 0.0, -2, 2),
           ('PVY3', 0.0, -5, 5), ('PVY4', 0.0, -5, 5)],
    'mz': [('QBZ1', 10.0, 0.1, 50), ('QBZ2', 0.0, -20, 20), ('QBZ3', 0.0, -20, 20),
           ('QBZ5', 0.0, -5, 5), ('QBZ6', 0.0, -10, 10), ('QBZ9', 10.0, -100, 100),
           ('QBZ10', 0.0, -10, 10), ('QCZ1', 1.1, 0.5, 3.0), ('QDZ1', 0.1, 0.0, 1.0),
           ('QDZ2', 0.0, -1, 1), ('QDZ3', 0.0, -5, 5), ('QDZ4', 0.0, -10, 10),
           ('QDZ8', 0.0, -5, 5), ('QDZ9', 0.0, -5, 5), ('QDZ10', 0.0, -5, 5),
           ('QDZ11', 0.0, -5, 5), ('QEZ1', -1.0, -20, 1), ('QEZ2', 0.0, -20, 20),
           ('QEZ5', 0.0, -20, 20), ('QHZ3', 0.0, -1, 1), ('QHZ4', 0.0, -1, 1)],
    'combined': [('RBX1', 13.0, 0.1, 100), ('RBX2', 10.0, 0.0, 100), ('RCX1', 1.1, 0.3, 3),
                 ('REX1', 0.0, -10, 1), ('RBY1', 8.0, 0.1, 100), ('RBY2', 8.0, 0.0, 100),
                 ('RBY3', 0.0, -0.5, 0.5), ('RCY1', 1.0, 0.3, 3), ('REY1', 0.0, -10, 1)],
}


def _template(source: TyreModel, fittyp: int) -> Any:
    t = TirFile('<fit>')
    t.set('MDI_HEADER', 'FILE_TYPE', 'tir')
    t.set('MDI_HEADER', 'FILE_VERSION', 3.0)
    t.set('MDI_HEADER', 'FILE_FORMAT', 'ASCII')
    for q, u in (('LENGTH', 'meter'), ('FORCE', 'newton'), ('ANGLE', 'radians'),
                 ('MASS', 'kg'), ('TIME', 'second')):
        t.set('UNITS', q, u)
    t.set('MODEL', 'FITTYP', float(fittyp), 'Magic Formula version')
    t.set('MODEL', 'TYRESIDE', 'SYMMETRIC')
    t.set('MODEL', 'LONGVL', 16.7, 'reference speed')
    t.set('MODEL', 'VXLOW', source.v_low, 'lower boundary of the low-speed range')
    t.set('MODEL', 'USE_MODE', 14.0, 'combined slip with relaxation')
    t.set('DIMENSION', 'UNLOADED_RADIUS', source.unloaded_radius)
    t.set('DIMENSION', 'WIDTH', source.width)
    t.set('DIMENSION', 'CROWN_RADIUS', source.crown_radius,
          'mp3_stability extension: toroid cross-section radius')
    t.set('OPERATING_CONDITIONS', 'INFLPRES', 250000.0)
    t.set('OPERATING_CONDITIONS', 'NOMPRES', 250000.0)
    t.set('VERTICAL', 'FNOMIN', source.fz_nominal, 'nominal load')
    t.set('VERTICAL', 'VERTICAL_STIFFNESS', source.radial_stiffness)
    t.set('VERTICAL', 'VERTICAL_DAMPING', source.radial_damping)
    t.set('STRUCTURAL', 'LONGITUDINAL_STIFFNESS', 3e5)
    t.set('STRUCTURAL', 'LATERAL_STIFFNESS', 1e5)
    for k in ('PCFX1', 'PCFX2', 'PCFX3', 'PCFY1', 'PCFY2', 'PCFY3'):
        t.set('STRUCTURAL', k, 0.0)
    t.set('STRUCTURAL', 'DAMP_VLOW', source.low_speed_damping / 1e5,
          'low-speed damping / LATERAL_STIFFNESS (s)')
    t.set('VERTICAL_FORCE_RANGE', 'FZMIN', 0.0)
    t.set('VERTICAL_FORCE_RANGE', 'FZMAX', 3.0 * source.fz_nominal)
    t.set('LONG_SLIP_RANGE', 'KPUMIN', -1.0)
    t.set('LONG_SLIP_RANGE', 'KPUMAX', 1.0)
    t.set('SLIP_ANGLE_RANGE', 'ALPMIN', -0.5)
    t.set('SLIP_ANGLE_RANGE', 'ALPMAX', 0.5)
    t.set('INCLINATION_ANGLE_RANGE', 'CAMMIN', -1.0)
    t.set('INCLINATION_ANGLE_RANGE', 'CAMMAX', 1.0)
    for k in SCALING_KEYS:
        t.set('SCALING_COEFFICIENTS', k, 1.0)
    t.set('SCALING_COEFFICIENTS', 'LMUV', 0.0)     # no friction decay with slip speed
    sec = {'fx': 'LONGITUDINAL_COEFFICIENTS', 'fy': 'LATERAL_COEFFICIENTS',
           'mz': 'ALIGNING_COEFFICIENTS'}
    for group, rows in GROUPS.items():
        for key, x0, _lo, _hi in rows:
            s = sec.get(group) or ('LONGITUDINAL_COEFFICIENTS' if key.startswith('R') and 'X'
                                   in key else 'LATERAL_COEFFICIENTS')
            t.set(s, key, float(x0))
    for key in ('QSX1', 'QSX2', 'QSX3'):
        t.set('OVERTURNING_COEFFICIENTS', key, 0.0)
    t.set('ROLLING_COEFFICIENTS', 'QSY1', 0.0)
    return t


def _rel(res: NDArray[np.float64], norm: Value) -> dict[str, float]:
    r = np.asarray(res) / norm
    return {'rms': float(np.sqrt(np.mean(r ** 2))), 'max': float(np.max(np.abs(r)))}


def fit_tir(source: TyreModel, fittyp: int = 61, *, gamma_max: float = 0.8,
            alpha_max: float = 0.25, kappa_max: float = 0.3, v_ref: float = 20.0,
            loads: Sequence[float] = (0.5, 0.75, 1.0, 1.25, 1.5)
            ) -> tuple[TirFile, dict[str, dict[str, float]]]:
    """Fit an MF 6.1 (``fittyp=61``) or 6.2 ``.tir`` to ``source``; return (TirFile, report).

    ``report[group] = {'rms': .., 'max': ..}``, relative to Fz (forces), Fz R0 (moments);
    ``report['sigma_alpha']``, ``report['sigma_kappa']`` in metres.
    """
    tir = _template(source, fittyp)
    tyre = MagicFormulaTyre(tir, name='fit')
    p = tyre.p
    r0 = source.unloaded_radius
    fz = np.asarray(loads) * source.fz_nominal
    report: dict[str, dict[str, float]] = {}

    def run(group: Any, grid: Any, target: Any, norm: Value, output: Any) -> Any:
        rows = GROUPS[group]
        keys = [r[0] for r in rows]
        x0 = np.array([p[k] for k in keys])
        lo = np.array([r[2] for r in rows])
        hi = np.array([r[3] for r in rows])

        def resid(x: Value) -> Any:
            p.update(zip(keys, x))
            out = output(*grid)
            return np.nan_to_num((out - target) / norm, nan=1e3, posinf=1e3, neginf=-1e3)
        sol = least_squares(resid, np.clip(x0, lo + 1e-9, hi - 1e-9), bounds=(lo, hi),
                            x_scale='jac', max_nfev=400 * len(keys))
        p.update(zip(keys, sol.x))
        report[group] = _rel(resid(sol.x) * norm, norm)

    k = np.linspace(-kappa_max, kappa_max, 41)
    F, K = (x.ravel() for x in np.meshgrid(fz, k, indexing='ij'))
    run('fx', (F, K), source.pure_forces(F, K, 0.0, 0.0)[0], F,
        lambda f, kk: tyre.pure_forces(f, kk, 0.0, 0.0)[0])
    a = np.linspace(-alpha_max, alpha_max, 41)
    g = np.linspace(-gamma_max, gamma_max, 17)
    F, A, G = (x.ravel() for x in np.meshgrid(fz, a, g, indexing='ij'))
    run('fy', (F, A, G), source.pure_forces(F, 0.0, A, G)[1], F,
        lambda f, aa, gg: tyre.pure_forces(f, 0.0, aa, gg)[1])
    run('mz', (F, A, G), source.forces(F, 0.0, A, G, v_ref)[2], F * r0,
        lambda f, aa, gg: tyre.forces(f, 0.0, aa, gg, v_ref)[2])
    kc = np.linspace(-kappa_max, kappa_max, 21)
    ac = np.linspace(-alpha_max, alpha_max, 21)
    F, K, A = (x.ravel() for x in np.meshgrid(fz, kc, ac, indexing='ij'))
    src = source.forces(F, K, A, 0.0, v_ref)
    tgt = np.concatenate([src[0], src[1]])
    run('combined', (F, K, A), tgt, np.concatenate([F, F]),
        lambda f, kk, aa: np.concatenate(tyre.forces(f, kk, aa, 0.0, v_ref)[:2]))
    _fit_carcass_stiffness(source, tyre, v_ref, report)
    for sec in tir.sections.values():
        for key in sec:
            if key in p and isinstance(sec[key], float):
                sec[key] = float(p[key])
    tir.header = _header(source, fittyp, loads, alpha_max, gamma_max, kappa_max, v_ref, report)
    return tir, report


def _fit_carcass_stiffness(source: TyreModel, tyre: MagicFormulaTyre, v_ref: float,
                           report: dict[str, dict[str, float]]) -> Any:
    """Set the [STRUCTURAL] carcass stiffnesses so the relaxation lengths match ``source``.

    C_F = |K| / sigma_source at v_ref, fitted as C0 (1 + P1 dfz + P2 dfz^2) over 0.5-1.5
    FNOMIN; ``report['sigma_alpha' | 'sigma_kappa']`` gets the RMS / max error (m).
    """
    p = tyre.p
    fzs = np.linspace(0.5, 1.5, 11) * source.fz_nominal
    dfz = (fzs - source.fz_nominal) / source.fz_nominal
    sk_src, sa_src = source.relaxation_lengths(fzs, v_ref, 0.0)
    ck, ca = tyre.slip_stiffnesses(fzs, 0.0)
    for name, c, s, keys in (('sigma_alpha', ca, sa_src, ('LATERAL_STIFFNESS', 'PCFY1', 'PCFY2')),
                             ('sigma_kappa', ck, sk_src,
                              ('LONGITUDINAL_STIFFNESS', 'PCFX1', 'PCFX2'))):
        coef = np.polyfit(dfz, c / s, 2)          # c/s = C0 (1 + P1 dfz + P2 dfz^2)
        c0 = coef[2]
        p.update({keys[0]: float(c0), keys[1]: float(coef[1] / c0), keys[2]: float(coef[0] / c0)})
        sig = tyre.relaxation_lengths(fzs, v_ref, 0.0)[0 if name == 'sigma_kappa' else 1]
        err = np.asarray(sig) - s
        report[name] = {'rms': float(np.sqrt(np.mean(err ** 2))),
                        'max': float(np.max(np.abs(err)))}


def _header(source: TyreModel, fittyp: int, loads: Sequence[float], alpha_max: float,
            gamma_max: float, kappa_max: float, v_ref: float,
            report: dict[str, dict[str, float]]) -> list[str]:
    """Comment lines of the fitted file: what it was fitted to, over what, and how well."""
    return [
        f'! MF {fittyp / 10:.1f} tyre property file fitted by mp3_sim.tyre.fit (scipy '
        'least_squares)',
        f'! to the forces of {source.name} ({source.model}); loads {loads[0]:g}-{loads[-1]:g}'
        f' x FNOMIN, |alpha| <= {alpha_max:g} rad, |gamma| <= {gamma_max:g} rad, |kappa| <= '
        f'{kappa_max:g}',
        '! fit error, RMS / max of the residual relative to Fz (forces) or Fz R0 (Mz):',
    ] + [f'!   {g}: rms {r["rms"]:.4g}, max {r["max"]:.4g}' for g, r in report.items()
         if not g.startswith('sigma')] + [
        f'!   {g} (m, at {v_ref:g} m/s): rms {r["rms"]:.3g}, max {r["max"]:.3g}'
        for g, r in report.items() if g.startswith('sigma')] + [
        '! Mx: 0 about the toroidal contact point (CROWN_RADIUS carries the camber offset);',
        '! relaxation from [STRUCTURAL] (MF 6.x has no speed dependence: matched at v_ref).',
    ]
