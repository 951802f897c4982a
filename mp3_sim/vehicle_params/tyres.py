# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""A vehicle's tyres resolved once: file, kind, overrides and the loaded tyre model.

:func:`resolve_tyres` turns each wheel's ``tyre`` entry and its coefficient overrides
(``<wheel>.tyre_overrides``, :mod:`mp3_sim.vehicle_params.ranges`) into one
:class:`WheelTyre`; :class:`~mp3_sim.vehicle_params.Vehicle` holds them as ``tyres``, and the
models use that value (:func:`mp3_sim.tyre_adapter.load_vehicle_tyres`) instead of reading
the vehicle data again. The kind comes from :func:`mp3_sim.tyre.tyre_kind` (the one detector),
the overrides are checked by :func:`mp3_sim.tyre.overrides.check_tyre_override` (the one
check) when the tyre is loaded, and each file is parsed once (:mod:`mp3_sim.yaml_io`).
"""

from typing import Dict, NamedTuple

from mp3_sim.errors import InputError
from mp3_sim.tyre import TyreModel, resolve_tyre_path, tyre_kind
from mp3_sim.tyre.overrides import load_tyre_with
from mp3_sim.vehicle_params.ranges import TYRE_OVERRIDES, tyre_name

#: Wheel label -> vehicle section of its tyre.
WHEEL_SECTIONS = {'rear': 'rear_wheel', 'front': 'front_wheel'}


class WheelTyre(NamedTuple):
    """The tyre of one wheel, resolved: what the model of the wheel uses."""

    wheel: str            #: 'rear' or 'front'
    name: str             #: the vehicle file's ``<wheel>.tyre`` entry
    path: str             #: the tyre file
    kind: str             #: 'tir', 'linear' or 'mfmc' (:func:`mp3_sim.tyre.tyre_kind`)
    overrides: dict       #: {file key: value} applied to the file's coefficients
    model: TyreModel      #: the loaded tyre, overrides applied


def resolve_tyres(data: dict, where: str) -> Dict[str, WheelTyre]:
    """Return ``{'rear': WheelTyre, 'front': WheelTyre}`` of a vehicle's collapsed ``data``.

    Empty for a vehicle without tyre files (the Whipple bicycle's non-slipping wheels).
    Raises InputError naming the wheel (``where``: the vehicle file) when a tyre cannot be
    loaded, or naming the key of a bad override.
    """
    out = {}
    for wheel, section in WHEEL_SECTIONS.items():
        name = tyre_name(data, section)
        if name is None:
            continue
        overrides = dict(data[section].get(TYRE_OVERRIDES) or {})
        try:
            path = resolve_tyre_path(name)
            model = load_tyre_with(name, overrides)
        except InputError:
            raise
        except (OSError, KeyError) as exc:
            raise InputError(f'{section}.tyre: cannot load tyre {name!r} ({exc})', where)
        out[wheel] = WheelTyre(wheel, name, path, tyre_kind(path), overrides, model)
    return out
