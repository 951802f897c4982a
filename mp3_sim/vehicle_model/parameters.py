# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The symbolic parameter vector of a model, and the reader that fills it from a vehicle file.

The compiled functions take the parameters as an input vector (docs/numerics.md), so one
library serves every parameter set of the same structure: each entry is a named SX symbol
with a getter that reads its number from a :class:`~mp3_sim.vehicle_params.Vehicle`.
"""

import copy
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, NamedTuple

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from mp3_sim.dotted import require
from mp3_sim.multibody import inertia_tensor
from mp3_sim.spring import pchip_slopes
from mp3_sim.vehicle_model.structure import SYMBOLIC_TYRES

if TYPE_CHECKING:
    from mp3_sim.vehicle_params.vehicle import Vehicle

#: A parameter's getter: ``(vehicle, tyres) -> value``, tyres as
#: :func:`mp3_sim.tyre_adapter.load_vehicle_tyres` gives them.
Getter = Callable[['Vehicle', dict[str, Any]], float]


class Params:
    """Symbolic parameter vector: each entry is named, and read from a Vehicle by a getter."""

    def __init__(self) -> None:
        """Start an empty vector."""
        self.names: list[str] = []
        self.syms: list[ca.SX] = []
        self.getters: list[Getter] = []
        self._by_name: dict[str, ca.SX] = {}   # one symbol per name, however often it is read

    def add(self, name: str, getter: Getter) -> ca.SX:
        """Register parameter ``name`` read by ``getter(vehicle, tyres)``; return its symbol.

        A name registered before returns its first symbol (the same value read twice).
        """
        if name in self._by_name:
            return self._by_name[name]
        symbol = self._by_name[name] = ca.SX.sym(name)
        self.names.append(name)
        self.syms.append(symbol)
        self.getters.append(getter)
        return symbol

    def key(self, key: str, default: float | None = None, index: int | None = None) -> ca.SX:
        """Register the vehicle-file value at dotted ``key`` (element ``index`` of a list).

        A missing key reads as ``default`` when one is given, else it is an InputError.
        """
        name = key if index is None else f'{key}[{index}]'

        def get(vehicle: 'Vehicle', tyres: dict[str, Any]) -> float:
            value = (vehicle.get(key, default) if default is not None
                     else require(vehicle.data, key, vehicle.path))
            return float(value if index is None else value[index])
        return self.add(name, get)

    def vector(self) -> ca.SX:
        """All symbols as one SX column."""
        return ca.vertcat(*self.syms) if self.syms else ca.SX(0, 1)

    def values(self, vehicle: 'Vehicle', tyres: dict[str, Any]) -> NDArray[np.float64]:
        """Numeric parameter vector for ``vehicle`` (same structure as when built)."""
        return np.array([get(vehicle, tyres) for get in self.getters], float)


class BodySection(NamedTuple):
    """Mass data of one body section of the vehicle file, as parameter symbols."""

    mass: ca.SX        #: kg
    com: ca.SX | None  #: mass centre, reference configuration (3,), m; None if not given
    inertia: ca.SX     #: 3x3 tensor about the mass centre, vehicle axes, kg m^2


class SpringTable(NamedTuple):
    """A tabulated spring as parameter symbols (one per table entry)."""

    stroke: list[ca.SX]  #: node strokes (m)
    force: list[ca.SX]   #: node forces (N)
    slope: list[ca.SX]   #: PCHIP node slopes dF/ds (N/m), read from the same table


class ParamReader:
    """Registers the vehicle-file values a model reads, in the order they are read.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle whose file decides which keys exist (structure); its numbers are read
        later by :meth:`Params.values`, so an override never changes the structure.
    """

    def __init__(self, vehicle: 'Vehicle') -> None:
        """Read from ``vehicle`` into a new :class:`Params`."""
        self.vehicle = vehicle
        self.params = Params()

    def has(self, key: str) -> bool:
        """Tell whether the vehicle file has the dotted ``key``."""
        return self.vehicle.has(key)

    def scalar(self, key: str, default: float | None = None) -> ca.SX:
        """Return the symbol of a number; ``default`` (a constant entry) when the key is absent."""
        if default is not None and not self.has(key):
            constant = float(default)
            return self.params.add(key, lambda vehicle, tyres: constant)
        return self.params.key(key)

    def point(self, key: str, y: float | ca.SX = 0.0) -> ca.SX:
        """Return a symmetry-plane point ``[x, z]`` of the file as an SX 3-vector (x, y, z)."""
        return ca.vertcat(self.params.key(key, index=0), y, self.params.key(key, index=1))

    def inertia(self, key: str) -> ca.SX:
        """Return the inertia tensor ``{ixx, iyy, izz, ixz}`` at ``key`` (3x3 SX, kg m^2)."""
        ixx = self.params.key(f'{key}.ixx')
        iyy = self.params.key(f'{key}.iyy')
        izz = self.params.key(f'{key}.izz')
        ixz = self.params.key(f'{key}.ixz', default=0.0)
        return inertia_tensor(ixx, iyy, izz, ixz)

    def wheel(self, key: str) -> tuple[ca.SX | float, ca.SX | float, ca.SX]:
        """Return ``(mass, ixx, iyy)`` of wheel ``key``; a spin-only wheel has mass, ixx 0.

        A spin-only wheel (``spin_inertia``, config/vehicles/SCHEMA.md) has its mass and
        diametral inertia in the frame that carries it.
        """
        if self.has(f'{key}.spin_inertia'):
            return 0.0, 0.0, self.params.key(f'{key}.spin_inertia')
        return (self.params.key(f'{key}.mass'), self.params.key(f'{key}.ixx'),
                self.params.key(f'{key}.iyy'))

    def section(self, key: str, y: float | ca.SX = 0.0,
                com_key: str = 'com') -> BodySection | None:
        """Return the :class:`BodySection` at ``key`` (mass centre at lateral ``y``), or None."""
        if not self.has(key):
            return None
        mass = self.params.key(f'{key}.mass')
        com = self.point(f'{key}.{com_key}', y) if self.has(f'{key}.{com_key}') else None
        return BodySection(mass, com, self.inertia(f'{key}.inertia'))

    def upper_body(self, rider: BodySection, key: str,
                   y: float | ca.SX = 0.0) -> BodySection | None:
        """Return the :class:`BodySection` of the rider's leaning part at ``key``.

        Either given outright (``mass``, ``com``, ``inertia``) or as shares of ``rider`` (a
        :class:`BodySection`; SCHEMA.md, "Compliance joints"): mass ``mass_share`` s times the
        rider's m; mass centre the rider's plus ``com_offset`` times the rider's radius of
        gyration sqrt((ixx + iyy + izz) / m); inertia ``inertia_share`` k times what the
        rider's inertia leaves after the two parts' parallel-axis terms,
        k (I - s m / (1 - s) S(d)), S(d) = |d|^2 1 - d d^T, d the upper body's offset. The rest
        of the rider then has (1 - k) times the same tensor: both parts are physical whenever
        I - P is, and under a rider mass or inertia scale they keep their proportions.
        """
        if not self.has(f'{key}.mass_share'):
            return self.section(key, y)
        share = self.params.key(f'{key}.mass_share')
        inertia = rider.inertia
        assert rider.com is not None, f'{key}: the rider section has no mass centre'
        gyration = ca.sqrt((inertia[0, 0] + inertia[1, 1] + inertia[2, 2]) / rider.mass)
        offset = self.point(f'{key}.com_offset')
        d = gyration * ca.vertcat(offset[0], 0, offset[2])
        parallel = share * rider.mass / (1 - share) * (ca.dot(d, d) * ca.SX.eye(3) - d @ d.T)
        k = self.params.key(f'{key}.inertia_share')
        return BodySection(share * rider.mass, rider.com + d, k * (inertia - parallel))

    def symbolic_tyre(self, which: str, tyre: Any) -> Any:
        """Return ``tyre`` with its coefficients as parameter symbols (same formulas).

        A copy of an MF-MC or linear tyre (:data:`.structure.SYMBOLIC_TYRES`) whose coefficient
        table and nominal load are symbols ``tyre_<which>.file.<coefficient>`` read from the
        vehicle's own tyres, so a tyre coefficient is a number like any other; other tyre
        kinds are returned unchanged (their coefficients stay constants of the structure).
        """
        table = next((attr for cls, attr in SYMBOLIC_TYRES.items() if type(tyre) is cls), None)
        if table is None:
            return tyre
        symbolic = copy.copy(tyre)

        def getter(key: str) -> Getter:
            return lambda vehicle, tyres: float(getattr(tyres[which], table)[key])
        setattr(symbolic, table, {
            key: (self.params.add(f'tyre_{which}.file.{key}', getter(key))
                  if isinstance(value, float) else value)
            for key, value in getattr(tyre, table).items()})
        symbolic.fz_nominal = self.tyre(which, 'fz_nominal')
        return symbolic

    def tyre(self, which: str, attr: str) -> ca.SX:
        """Return the symbol of tyre attribute ``attr`` of the ``'rear'``/``'front'`` tyre."""
        return self.params.add(f'tyre_{which}.{attr}',
                               lambda vehicle, tyres: float(getattr(tyres[which], attr)))

    def spring_table(self, key: str) -> SpringTable:
        """Return the :class:`SpringTable` at ``key`` (``stroke``/``force`` lists)."""
        count = len(self.vehicle.get(f'{key}.stroke'))
        stroke = [self.params.key(f'{key}.stroke', index=i) for i in range(count)]
        force = [self.params.key(f'{key}.force', index=i) for i in range(count)]

        def slope_getter(i: int) -> Getter:
            def get(vehicle: 'Vehicle', tyres: dict[str, Any]) -> float:
                return float(pchip_slopes(vehicle.get(f'{key}.stroke'),
                                          vehicle.get(f'{key}.force'))[i])
            return get
        slope = [self.params.add(f'{key}.slope[{i}]', slope_getter(i)) for i in range(count)]
        return SpringTable(stroke, force, slope)
