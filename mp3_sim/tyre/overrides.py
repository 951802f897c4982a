# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Tyre coefficients by file key, their ranges, and overridden copies of a tyre.

A vehicle addresses its tyres' coefficients as ``<wheel>.tyre.<file key>``, the file key being
the coefficient's place in its tyre file: ``<section>.<coefficient>`` in a sectioned file
(MF-MC YAML ``lateral.pKy1``, ``.tir`` ``LATERAL_COEFFICIENTS.PKY1``) or the key itself in a
flat file (linear tyre ``cornering_stiffness``); ``config/tyres/README.md``, "Ranges". This
module lists them (:func:`tyre_coefficients`, :func:`tyre_ranges`, :func:`tyre_sources`) and
builds a tyre with some of them replaced (:func:`load_tyre_with`), without changing the file.
"""

import copy
import functools
import math
import os
from typing import Any
from collections.abc import Mapping

from mp3_sim.errors import InputError
from mp3_sim.parameter_ranges import ParameterRange, file_ranges, section_file_ranges
from mp3_sim.parameter_ranges import tyre_unit as parameter_tyre_unit
from mp3_sim.tyre import (MagicFormulaTyre, MFMCTyre, TyreModel, load_tyre, resolve_tyre_path,
                          tyre_kind)
from mp3_sim.tyre.linear import KEYS as LINEAR_KEYS
from mp3_sim.tyre.linear import LinearTyre, read_linear
from mp3_sim.tyre.mfmc import read_mfmc
from mp3_sim.tyre.tir import read_tir
from mp3_sim.yaml_io import load_yaml_file

__all__ = ['tyre_coefficients', 'tyre_ranges', 'tyre_sources', 'tyre_unit', 'load_tyre_with',
           'check_tyre_override', 'is_tir', 'raw_yaml']

# Coefficients that must stay > 0 (the readers refuse them otherwise).
_POSITIVE = ('unloaded_radius', 'fz0', 'UNLOADED_RADIUS', 'FNOMIN', 'cornering_stiffness',
             'relaxation_length', 'longitudinal_stiffness', 'longitudinal_relaxation_length')


def is_tir(path: str) -> bool:
    """Tell whether a tyre file is a TNO (``.tir``) file rather than a YAML tyre file."""
    return _kind(str(path)) == 'tir'


def _kind(path: str) -> str:
    return tyre_kind(path)


def check_tyre_override(name: str, key: str, value: Any) -> float:
    """Return ``value`` as the float a tyre coefficient override may take (the one check).

    ``key`` must be a file key of tyre ``name`` (:func:`tyre_coefficients`); the value must be
    finite, and > 0 for the radius, the nominal load and the stiffnesses and relaxation lengths
    the readers require positive. Raises InputError naming the key otherwise.
    """
    path = resolve_tyre_path(name)
    if key not in tyre_coefficients(name):
        raise InputError(f"tyre '{name}' has no coefficient {key}", where=path)
    v = float(value)
    if not math.isfinite(v) or (key.rsplit('.', 1)[-1] in _POSITIVE and not v > 0.0):
        accepted = '> 0' if key.rsplit('.', 1)[-1] in _POSITIVE else 'a finite number'
        raise InputError(f'{key} = {v:g} out of range, accepted {accepted}', where=path)
    return v


def tyre_coefficients(name: str) -> dict[str, float]:
    """Return ``{file key: float}`` of every number of a tyre file, SI units (module doc)."""
    path = resolve_tyre_path(name)
    return dict(_coefficients(path, os.path.getmtime(path)))


@functools.lru_cache(maxsize=64)
def _coefficients(path: str, _mtime: float) -> dict[str, float]:
    # cached per file version: studies ask for the same tyre's coefficients many times
    kind = _kind(path)
    if kind == 'tir':
        return {f'{sec}.{k}': v for sec, keys in read_tir(path).sections.items()
                for k, v in keys.items() if isinstance(v, float)}
    if kind == 'linear':
        return {k: v for k, v in read_linear(path)[0].items() if isinstance(v, float)}
    return {f'{sec}.{k}': v for sec, keys in read_mfmc(path)[0].items()
            for k, v in keys.items() if v is not None}


def tyre_unit(path: str, key: str) -> str:
    """Return the SI unit of a file key of the tyre file ``path``."""
    if _kind(path) == 'linear':
        return LINEAR_KEYS.get(key, ('-',))[0]
    return parameter_tyre_unit(*key.split('.', 1)) if '.' in key else '-'


def tyre_sources(name: str) -> dict[str, str]:
    """Return ``{file key: source}`` of a YAML tyre file (own source, else its section's)."""
    path = resolve_tyre_path(name)
    if is_tir(path):
        return {}
    doc = _raw(path)
    out = {}
    for key, node in doc.items():
        if not isinstance(node, dict):
            continue
        if 'value' in node:          # a flat file's number
            out[key] = str(node.get('source', node.get('estimate', '')))
            continue
        for k, v in node.items():
            own = v.get('source', v.get('estimate')) if isinstance(v, dict) else None
            out[f'{key}.{k}'] = str(own if own is not None else node.get('source', ''))
    return out


def raw_yaml(path: str) -> dict[str, Any]:
    """Return the parsed YAML of ``path`` (a private copy; cached per file version)."""
    return _raw(path)


def _raw(path: str) -> Any:
    return load_yaml_file(path)


def tyre_ranges(name: str, prefix: str = '') -> list[ParameterRange]:
    """Return the :class:`ParameterRange` list of a tyre file (``[]`` for ``.tir`` files).

    Keys are ``prefix + <file key>``. A coefficient without its own source takes its section's
    ``source``. Raises InputError (file and key) on a bad range.
    """
    path = resolve_tyre_path(name)
    kind = _kind(path)
    if kind == 'tir':
        return []
    if kind == 'linear':
        return file_ranges(_raw(path), path, unit_of=lambda k: tyre_unit(path, k),
                           prefix=prefix)
    return section_file_ranges(_raw(path), path, prefix=prefix)


def load_tyre_with(name: str, overrides: Mapping[str, float],
                   side: str | None = None) -> TyreModel:
    """Load tyre ``name`` with ``overrides`` ``{file key: float}`` applied (module doc).

    The file is read as usual (:func:`mp3_sim.tyre.load_tyre`); the copy gets the new
    coefficients. An unknown key is an InputError naming it.
    """
    if not overrides:
        return load_tyre(name, side=side)
    path = resolve_tyre_path(name)
    overrides = {key: check_tyre_override(name, key, v) for key, v in overrides.items()}
    tyre_name = os.path.splitext(os.path.basename(path))[0]
    kind = _kind(path)
    tyre: TyreModel
    if kind == 'tir':
        tir = read_tir(path)
        for key, v in overrides.items():
            section, coefficient = key.split('.', 1)
            tir.set(section, coefficient, float(v))
        tyre = MagicFormulaTyre(tir, name=tyre_name)
    elif kind == 'linear':
        params, doc = read_linear(path)
        params.update({k: float(v) for k, v in overrides.items()})
        tyre = LinearTyre(params, doc, name=tyre_name, path=path)
    else:
        params, doc = read_mfmc(path)
        params = copy.deepcopy(params)
        for key, v in overrides.items():
            sec, k = key.split('.', 1)
            params[sec][k] = float(v)
        tyre = MFMCTyre(params, doc, name=tyre_name, path=path)
    if side is not None:
        tyre.mirror(side)
    return tyre
