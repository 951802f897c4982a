# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Find and load vehicle files: shipped names or paths, our schema or the Meijaard format."""

import os
from collections.abc import Mapping

from mp3_sim.errors import InputError
from mp3_sim.paths import config_dir
from mp3_sim.vehicle_params.collapse import collapse, read_yaml
from mp3_sim.vehicle_params.meijaard import from_meijaard
from mp3_sim.vehicle_params.ranges import check_file_ranges
from mp3_sim.vehicle_params.schema import validate
from mp3_sim.vehicle_params.vehicle import Vehicle

ARCHITECTURES = ('three_wheeler', 'two_wheeler', 'whipple')


def vehicle_names() -> list[str]:
    """Return the names of the shipped vehicles (``config/vehicles/*.yaml``)."""
    folder = os.path.join(config_dir(), 'vehicles')
    if not os.path.isdir(folder):
        return []
    return sorted(f[:-5] for f in os.listdir(folder) if f.endswith('.yaml'))


def resolve_vehicle_path(name_or_path: str | os.PathLike[str]) -> str:
    """Map a bare vehicle name (``mp3``) or a file path to an existing file path."""
    text = os.fspath(name_or_path)
    is_path = (os.sep in text or '/' in text or text.endswith(('.yaml', '.yml'))
               or os.path.isfile(text))
    if is_path:
        if not os.path.isfile(text):
            raise InputError('vehicle file not found', where=text)
        return os.path.abspath(text)
    path = os.path.join(config_dir(), 'vehicles', text + '.yaml')
    if not os.path.isfile(path):
        raise InputError(f"unknown vehicle '{text}' (shipped: {', '.join(vehicle_names())}; "
                         'or give a path to a .yaml file)')
    return path


def load_vehicle(name_or_path: str | os.PathLike[str],
                 overrides: Mapping[str, object] | list[str] | tuple[str, ...] | None = None
                 ) -> Vehicle:
    """Load, convert and validate a vehicle file; apply ``overrides``; return a Vehicle.

    ``name_or_path``: a shipped vehicle's name (``'mp3'`` -> ``config/vehicles/mp3.yaml``) or
    a path to a file in our schema (``SCHEMA.md``) or in the Meijaard 2007 format.
    ``overrides``: see :meth:`Vehicle.with_overrides`. Raises InputError on bad input.

    >>> mp3 = load_vehicle('mp3')
    >>> mp3.name, mp3.architecture, mp3.get('rider.mass')     # SI units: kg
    ('mp3', 'three_wheeler', 75.0)
    >>> load_vehicle('mp3', {'rider.mass': 95.0}).get('rider.mass')
    95.0
    """
    path = resolve_vehicle_path(name_or_path)
    raw = read_yaml(path)
    if 'parameters' in raw and 'architecture' not in raw:
        data, sources = from_meijaard(raw, path)
    else:
        data, sources = collapse(raw, path)
        arch = data.get('architecture')
        if arch is None:
            raise InputError('missing key architecture (accepted: three_wheeler | two_wheeler;'
                             ' whipple files use the Meijaard format)', where=path)
        if arch not in ARCHITECTURES:
            raise InputError(f"architecture = '{arch}' unknown, accepted: "
                             f"{' | '.join(ARCHITECTURES)}", where=path)
    _anchor_tyre_paths(raw, data, os.path.dirname(path))
    arch = data['architecture']
    if not isinstance(data.get('name'), str):
        data['name'] = os.path.splitext(os.path.basename(path))[0]
        sources['name'] = None
    validate(data, arch, path)
    check_file_ranges(raw, data, path)      # a nominal outside its range is refused (SCHEMA.md)
    vehicle = Vehicle(data['name'], arch, path, data, sources)
    if overrides:
        return vehicle.with_overrides(overrides)
    vehicle.tyres    # each tyre resolved once, here (file, kind, overrides, model)
    return vehicle


def _anchor_tyre_paths(raw: dict, data: dict, folder: str) -> None:
    """Make a relative tyre path name the file beside the vehicle file, if there is one.

    So a vehicle file and its own tyre files (as ``calibrate`` writes them) move together. A
    bare name (``mp3_rear_130_70_12``) and a path with no such file beside the vehicle file keep
    their meaning (config/tyres, then the working directory).
    """
    for section in ('rear_wheel', 'front_wheel'):
        entry = data.get(section, {}).get('tyre') if isinstance(data.get(section), dict) else None
        if not isinstance(entry, str) or os.path.isabs(entry):
            continue
        if not (os.sep in entry or '/' in entry or entry.endswith(('.tir', '.yaml', '.yml'))):
            continue
        beside = os.path.join(folder, entry)
        if not os.path.isfile(beside):
            continue
        data[section]['tyre'] = beside
        held = raw.get(section, {}).get('tyre') if isinstance(raw.get(section), dict) else None
        if isinstance(held, dict) and 'value' in held:
            held['value'] = beside
        elif held is not None:
            raw[section]['tyre'] = beside
