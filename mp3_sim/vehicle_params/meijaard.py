# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Meijaard et al. (2007) benchmark files -> our schema: the ONE place z-down becomes z-up.

Proc. R. Soc. A 463, 1955-1982, Table 1: 26 numbers in axes x forward, y right, z down.
"""

import os
from collections.abc import Mapping
from typing import Any

from mp3_sim.errors import InputError
from mp3_sim.vehicle_params.collapse import number

#: The 26 numeric keys of the Meijaard benchmark format (``v``, the speed, is not a parameter
#: of the vehicle and is ignored if present).
MEIJAARD_KEYS = ('w', 'c', 'lambda', 'g',
                 'rR', 'mR', 'IRxx', 'IRyy',
                 'xB', 'zB', 'mB', 'IBxx', 'IByy', 'IBzz', 'IBxz',
                 'xH', 'zH', 'mH', 'IHxx', 'IHyy', 'IHzz', 'IHxz',
                 'rF', 'mF', 'IFxx', 'IFyy')


def _read_parameters(raw: Mapping[str, Any], path: str) -> tuple[dict[str, float], dict[str, str]]:
    """Return the 26 numbers and their source strings (dicts keyed as in Table 1)."""
    params = raw['parameters']
    if not isinstance(params, dict):
        raise InputError('parameters must be a mapping of the benchmark keys', where=path)
    p, src = {}, {}
    file_src = raw.get('source') or 'Meijaard et al. 2007, Proc. R. Soc. A 463, Table 1'
    for k in MEIJAARD_KEYS:
        if k not in params:
            raise InputError(f'missing key parameters.{k}', where=path)
        node = params[k]
        if isinstance(node, dict):
            if 'value' not in node:
                raise InputError(f'missing key parameters.{k}.value', where=path)
            s = node.get('source')
            node = node['value']
        else:
            s = None
        p[k] = number(node, path, f'parameters.{k}')
        src[k] = f'{s or file_src} ({os.path.basename(path)} parameters.{k})'
    return p, src


def from_meijaard(raw: Mapping[str, Any], path: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """Convert a Meijaard-format file (x fwd, y right, z DOWN) to our z-up schema.

    Our axes are theirs rotated 180 deg about x (y -> -y, z -> -z). Hence: heights
    z = -z_M; the diagonal inertia components are unchanged; the tensor component
    Ixz = -Ixz_M (Meijaard Table 1 gives the tensor component, not minus the product; an
    x-z component changes sign when exactly one of x, z flips). Steer and roll senses are
    the model's business (docs/conventions.md), not the data's.
    """
    p, src = _read_parameters(raw, path)

    def s(*keys: str, note: str = '') -> str:
        return '; '.join(src[k] for k in keys) + (f'; {note}' if note else '')

    flip = 'z-down to z-up: z = -z_Meijaard'
    flip_i = 'z-down to z-up (180 deg about x): ixz = -Ixz_Meijaard'

    def body(tag: str) -> tuple[dict[str, Any], dict[str, Any]]:
        m, x, z = p[f'm{tag}'], p[f'x{tag}'], -p[f'z{tag}']
        data = {'mass': m, 'com': [x, z],
                'inertia': {'ixx': p[f'I{tag}xx'], 'iyy': p[f'I{tag}yy'],
                            'izz': p[f'I{tag}zz'], 'ixz': -p[f'I{tag}xz']}}
        srcs = {'mass': s(f'm{tag}'), 'com': s(f'x{tag}', f'z{tag}', note=flip),
                'inertia': {'ixx': s(f'I{tag}xx'), 'iyy': s(f'I{tag}yy'),
                            'izz': s(f'I{tag}zz'), 'ixz': s(f'I{tag}xz', note=flip_i)}}
        return data, srcs

    def wheel(tag: str) -> tuple[dict[str, Any], dict[str, Any]]:
        data = {'tyre': 'noslip', 'radius': p[f'r{tag}'], 'mass': p[f'm{tag}'],
                'ixx': p[f'I{tag}xx'], 'iyy': p[f'I{tag}yy']}
        srcs = {'tyre': None, 'radius': s(f'r{tag}'), 'mass': s(f'm{tag}'),
                'ixx': s(f'I{tag}xx', note='izz = ixx (axisymmetric)'), 'iyy': s(f'I{tag}yy')}
        return data, srcs

    b, bs = body('B')
    h, hs = body('H')
    rw, rws = wheel('R')
    fw, fws = wheel('F')
    name = raw.get('name') if isinstance(raw.get('name'), str) else (
        os.path.splitext(os.path.basename(path))[0])
    data = {'name': name, 'architecture': 'whipple',
            'description': 'Carvallo-Whipple bicycle from a Meijaard 2007 format file',
            'gravity': p['g'], 'wheelbase': p['w'],
            'rear_wheel': rw, 'front_wheel': fw, 'main_body': b,
            'steering': {'caster': p['lambda'], 'trail': p['c'], 'damping': 0.0,
                         'handlebar': h}}
    sources = {'name': None, 'architecture': None, 'description': None,
               'gravity': s('g'), 'wheelbase': s('w'),
               'rear_wheel': rws, 'front_wheel': fws, 'main_body': bs,
               'steering': {'caster': s('lambda'), 'trail': s('c'),
                            'damping': 'Whipple model: no steering damping (Meijaard 2007)',
                            'handlebar': hs}}
    return data, sources
