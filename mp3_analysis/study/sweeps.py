# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study's computations: models, speed grids, eigen sweeps, trims, the virtual driver.

Turning sweeps stop where the steady lean would pass the vehicles' 40 deg lean limit
(docs/data_sources.md), atan(v^2 / g R) <= 40 deg with the vehicle's own gravity: no steady
state exists beyond.
"""

import math
import os
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from mp3_analysis.driver_method import compare_with_trim
from mp3_analysis.modes.sweep import EigenSweep
from mp3_sim.codegen import compiler
from mp3_sim.model import Compiled, Model
from mp3_sim.vehicle_params import load_vehicle
from mp3_sim.trim import TrimResult, sweep as trim_sweep

VEHICLES = (('mp3', 'three-wheeler (mp3)'), ('scooter_2w', 'two-wheeler (scooter_2w)'))
LEAN_LIMIT = math.radians(40.0)
STRAIGHT_TOP = 50.0     # m/s, the highest straight-running speed examined

#: A set of vehicle overrides (``'steering_damping=2x'``...), None for the file's values.
Overrides = Sequence[str] | None


def turn_speed_limit(radius: float, gravity: float) -> float:
    """Highest speed (m/s) whose point-mass steady lean stays within the 40 deg lean limit."""
    return math.sqrt(abs(radius) * gravity * math.tan(LEAN_LIMIT))


class Study:
    """Runs the sweeps (cached) and keeps their results for figures, claims and report."""

    def __init__(self, out_dir: str, *, quick: bool = False,
                 log: Callable[[str], object] | None = None,
                 compiled: Compiled = 'auto') -> None:
        """Prepare the output folder; ``quick`` uses coarser speed grids (tests).

        ``compiled``: as :class:`mp3_sim.model.Model` ('auto': the compiled cache where a C
        compiler exists, else the virtual machine; the same numbers).
        """
        self.out: str = out_dir
        self.quick = quick
        self.compiled = compiled
        self.log: Callable[[str], object] = log or (
            lambda msg: print(msg, file=sys.stderr, flush=True))
        os.makedirs(out_dir, exist_ok=True)
        self.figures: list[tuple[str, str]] = []          # (file, caption)
        # key -> EigenSweep, trims or driver rows (the key's first item says which)
        self.results: dict[tuple[Any, ...], Any] = {}
        self.models: dict[tuple[str, str, tuple[str, ...]], Model] = {}

    def model(self, name: str, variant: str, overrides: Overrides = None) -> Model:
        """Return a Model of a shipped vehicle (compiled as the study says, :attr:`compiled`)."""
        key = (name, variant, tuple(overrides or ()))
        if key not in self.models:
            self.models[key] = Model(load_vehicle(name, overrides=list(overrides or [])),
                                     variant, compiled=self.compiled)
        return self.models[key]

    def label(self, variant: str) -> str:
        """Figure label of a variant: its name and each vehicle's degrees of freedom.

        The degrees of freedom are the independent generalized coordinates (pose and wheel
        spins included), e.g. ``full: mp3 14 DOF, scooter_2w 11 DOF``.
        """
        dofs = ', '.join(f'{name} {len(self.model(name, variant).definition.coords_independent)}'
                         ' DOF' for name, _label in VEHICLES)
        return f'{variant}: {dofs}'

    def gravity(self, name: str) -> float:
        """Gravity (m/s^2) of a shipped vehicle, from its file."""
        return float(self.model(name, 'simplified').vehicle.get('gravity'))

    def speeds(self, radius: float, name: str = 'mp3') -> list[float]:
        """Speed grid (m/s) for a radius: 1-50 m/s straight, up to the lean limit in turns."""
        if math.isinf(radius):
            step = 2.0 if self.quick else 0.5
            return list(np.arange(1.0, STRAIGHT_TOP + 1e-9, step))
        top = turn_speed_limit(radius, self.gravity(name))
        n = 6 if self.quick else 40
        return list(np.linspace(min(3.0, 0.4 * top), top, n))

    def eigen(self, name: str, variant: str, radius: float, overrides: Overrides = None
              ) -> EigenSweep:
        """EigenSweep (cached) of one vehicle, variant, radius and override set."""
        key = ('eigen', name, variant, radius, tuple(overrides or ()))
        if key not in self.results:
            t0 = time.perf_counter()
            m = self.model(name, variant, overrides)
            speeds = self.speeds(radius, name)
            self.results[key] = EigenSweep(m, speeds, radius)
            bad = [t.speed for t in self.results[key].trims if not t.converged]
            self.log(f'  {name} {variant} R={radius:g} {"x".join(overrides or ["1x"])}: '
                     f'{len(speeds)} speeds in {time.perf_counter() - t0:.1f} s'
                     + (f', not converged at {bad}' if bad else ''))
        return self.results[key]

    def sweeps(self) -> list[tuple[tuple[Any, ...], EigenSweep]]:
        """[(key, EigenSweep)] of every eigen sweep run so far."""
        return [(k, v) for k, v in self.results.items() if k[0] == 'eigen']

    def trims(self, name: str, variant: str, radius: float) -> list[TrimResult]:
        """Steady states of one vehicle at ``radius`` on its speed grid."""
        key = ('trim', name, variant, radius)
        if key not in self.results:
            self.results[key] = trim_sweep(self.model(name, variant), self.speeds(radius, name),
                                           radius)
        return self.results[key]

    def driver_method(self, name: str, radius: float = 13.0) -> list[dict[str, float]]:
        """Run the paper's virtual-driver method against the trim solver (simplified model).

        Closed-loop simulation, settled on the circle at low speed, then a 0.2 m/s^2 ramp
        (mp3_analysis.driver_method); rows of driver and trim values at the sample speeds.
        """
        key = ('driver', name, radius)
        if key not in self.results:
            t0 = time.perf_counter()
            top = turn_speed_limit(radius, self.gravity(name))
            speeds = [4.0, 6.0, 8.0] if self.quick else \
                [float(v) for v in np.arange(4.0, min(10.0, top) + 1e-9, 1.0)]
            try:
                rows = compare_with_trim(self.model(name, 'simplified'), radius, speeds,
                                         compiled=compiler() is not None)
            except Exception as exc:   # reported, never silently dropped
                self.log(f'  virtual-driver method failed for {name}: {exc}')
                rows = []
            self.results[key] = rows
            self.log(f'  {name} virtual driver R={radius:g}: {len(rows)} speeds in '
                     f'{time.perf_counter() - t0:.1f} s')
        return self.results[key]

    def crossings(self, name: str, variant: str, radius: float = math.inf,
                  overrides: Overrides = None) -> dict[str, list[tuple[float, str]]]:
        """{mode: [(speed, direction)]}: where capsize, weave and wobble change stability."""
        out: dict[str, list[tuple[float, str]]] = {}
        for c in self.eigen(name, variant, radius, overrides).crossings():
            out.setdefault(c['mode'], []).append((c['speed_mps'], c['direction']))
        return out

    def series(self, name: str, variant: str, mode: str, radius: float = math.inf,
               overrides: Overrides = None
               ) -> tuple[NDArray[np.float64], NDArray[np.complex128]] | tuple[None, None]:
        """(speeds, eigenvalues) of ``mode`` (nan where absent; None, None if never there)."""
        sw = self.eigen(name, variant, radius, overrides)
        s = sw.mode_series(mode)
        return (None, None) if not np.isfinite(s).any() else (sw.speeds, s)
