# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Dotted keys into nested mappings (``'steering.damping'``): the one accessor of the project.

Vehicle files, their collapsed trees and the model builder all address values by dotted key;
these four functions are the only place that walks such a tree.
"""

from collections.abc import Iterator, Mapping, MutableMapping
from typing import Any

from mp3_sim.errors import InputError

#: Marker for "no default given": :func:`lookup` then raises KeyError.
MISSING = object()
_ABSENT = object()


def lookup(tree: Mapping[str, Any], dotted: str, default: object = MISSING) -> Any:
    """Return the value at ``dotted`` in the nested mapping ``tree``.

    Parameters
    ----------
    tree : dict
        Nested mapping (e.g. :attr:`mp3_sim.vehicle_params.Vehicle.data`).
    dotted : str
        Key path, parts separated by dots (``'rear_suspension.spring.stroke'``).
    default : object, optional
        Returned when the key is absent; without it a missing key raises ``KeyError(dotted)``.

    Returns
    -------
    object
        The subtree or leaf (float, list of floats, string) at that key.

    Examples
    --------
    >>> tree = {'steering': {'damping': 8.0, 'lock': [-0.6, 0.6]}}
    >>> lookup(tree, 'steering.damping')
    8.0
    >>> lookup(tree, 'steering.stiffness', default=0.0)
    0.0
    >>> sorted(leaf_keys(tree))
    ['steering.damping', 'steering.lock']
    """
    node: Any = tree
    for part in dotted.split('.'):
        if not isinstance(node, dict) or part not in node:
            if default is MISSING:
                raise KeyError(dotted)
            return default
        node = node[part]
    return node


def contains(tree: Mapping[str, Any], dotted: str) -> bool:
    """Tell whether ``dotted`` names a key (leaf or subtree) of ``tree``."""
    return lookup(tree, dotted, _ABSENT) is not _ABSENT


def require(tree: Mapping[str, Any], dotted: str, where: str | None = None) -> Any:
    """Return the value at ``dotted``; a missing key is an :class:`InputError` naming it.

    ``where`` is the file (or other origin) named in the error message.

    Examples
    --------
    >>> require({'mass': 220.0}, 'mass')
    220.0
    >>> require({'mass': 220.0}, 'inertia.ixx', where='mp3.yaml')
    Traceback (most recent call last):
    ...
    mp3_sim.errors.InputError: mp3.yaml: missing key inertia.ixx
    """
    try:
        return lookup(tree, dotted)
    except KeyError:
        raise InputError(f'missing key {dotted}', where=where) from None


def assign(tree: MutableMapping[str, Any], dotted: str, value: object) -> None:
    """Set the (existing) key ``dotted`` of ``tree`` to ``value``."""
    *parents, last = dotted.split('.')
    node: Any = tree
    for part in parents:
        node = node[part]
    node[last] = value


def leaf_keys(tree: Mapping[str, Any], prefix: str = '') -> Iterator[str]:
    """Yield the dotted key of every leaf (non-mapping value) of ``tree``."""
    for key, value in tree.items():
        dotted = f'{prefix}.{key}' if prefix else key
        if isinstance(value, dict):
            yield from leaf_keys(value, dotted)
        else:
            yield dotted

