# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""YAML files parsed once per file version, with libyaml's parser where PyYAML has it.

A vehicle load reads the vehicle file and its tyre files, then the loader's range check, the
tyre loader and the model read the tyre files again: every reader here goes through
:func:`load_yaml_file`, which parses a file once per version (path, modification time, size)
and hands out private copies. PyYAML's C parser (``CSafeLoader``, libyaml) builds the same
Python objects as the pure-Python ``SafeLoader`` (same safe constructor and resolver) about ten
times faster; without libyaml the pure-Python one is used.
"""

import copy
import functools
import os
from typing import Any

import yaml

#: The safe loader: libyaml's parser when PyYAML was built with it, else pure Python.
SAFE_LOADER = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)


def parse_yaml(text: str) -> Any:
    """Parse YAML text with the safe loader (:data:`SAFE_LOADER`); ``yaml.YAMLError`` if bad.

    Examples
    --------
    >>> parse_yaml('a: {value: 1.5, source: "x"}')
    {'a': {'value': 1.5, 'source': 'x'}}
    """
    return yaml.load(text, Loader=SAFE_LOADER)


def load_yaml_file(path: str) -> Any:
    """Return the parsed YAML of the file ``path`` (a private copy; parsed once per version).

    Raises ``OSError`` when the file cannot be read and ``yaml.YAMLError`` when it is not YAML;
    the callers turn them into one-line errors naming the file.
    """
    stat = os.stat(path)
    return copy.deepcopy(_parsed(os.path.realpath(path), stat.st_mtime_ns, stat.st_size))


@functools.lru_cache(maxsize=128)
def _parsed(path: str, _mtime_ns: int, _size: int) -> Any:
    with open(path, encoding='utf-8') as fh:
        return parse_yaml(fh.read())
