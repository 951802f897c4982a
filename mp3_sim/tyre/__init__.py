# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The tyre layer: Magic Formula 5.2/6.1/6.2 (``.tir``), MF-MC motorcycle and linear tyres (YAML).

Quick use (ISO-W axes, SI units, radians; see :mod:`mp3_sim.tyre.base` for the signs)::

    from mp3_sim.tyre import load_tyre
    tyre = load_tyre('mp3_front_120_70_12')        # bare name -> config/tyres/<name>.*
    fx, fy, mz, mx, my = tyre.forces(fz, kappa, alpha, gamma, vx)
    sigma_kappa, sigma_alpha = tyre.relaxation_lengths(fz, vx, gamma)
    dstate = tyre.slip_state_rhs(state, vsx, vsy, vx, fz, gamma)    # state = [u, v] (m)
    kappa_t, alpha_t = tyre.transient_slips(state, vx, fz, gamma)

Modules: :mod:`.tir` (reader/writer, units), :mod:`.magic_formula` (MF 5.2/6.x),
:mod:`.mfmc` (Sharp 2004 motorcycle MF and its YAML format), :mod:`.linear` (constant
stiffnesses with Sharp 1971's lagged side force, its YAML format), :mod:`.relaxation` (transient
state equations), :mod:`.contact` (toroidal contact geometry), :mod:`.fit` (least-squares
fit of a ``.tir`` to any tyre model). No ROS imports.
"""

import os

from mp3_sim.errors import InputError
from mp3_sim.paths import config_dir
from mp3_sim.tyre.base import TyreModel
from mp3_sim.tyre.contact import toroidal_contact
from mp3_sim.tyre.linear import LinearTyre
from mp3_sim.tyre.linear import FORMAT as LINEAR_FORMAT
from mp3_sim.tyre.magic_formula import MagicFormulaTyre
from mp3_sim.tyre.mfmc import MFMCTyre
from mp3_sim.tyre.tir import read_tir

__all__ = ['load_tyre', 'resolve_tyre_path', 'tyre_dir', 'tyre_kind', 'list_tyres', 'TyreModel',
           'MagicFormulaTyre', 'MFMCTyre', 'LinearTyre', 'toroidal_contact', 'TYRE_KINDS']

#: The kinds of tyre file, as :func:`tyre_kind` names them.
TYRE_KINDS = ('tir', 'linear', 'mfmc')

_EXTENSIONS = ('.tir', '.yaml', '.yml')


def tyre_dir() -> str:
    """Return the directory of the shipped tyre files (:func:`mp3_sim.paths.config_dir`)."""
    return config_dir('tyres')


def list_tyres() -> list[str]:
    """Return the paths of every shipped tyre file."""
    d = tyre_dir()
    if not os.path.isdir(d):
        return []
    return sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith(_EXTENSIONS))


def resolve_tyre_path(path_or_name: str) -> str:
    """Return the file for a path, or for a bare name in config/tyres (with or without suffix)."""
    name = os.fspath(path_or_name)
    if os.path.isfile(name):
        return name
    d = tyre_dir()
    candidates = [os.path.join(d, name)] + [os.path.join(d, name + e) for e in _EXTENSIONS]
    for c in candidates:
        if os.path.isfile(c):
            return c
    known = ', '.join(os.path.splitext(os.path.basename(p))[0] for p in list_tyres())
    raise InputError(f'no such tyre file (shipped tyres: {known})', name)


def _yaml_format(head: str) -> str | None:
    """Return the value of a top-level ``format:`` line in the start of a YAML file."""
    for line in head.splitlines():
        if line.startswith('format:'):
            return line.split(':', 1)[1].split('#', 1)[0].strip().strip('\'"')
    return None


def tyre_kind(path: str) -> str:
    """Return the kind of the tyre file ``path``: 'tir', 'linear' or 'mfmc' (the one detector).

    A ``.tir`` file, or a file of another extension than ``.yaml``/``.yml`` holding a TNO
    ``[MODEL]`` or ``[MDI_HEADER]`` section, is 'tir' (Magic Formula 5.2/6.x); a YAML file
    with ``format: mp3_stability/linear/1`` is 'linear'; any other YAML file is 'mfmc'.

    Examples
    --------
    >>> tyre_kind(resolve_tyre_path('sharp1971_front'))
    'linear'
    """
    if path.lower().endswith('.tir'):
        return 'tir'
    with open(path, encoding='utf-8', errors='replace') as fh:
        head = fh.read()
    if not path.lower().endswith(('.yaml', '.yml')) and (
            '[MODEL]' in head.upper() or '[MDI_HEADER]' in head.upper()):
        return 'tir'
    return 'linear' if _yaml_format(head) == LINEAR_FORMAT else 'mfmc'


def load_tyre(path_or_name: str, side: str | None = None) -> TyreModel:
    """Load a tyre file and return its :class:`TyreModel`.

    ``path_or_name`` is a path, or a bare name resolved in ``config/tyres/``. The kind
    (:func:`tyre_kind`) decides the model: 'tir' a :class:`MagicFormulaTyre` (FITTYP
    5.2/6.1/6.2), 'mfmc' an :class:`MFMCTyre`, 'linear' (``format: mp3_stability/linear/1``)
    a :class:`LinearTyre`.
    ``side`` ('left'/'right') mounts the tyre on that side; it is mirrored when the file's
    TYRESIDE is the other one. Bad files raise :class:`mp3_sim.errors.InputError`.

    Examples
    --------
    >>> load_tyre('mp3_front_120_70_12', side='left')
    <MFMCTyre MF-MC 'mp3_front_120_70_12'>
    >>> load_tyre('no_such_tyre')
    Traceback (most recent call last):
    ...
    mp3_sim.errors.InputError: no_such_tyre: no such tyre file (shipped tyres: ...)
    """
    path = resolve_tyre_path(path_or_name)
    name = os.path.splitext(os.path.basename(path))[0]
    kind = tyre_kind(path)
    tyre: TyreModel
    if kind == 'tir':
        tyre = MagicFormulaTyre(read_tir(path), name=name)
    elif kind == 'linear':
        tyre = LinearTyre.from_file(path, name=name)
    else:
        tyre = MFMCTyre.from_file(path, name=name)
    if side is not None:
        tyre.mirror(side)
    return tyre
