# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Validation of a collapsed vehicle tree against ``config/vehicles/SCHEMA.md``.

Every bad input raises :class:`mp3_sim.errors.InputError` with one line naming the file, the
dotted key and the accepted range (docs/contracts.md).
"""

import functools
import math
import re
import warnings
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from mp3_sim.dotted import contains, lookup, require
from mp3_sim.errors import InputError
from mp3_sim.tyre import load_tyre

#: Bodies whose mass may be 0 (a massless part; its inertia must then be 0 too).
MASSLESS_ALLOWED = ('rider', 'front_suspension.lever', 'front_suspension.steered',
                    'four_link.upper_arm', 'four_link.lower_arm', 'four_link.tube')

MAX_CASTER = math.radians(60.0)
_TOL = 1e-9
#: ``frame``: ``suspended`` (default) or ``rigid`` (two_wheeler only: one rigid rear frame and
#: a rigid front frame, no rear unit or suspensions, as Sharp 1971; simplified model only).
FRAMES = ('suspended', 'rigid')
#: Sections a rigid-frame two-wheeler does not have.
SUSPENSION_SECTIONS = ('rear_unit', 'rear_suspension', 'front_suspension')


def inertia_matrix(inertia: Mapping[str, float]) -> NDArray[np.float64]:
    """Return the 3x3 tensor (kg m^2) of an ``{ixx, iyy, izz, ixz}`` mapping."""
    i = inertia
    return np.array([[i['ixx'], 0.0, i['ixz']],
                     [0.0, i['iyy'], 0.0],
                     [i['ixz'], 0.0, i['izz']]])


# ----------------------------------------------------------------------------------------------
# wheel radius (the tyre file is authoritative; see SCHEMA.md `radius`)

_SIZE = re.compile(r'(\d{2,3})_(\d{2})_(?:zr|r|b|d)?(\d{2})', re.IGNORECASE)



@functools.lru_cache(maxsize=64)
def tyre_radius(tyre: str) -> float | None:
    """Return the unloaded radius (m) of tyre ``tyre`` by the tyre loader, or None.

    None when ``tyre`` names no tyre file (``'noslip'``, a typo: the vehicle file's radius
    or the size in the name must then give the radius). Cached: validation runs per override.
    """
    if not tyre or tyre == 'noslip':
        return None
    try:
        return float(load_tyre(tyre).unloaded_radius)
    except InputError:
        return None


def size_radius(tyre: str) -> float | None:
    """Return the nominal radius (m) from a size in the name (``..._120_70_12`` -> 0.2364)."""
    m = _SIZE.search(tyre or '')
    if not m:
        return None
    width, aspect, rim = (float(g) for g in m.groups())
    return 0.5 * rim * 0.0254 + width * 1e-3 * aspect * 1e-2


def wheel_radius(wheel: Mapping[str, Any], key: str, path: str) -> float:
    """Radius (m) of wheel section ``wheel``: its ``radius``, else its tyre's, else its size."""
    if 'radius' in wheel:
        return wheel['radius']
    r = tyre_radius(wheel.get('tyre', '')) or size_radius(wheel.get('tyre', ''))
    if r is None:
        raise InputError(f"{key}.radius is missing and tyre '{wheel.get('tyre')}' gives none "
                         '(give radius > 0 m)', where=path)
    return r



# ----------------------------------------------------------------------------------------------
# validation


def _num(d: dict[str, Any], key: str, path: str, lo: float | None = None, hi: float | None = None,
         lo_open: bool = True, hi_open: bool = True, unit: str = '') -> float:
    v = require(d, key, path)
    if isinstance(v, (dict, list, str)):
        raise InputError(f'{key} must be a number', where=path)
    bad = ((lo is not None and (v < lo or (lo_open and v == lo)))
           or (hi is not None and (v > hi or (hi_open and v == hi))))
    if bad:
        left = ('(' if lo_open else '[') + ('-inf' if lo is None else f'{lo:g}')
        right = ('inf' if hi is None else f'{hi:g}') + (')' if hi_open else ']')
        raise InputError(f'{key} = {v:g} out of range, accepted {left}, {right}{unit}',
                         where=path)
    return v


def _str(d: dict[str, Any], key: str, path: str, choices: Sequence[str] | None = None) -> str:
    v = require(d, key, path)
    if not isinstance(v, str) or not v:
        raise InputError(f'{key} must be a name (string)', where=path)
    if choices is not None and v not in choices:
        raise InputError(f"{key} = '{v}' unknown, accepted: {' | '.join(choices)}", where=path)
    return v


def _point(d: dict[str, Any], key: str, path: str, above_ground: bool = True) -> list[float]:
    v = require(d, key, path)
    if not isinstance(v, list) or len(v) != 2:
        raise InputError(f'{key} must be a point [x, z] (m)', where=path)
    if above_ground and v[1] <= 0.0:
        raise InputError(f'{key} = {v} is below the ground: accepted z > 0 m', where=path)
    return v


def _inertia(d: dict[str, Any], key: str, path: str, massless: bool = False) -> Any:
    v = require(d, key, path)
    if not isinstance(v, dict):
        raise InputError(f'{key} must be a mapping {{ixx, iyy, izz, ixz}} (kg m^2)', where=path)
    for k in ('ixx', 'iyy', 'izz', 'ixz'):
        _num(d, f'{key}.{k}', path, unit=' kg m^2')
    for k in ('ixx', 'iyy', 'izz'):
        if v[k] < 0.0:
            raise InputError(f'{key}.{k} = {v[k]:g} out of range, accepted >= 0 kg m^2',
                             where=path)
    mat = inertia_matrix(v)
    eig = np.linalg.eigvalsh(mat)
    scale = max(1.0, float(np.abs(mat).max()))
    if eig.min() < -_TOL * scale:
        raise InputError(f'{key} is not positive semi-definite (principal moments '
                         f'{", ".join(f"{e:.4g}" for e in eig)} kg m^2; need '
                         'ixx*izz >= ixz^2)', where=path)
    a, b, c = sorted(eig)
    if c > a + b + 1e-9 * scale:
        raise InputError(f'{key} violates the triangle inequality (principal moments '
                         f'{a:.4g}, {b:.4g}, {c:.4g} kg m^2: the largest must not exceed the '
                         'sum of the other two)', where=path)
    if massless and eig.max() > _TOL * scale:
        raise InputError(f'{key} must be 0 for a massless part (mass 0)', where=path)
    return v


def _body(d: dict[str, Any], key: str, path: str, com_key: str = 'com') -> float:
    massless_ok = key in MASSLESS_ALLOWED
    m = _num(d, f'{key}.mass', path, lo=0.0, lo_open=not massless_ok, hi=1e5, unit=' kg')
    _point(d, f'{key}.{com_key}', path, above_ground=m > 0.0)
    _inertia(d, f'{key}.inertia', path, massless=(m == 0.0))
    return m


def _compliance(d: dict[str, Any], path: str) -> None:
    """Check the optional joints frame_twist, rear_twist, rider_lean (SCHEMA.md)."""
    for joint in ('frame_twist', 'rear_twist', 'rider_lean'):
        if not contains(d, joint):
            continue
        if joint != 'rear_twist':    # the rear twist pivots at rear_unit.pivot
            _point(d, f'{joint}.pivot', path)
        _num(d, f'{joint}.stiffness', path, lo=0.0, unit=' N m/rad')
        _num(d, f'{joint}.damping', path, lo=0.0, lo_open=False, unit=' N m s/rad')
    if contains(d, 'rider_lean.upper_body') and lookup(d, 'rider.mass') > 0.0:
        # (riderless: the model ignores the lean joint)
        if contains(d, 'rider_lean.upper_body.mass_share'):
            _upper_body_shares(d, path)
        else:
            upper = _body(d, 'rider_lean.upper_body', path)
            rider = lookup(d, 'rider.mass')
            if not upper < rider:
                raise InputError(f'rider_lean.upper_body.mass = {upper:g} must be below '
                                 f'rider.mass = {rider:g} kg (it is a part of the rider)',
                                 where=path)
        _rider_remainder(d, path)


def _upper_body_shares(d: dict[str, Any], path: str) -> None:
    """Check the share form of ``rider_lean.upper_body`` (SCHEMA.md, "Compliance joints")."""
    key = 'rider_lean.upper_body'
    _num(d, f'{key}.mass_share', path, lo=0.0, hi=1.0, unit=' (share of rider.mass)')
    _point(d, f'{key}.com_offset', path, above_ground=False)
    _num(d, f'{key}.inertia_share', path, lo=0.0, hi=1.0, unit=' (share, -)')


def _point3(point: Sequence[float]) -> NDArray[np.float64]:
    return np.array([point[0], 0.0, point[1]], float)


def _steiner(mass: float, offset: NDArray[np.float64]) -> NDArray[np.float64]:
    """Parallel-axis term m (|d|^2 1 - d d^T) (kg m^2) of a mass at offset d (3,)."""
    return mass * (offset @ offset * np.eye(3) - np.outer(offset, offset))


RiderPart = tuple[float, NDArray[np.float64], NDArray[np.float64]]   # mass, com, inertia


def rider_parts(d: dict[str, Any]) -> tuple[RiderPart, ...]:
    """Return (mass, com (3,), inertia (3, 3)) of the rider and of its upper body (leaning).

    The upper body is given outright or as shares of the rider (SCHEMA.md): the numbers the
    model builds symbolically (:meth:`mp3_sim.vehicle_model.parameters.ParamReader.upper_body`).
    """
    m = float(lookup(d, 'rider.mass'))
    c = _point3(lookup(d, 'rider.com'))
    inertia = inertia_matrix(lookup(d, 'rider.inertia'))
    key = 'rider_lean.upper_body'
    if not contains(d, f'{key}.mass_share'):
        return (m, c, inertia), (float(lookup(d, f'{key}.mass')),
                                 _point3(lookup(d, f'{key}.com')),
                                 inertia_matrix(lookup(d, f'{key}.inertia')))
    share = float(lookup(d, f'{key}.mass_share'))
    offset = math.sqrt(float(np.trace(inertia)) / m) * _point3(lookup(d, f'{key}.com_offset'))
    rest = inertia - _steiner(share * m / (1.0 - share), offset)
    return (m, c, inertia), (share * m, c + offset,
                             float(lookup(d, f'{key}.inertia_share')) * rest)


def _rider_remainder(d: dict[str, Any], path: str) -> None:
    """Refuse an upper body that leaves the rest of the rider a non-physical inertia."""
    steiner = _steiner
    (m, c, inertia), (mu, cu, iu) = rider_parts(d)
    ml = m - mu
    cl = (m * c - mu * cu) / ml
    rest = inertia - iu - steiner(mu, cu - c) - steiner(ml, cl - c)
    eig = np.linalg.eigvalsh(rest)
    if eig.min() < -_TOL * max(1.0, float(np.abs(inertia).max())):
        problem = 'is not positive semi-definite'
    elif eig.max() > eig.sum() - eig.max() + 1e-9:
        problem = 'violates the triangle inequality'
    else:
        return
    raise InputError(f'the rest of the rider (rider minus rider_lean.upper_body) {problem} '
                     f'(principal moments {", ".join(f"{e:.4g}" for e in eig)} kg m^2): move '
                     'the upper body\'s mass centre closer to the rider\'s or change the '
                     'inertias', where=path)


def wheel_inertia(wheel: Mapping[str, Any]) -> tuple[float, float, float]:
    """Return ``(mass, ixx, iyy)`` of a wheel entry (a spin-only wheel: ``(0, 0, spin)``)."""
    if 'spin_inertia' in wheel:
        return 0.0, 0.0, wheel['spin_inertia']
    return wheel['mass'], wheel['ixx'], wheel['iyy']


def _wheel(d: dict[str, Any], key: str, path: str) -> float:
    _str(d, f'{key}.tyre', path)
    w = lookup(d, key)
    if 'spin_inertia' in w:
        # spin-only wheel: mass and diametral inertia belong to the carrying frame
        extra = [k for k in ('mass', 'ixx', 'iyy') if k in w]
        if extra:
            raise InputError(f'{key}.spin_inertia excludes {key}.{extra[0]} (a spin-only '
                             'wheel: its mass and diametral inertia are in its frame)',
                             where=path)
        _num(d, f'{key}.spin_inertia', path, lo=0.0, lo_open=False, hi=1e3, unit=' kg m^2')
    else:
        _num(d, f'{key}.mass', path, lo=0.0, hi=1e4, unit=' kg')
        ixx = _num(d, f'{key}.ixx', path, lo=0.0, hi=1e3, unit=' kg m^2')
        iyy = _num(d, f'{key}.iyy', path, lo=0.0, hi=1e3, unit=' kg m^2')
        if iyy > 2.0 * ixx + 1e-12:
            raise InputError(f'{key}.iyy = {iyy:g} violates the triangle inequality with '
                             f'ixx = izz = {ixx:g}: accepted iyy <= 2 ixx', where=path)
    if 'radius' in w:
        _num(d, f'{key}.radius', path, lo=0.0, hi=5.0, unit=' m (a wheel centre above the '
             'ground)')
    r = wheel_radius(w, key, path)
    if r <= 0.0:
        raise InputError(f'{key}: wheel centre below the ground (radius {r:g} m), accepted > 0',
                         where=path)
    if 'radius' in w and w.get('tyre') not in (None, 'noslip'):
        rt = tyre_radius(w['tyre'])
        if rt is not None and abs(rt - w['radius']) > 2e-3:
            warnings.warn(f'{path}: {key}.radius {w["radius"]:.4f} m differs from the '
                          f"UNLOADED_RADIUS {rt:.4f} m of tyre '{w['tyre']}'", stacklevel=3)
    return r


def _table(d: dict[str, Any], key: str, path: str) -> None:
    stroke = require(d, f'{key}.stroke', path)
    force = require(d, f'{key}.force', path)
    if not isinstance(stroke, list) or not isinstance(force, list):
        raise InputError(f'{key}.stroke and {key}.force must be lists of numbers', where=path)
    if len(stroke) != len(force) or len(stroke) < 2:
        raise InputError(f'{key}: stroke and force need the same length >= 2 '
                         f'(got {len(stroke)} and {len(force)})', where=path)
    if any(b <= a for a, b in zip(stroke, stroke[1:])):
        raise InputError(f'{key}.stroke must be strictly increasing (m)', where=path)
    if any(b < a for a, b in zip(force, force[1:])):
        raise InputError(f'{key}.force is not monotonic: accepted non-decreasing with stroke '
                         '(N)', where=path)
    if not stroke[0] <= 0.0 <= stroke[-1]:
        raise InputError(f'{key}.stroke must span 0 (the reference position), got '
                         f'[{stroke[0]:g}, {stroke[-1]:g}] m', where=path)


def _length(a: Sequence[float], b: Any) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def _aero(d: dict[str, Any], path: str) -> None:
    _num(d, 'aero.rho', path, lo=0.0, lo_open=False, hi=10.0, unit=' kg/m^3')
    _num(d, 'aero.cd_area', path, lo=0.0, lo_open=False, hi=100.0, unit=' m^2')
    _point(d, 'aero.centre_of_pressure', path)


def frame(d: dict[str, Any], arch: str, path: str) -> str:
    """Return ``frame`` (default 'suspended'); a rigid frame has no suspension sections."""
    if 'frame' not in d:
        return 'suspended'
    kind = _str(d, 'frame', path, FRAMES if arch == 'two_wheeler' else ('suspended',))
    if kind == 'rigid':
        extra = [k for k in SUSPENSION_SECTIONS if k in d]
        if extra:
            raise InputError(f"{extra[0]} given for 'frame: rigid' (a rigid-frame two-wheeler "
                             f"has no {', '.join(SUSPENSION_SECTIONS)})", where=path)
    return kind


def validate(d: dict[str, Any], arch: str, path: str) -> None:
    """Check a collapsed tree against SCHEMA.md; raise InputError on the first problem."""
    _num(d, 'gravity', path, lo=0.0, hi=100.0, unit=' m/s^2')
    wheelbase = _num(d, 'wheelbase', path, lo=0.0, hi=10.0, unit=' m')
    _num(d, 'steering.caster', path, lo=0.0, hi=MAX_CASTER,
         unit=' rad (0 < caster < 60 deg)')
    _num(d, 'steering.trail', path, lo=0.0, hi=1.0, unit=' m')
    _num(d, 'steering.damping', path, lo=0.0, lo_open=False, unit=' N m s/rad')
    _body(d, 'steering.handlebar', path)
    _wheel(d, 'rear_wheel', path)
    _body(d, 'main_body', path)
    front_radius = _wheel(d, 'front_wheel', path)
    if arch == 'whipple':
        return
    if frame(d, arch, path) == 'rigid':
        _body(d, 'rider', path)
        _aero(d, path)
        return
    rear_radius = wheel_radius(d['rear_wheel'], 'rear_wheel', path)
    _body(d, 'rear_unit', path)
    pivot = _point(d, 'rear_unit.pivot', path)
    if _length(pivot, [0.0, rear_radius]) < 1e-3:
        raise InputError('rear_unit.pivot coincides with the rear axle: a lever of zero '
                         'length (accepted: distance > 1 mm)', where=path)
    unit_point = _point(d, 'rear_suspension.unit_point', path)
    body_point = _point(d, 'rear_suspension.body_point', path)
    if _length(unit_point, body_point) < 1e-3:
        raise InputError('rear_suspension.unit_point and body_point coincide: a unit of zero '
                         'length (accepted: distance > 1 mm)', where=path)
    _table(d, 'rear_suspension.spring', path)
    _num(d, 'rear_suspension.damping', path, lo=0.0, lo_open=False, unit=' N s/m')
    _body(d, 'rider', path)
    kind = _str(d, 'front_suspension.type', path,
                ('lever', 'telescopic') if arch == 'two_wheeler' else ('lever',))
    if kind == 'lever':
        lever_pivot = _point(d, 'front_suspension.lever_pivot', path)
        if _length(lever_pivot, [wheelbase, front_radius]) < 1e-3:
            raise InputError('front_suspension.lever_pivot coincides with the front axle '
                             f'[{wheelbase:g}, {front_radius:g}]: a lever of zero length '
                             '(accepted: distance > 1 mm)', where=path)
    _body(d, 'front_suspension.lever', path)
    _body(d, 'front_suspension.steered', path)
    _table(d, 'front_suspension.spring', path)
    _num(d, 'front_suspension.damping', path, lo=0.0, lo_open=False, unit=' N s/m')
    _aero(d, path)
    _compliance(d, path)
    if arch == 'three_wheeler':
        track = _num(d, 'track', path, lo=0.0, hi=5.0, unit=' m')
        _num(d, 'four_link.tube_offset', path, lo=0.0, lo_open=False, hi=0.5 * track,
             unit=f' m (0 <= tube_offset < track/2 = {0.5 * track:g} m)')
        _body(d, 'four_link.upper_arm', path, com_key='pivot')
        _body(d, 'four_link.lower_arm', path, com_key='pivot')
        _body(d, 'four_link.tube', path)
