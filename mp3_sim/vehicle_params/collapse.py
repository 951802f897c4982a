# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Collapse a raw vehicle YAML tree: every ``{value: x, source: "..."}`` leaf to its value.

:func:`collapse` returns two trees of the same shape: the values (floats, lists of floats,
strings) and the source strings (``None`` for plain-string entries).
"""

import math
from typing import Any

import yaml

from mp3_sim.errors import InputError
from mp3_sim.yaml_io import load_yaml_file


def read_yaml(path: str) -> dict[str, Any]:
    """Return the top-level mapping of the YAML file ``path`` (InputError naming the line)."""
    try:
        raw = load_yaml_file(path)
    except OSError as exc:
        raise InputError(f'cannot read the file ({exc.strerror})', where=path) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, 'problem_mark', None) or getattr(exc, 'context_mark', None)
        where = f'{path}:{mark.line + 1}' if mark is not None else path
        problem = getattr(exc, 'problem', None) or str(exc).splitlines()[0]
        raise InputError(f'malformed YAML: {problem}', where=where) from None
    if not isinstance(raw, dict):
        raise InputError('the file must hold a YAML mapping at the top level', where=path)
    return raw



def number(x: object, path: str, key: str) -> float:
    """Return ``x`` as a finite float; InputError naming ``key`` otherwise."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise InputError(f'{key} must be a number, got {x!r}', where=path)
    x = float(x)
    if not math.isfinite(x):
        raise InputError(f'{key} must be finite, got {x}', where=path)
    return x


def collapse_value(v: object, path: str, key: str) -> float | str | list[float] | dict[str, float]:
    """Turn a ``value`` (number, list of numbers, flat mapping of numbers) into floats."""
    if isinstance(v, (list, tuple)):
        return [number(x, path, f'{key}[{i}]') for i, x in enumerate(v)]
    if isinstance(v, dict):
        return {str(k): number(x, path, f'{key}.{k}') for k, x in v.items()}
    if isinstance(v, str):
        return v
    return number(v, path, key)


def broadcast(value: Any, source: str) -> Any:
    """Return the source tree of ``value``: ``source`` per entry of a mapping, else itself."""
    if isinstance(value, dict):
        return {k: source for k in value}
    return source


def collapse(node: Any, path: str, key: str = '') -> tuple[Any, Any]:
    """Return ``(data, sources)`` for a raw YAML subtree; see the module docstring."""
    if isinstance(node, dict):
        if 'value' in node:
            value = collapse_value(node['value'], path, key)
            src = node.get('source')
            src = '' if src is None else str(src)
            return value, broadcast(value, src)
        data, srcs = {}, {}
        for k, v in node.items():
            sub = f'{key}.{k}' if key else str(k)
            data[str(k)], srcs[str(k)] = collapse(v, path, sub)
        return data, srcs
    if isinstance(node, str):
        return node, None
    if node is None:
        raise InputError(f'{key} has no value', where=path)
    value = collapse_value(node, path, key)
    return value, broadcast(value, '')
