# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The vehicle models' view of their tyres: which tyre sits on which wheel.

Wheels of a Meijaard-format (Whipple) bicycle are thin, rigid and do not slip; they have no
tyre file (the non-slipping wheel is a model option, not a tyre). Every other vehicle names a
tyre file per wheel, resolved once by the vehicle loader (``Vehicle.tyres``,
:mod:`mp3_sim.vehicle_params.tyres`: file, kind, overrides and the loaded model). The
contact geometry is :func:`mp3_sim.tyre.toroidal_contact`.
"""

from typing import TYPE_CHECKING, Any

from mp3_sim.errors import InputError

if TYPE_CHECKING:
    from mp3_sim.vehicle_params.vehicle import Vehicle

# Default gain of the non-slip dampers (N s/m): the Meijaard eigenvalues are reached with an
# error O(1/gain) (docs/numerics.md): measured max |dlambda| 5.6e-3, 5.6e-4, 5.5e-5 at gains
# 1e6, 1e7, 1e8 over 0.5-10 m/s, so 1e8 leaves a 20x margin on the 1e-3 requirement.
NOSLIP_GAIN = 1e8


class NoSlipWheel:
    """A thin rigid wheel that does not slip: only its radius matters."""

    crown_radius = 0.0

    def __init__(self, radius: float) -> None:
        """Wheel of ``radius`` (m)."""
        self.unloaded_radius = float(radius)


def load_vehicle_tyres(vehicle: 'Vehicle') -> dict[str, Any]:
    """Return the tyre models of a loaded Vehicle.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict
        ``'rear'``, ``'front'`` -> :class:`mp3_sim.tyre.TyreModel` (a :class:`NoSlipWheel` for
        the Whipple bicycle, with ``'noslip_gain'`` -> :data:`NOSLIP_GAIN`, N s/m).
    """
    if vehicle.architecture == 'whipple':
        return {'rear': NoSlipWheel(vehicle.get('rear_wheel.radius')),
                'front': NoSlipWheel(vehicle.get('front_wheel.radius')),
                'noslip_gain': NOSLIP_GAIN}
    resolved = vehicle.tyres      # resolved once by the loader (WheelTyre: file, kind, ...)
    missing = [w for w in ('rear', 'front') if w not in resolved]
    if missing:
        raise InputError(f'{missing[0]}_wheel.tyre: no tyre file (only a Meijaard-format '
                         'bicycle has non-slipping wheels)', vehicle.path)
    return {which: resolved[which].model for which in ('rear', 'front')}

