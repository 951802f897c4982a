# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""YAML parsed once per file version, by libyaml where PyYAML has it, to the same objects."""

import glob
import os

import pytest
import yaml

from conftest import REPO
from mp3_sim import yaml_io

SHIPPED = sorted(glob.glob(os.path.join(REPO, 'config', '**', '*.yaml'), recursive=True))


@pytest.mark.parametrize('path', SHIPPED, ids=lambda p: os.path.relpath(p, REPO))
def test_the_fast_loader_builds_what_pyyamls_safe_loader_builds(path):
    with open(path, encoding='utf-8') as fh:
        text = fh.read()
    # repr compares types too (1 and 1.0 are equal, their reprs are not)
    assert repr(yaml_io.parse_yaml(text)) == repr(yaml.safe_load(text))


def test_a_file_is_parsed_once_per_version_and_copies_are_private(tmp_path):
    path = tmp_path / 'x.yaml'
    path.write_text('a: [1, 2]\n')
    first = yaml_io.load_yaml_file(str(path))
    first['a'].append(3)                          # the caller's copy only
    assert yaml_io.load_yaml_file(str(path)) == {'a': [1, 2]}
    hits = yaml_io._parsed.cache_info().hits
    yaml_io.load_yaml_file(str(path))
    assert yaml_io._parsed.cache_info().hits == hits + 1
    path.write_text('a: [1, 2, 3, 4]\n')          # a new version (size changed) is read again
    assert yaml_io.load_yaml_file(str(path)) == {'a': [1, 2, 3, 4]}
