# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""What makes two parameter sets one model structure: a key computed without building.

The symbolic model of a vehicle depends on its numbers only through the parameter vector p
(:mod:`.parameters`): a new parameter set of the same structure needs no symbolic rebuild and no
compile, only :meth:`Params.values`. Everything else the build reads is *structure*:

* the architecture and the model variant (a Whipple bicycle is always 'simplified');
* the vehicle file's layout: every key, the kind of every leaf, the length of every list,
  every string and flag (tyre names, ``front_suspension.type``, ``frame``), and the signs the
  build branches on (:data:`STRUCTURAL_SIGNS`: a riderless vehicle, rider mass 0, drops its
  lean joint);
* each tyre's kind and mounting (class, formula, side, mirroring, transient) and its non-numeric
  settings; for a tyre whose coefficients are not parameters (:data:`SYMBOLIC_TYRES`: MF-MC and
  linear YAML tyres are), every coefficient too, so that such a tyre's change is a new structure.

``test/test_structure_key.py`` checks the promise: sets with equal keys build identical CasADi
functions.
"""

import hashlib
import json
from typing import TYPE_CHECKING, Any

from mp3_sim.tyre.linear import LinearTyre
from mp3_sim.tyre.mfmc import MFMCTyre

if TYPE_CHECKING:
    from mp3_sim.vehicle_params.vehicle import Vehicle

#: Tyre classes whose coefficients enter the model as parameters -> the attribute holding them.
SYMBOLIC_TYRES: dict[type, str] = {MFMCTyre: 'p', LinearTyre: 'params'}
#: Vehicle-data keys that only carry numbers already applied elsewhere (tyre overrides enter
#: through the tyre; a spring table's rate scale through its forces).
NUMBERS_ONLY = ('tyre_overrides', 'force_rate_scale')
#: Numbers whose sign the build branches on (mp3_sim.vehicle_model.kinematics: the lean joint
#: exists only with a rider, mass > 0); every other number enters only through p.
STRUCTURAL_SIGNS = ('rider.mass',)


def _leaf(value: object) -> Any:
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        return 'number'
    if isinstance(value, (list, tuple)):
        return ['list', len(value), [_leaf(v) for v in value]]
    if isinstance(value, dict):
        return {str(k): _leaf(v) for k, v in sorted(value.items()) if k not in NUMBERS_ONLY}
    return type(value).__name__


def tyre_structure(tyre: object) -> Any:
    """Return the structure part of one tyre (JSON-ready): kind, mounting, settings.

    Coefficients of a :data:`SYMBOLIC_TYRES` tyre appear by name only; any other tyre object
    appears with all its numbers (its coefficients are constants of the model).
    """
    if isinstance(tyre, (int, float)):
        return 'number'
    head = [type(tyre).__name__, getattr(tyre, 'model', None), str(getattr(tyre, 'tyreside', '')),
            bool(getattr(tyre, 'mirrored', False)), bool(getattr(tyre, 'transient', True))]
    table = next((attr for cls, attr in SYMBOLIC_TYRES.items() if type(tyre) is cls), None)
    if table is None:
        numbers = {k: repr(v) for k, v in sorted(vars(tyre).items())}
        return head + [numbers]
    coefficients = getattr(tyre, table)
    settings = {k: (v if not isinstance(v, float) else 'number')
                for k, v in sorted(coefficients.items())}
    extra = {k: _leaf(v) for k, v in sorted(vars(tyre).items())
             if k not in (table, 'params', 'p', 'doc', 'name', 'path')
             and not isinstance(v, float)}
    return head + [settings, extra]


def structure_key(vehicle: 'Vehicle', variant: str, tyres: dict[str, Any]) -> str:
    """Hex digest naming the model structure of ``vehicle`` in ``variant`` with ``tyres``.

    Parameters
    ----------
    vehicle : Vehicle
        A loaded vehicle (any parameter values).
    variant : str
        'full' or 'simplified' (a Whipple bicycle's is always 'simplified').
    tyres : dict
        'rear', 'front' (and 'noslip_gain') -> tyre models, as
        :func:`mp3_sim.tyre_adapter.load_vehicle_tyres` gives them.

    Returns
    -------
    str
        64 hex digits; equal for two parameter sets exactly when they share one symbolic
        model (module docstring).

    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> from mp3_sim.tyre_adapter import load_vehicle_tyres
    >>> mp3 = load_vehicle('mp3')
    >>> heavy = mp3.with_overrides({'rider.mass': 95.0})
    >>> key = structure_key(mp3, 'simplified', load_vehicle_tyres(mp3))
    >>> key == structure_key(heavy, 'simplified', load_vehicle_tyres(heavy))
    True
    """
    if vehicle.architecture == 'whipple':
        variant = 'simplified'
    signs = {key: bool(vehicle.get(key, 0.0) > 0) for key in STRUCTURAL_SIGNS}
    doc = [vehicle.architecture, variant, _leaf(vehicle.data), signs,
           {k: tyre_structure(v) for k, v in sorted(tyres.items())}]
    return hashlib.sha256(json.dumps(doc, sort_keys=True, default=str).encode()).hexdigest()
