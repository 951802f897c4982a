# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Eigenvalues against speed: trim, exact linearization, branches by continuation, names.

This is the paper's method (linearize at steady states, eigenvalues of the state matrix) done
with the direct trim solver. Every root is followed in speed (mp3_analysis.modes.branches, with
extra internal speeds where the match needs them), every root is named for what it is at its
speed (mp3_sim.modes, a function of the operating point alone; mp3_analysis.modes.tracks says
where a mode changes branch) and critical speeds are root-found on the real part of the root
that is the mode. Results are
plain rows, so the CLI, the study and the ROS analysis node share them.
"""

import functools
import math
import sys
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
from scipy.optimize import brentq
from numpy.typing import NDArray

from mp3_analysis.modes import branches as br
from mp3_analysis.modes.tracks import MODE_EVENTS, ModeTracks
from mp3_sim import modes as modal
from mp3_sim.errors import InputError
from mp3_sim.trim import newton, newton_from, sweep as trim_sweep
from mp3_analysis.modes.branches import Snapshot
from mp3_sim.model import Model

MAIN_MODES = modal.MAIN


def steady_states(model: Model, speeds: Sequence[float] | NDArray[np.float64],
                  radius: float = math.inf,
                  progress: Callable[..., object] | None = None) -> list[Any]:
    """Steady states at sorted ``speeds``: trim.sweep for the first two, then predictors.

    Newton from the polynomial through the last two or three steady states (Lagrange, in
    speed) converges in about two iterations instead of three or four from the previous
    one, and starts with the previous steady state's Jacobian (trim.newton_from: the same
    evaluation serves that state's linearization); a point that does not converge hands the
    rest of the grid back to trim.sweep's step-halving continuation.
    """
    speeds = [float(v) for v in speeds]
    out = trim_sweep(model, speeds[:2], radius, progress=progress)
    for k in range(2, len(speeds)):
        last = out[-3:] if k >= 3 else out[-2:]
        if not all(t.converged for t in last):
            return out + trim_sweep(model, speeds[k:], radius, progress=progress)
        t = newton_from(out[-1], speeds[k], radius, *_extrapolate(last, speeds[k]))
        if not t.converged:
            return out + trim_sweep(model, speeds[k:], radius, progress=progress)
        out.append(t)
        if progress:
            progress(t)
    return out


def _extrapolate(trims: Sequence[Any], v: float) -> Any:
    """(x, z, u) at speed v from the Lagrange polynomial through ``trims`` (2 or 3 points)."""
    w = []
    for i, ti in enumerate(trims):
        c = 1.0
        for j, tj in enumerate(trims):
            if j != i:
                c *= (v - tj.speed) / (ti.speed - tj.speed)
        w.append(c)
    return [sum(c * np.asarray(getattr(t, f), float) for c, t in zip(w, trims))
            for f in ('x', 'z', 'u')]


class EigenSweep:
    """Trims and modes at a list of speeds: branches tracked, every root named where it is.

    Attributes: ``speeds`` (sorted, unique, m/s), ``trims`` (TrimResult per speed),
    ``branches`` (mp3_analysis.modes.branches.Branches: eigenvalue continuity), ``tracks``
    (mp3_analysis.modes.tracks.ModeTracks: the mode of every branch at every snapshot, a
    function of the operating point alone), ``labels`` (nb, ngrid) the grid part of it,
    ``events`` (merge, split, near_crossing, exchange, appear, vanish; sorted by speed),
    ``per_speed`` (per speed, [(lambda, name, vector)] of all roots).
    """

    def __init__(self, model: Model, speeds: Sequence[float] | NDArray[np.float64],
                 radius: float = math.inf, progress: Callable[..., object] | None = None,
                 refine: bool = True, trims: Sequence[Any] | None = None) -> None:
        """Run the sweep (SI units; radius inf = straight running).

        ``trims``: the steady states at the sorted unique ``speeds``, when the caller has
        them already (:func:`steady_states` of the same model and radius); else computed.
        """
        self.model = model
        self.speeds = np.unique(np.asarray([float(s) for s in speeds]))
        self.radius = radius
        if trims is not None and [float(t.speed) for t in trims] != self.speeds.tolist():
            raise ValueError('trims: one steady state per sorted unique speed')
        self.trims = list(trims) if trims is not None else \
            steady_states(model, self.speeds, radius, progress=progress)
        self._stop_where_no_steady_state()
        self._grid = {float(t.speed): t for t in self.trims}
        self.basis = modal.ModeBasis(model)
        self.branches = br.track(self.speeds, self._solve, normalise=self.basis.displacement,
                                 refine=refine)
        self.tracks = ModeTracks(self.branches, self.basis)
        self.labels = self.branches.grid(self.tracks.label)

    def _stop_where_no_steady_state(self) -> None:
        """Keep the speeds up to the first one without a finite linearization (warn once).

        In a turn the steady lean grows with v^2 / (g R): past the vehicle's lean limit there
        is no steady state, the trim diverges and its Jacobian is not finite.
        """
        for k, t in enumerate(self.trims):
            ok = all(np.isfinite(np.asarray(a, float)).all() for a in (t.x, t.z, t.u))
            if ok:
                a, _b = t.linearize()
                ok = bool(np.isfinite(a).all())
            if not ok:
                break
        else:
            return
        if k == 0:
            raise InputError(f'no steady state at {self.speeds[0]:g} m/s '
                             f'(radius {self.radius:g} m): nothing to analyse')
        print(f'warning: no steady state from {self.speeds[k]:g} m/s on (radius '
              f'{self.radius:g} m); the sweep stops at {self.speeds[k - 1]:g} m/s',
              file=sys.stderr)
        self.speeds, self.trims = self.speeds[:k], self.trims[:k]

    @functools.cached_property
    def per_speed(self) -> list[list[tuple[complex, str, NDArray[np.complex128]]]]:
        """Per grid speed, [(lambda, name, vector)] of all roots (built when first read)."""
        b = self.branches
        out = []
        for k in b.on_grid:
            s = b.snapshots[k]
            names: list[Any] = [None] * s.lam.size   # every entry is set below
            for i in range(b.count):
                names[b.root[i, k]] = self.tracks.label[i, k]
            out.append([(s.lam[r], names[r], s.vec[:, r]) for r in range(s.lam.size)])
        return out

    def _solve(self, speed: float,
               near: Any) -> tuple[NDArray[np.complex128], NDArray[np.complex128], Any]:
        """Eigen-decomposition at ``speed``; payload the TrimResult (grid or interpolated)."""
        t = self._grid.get(speed)
        if t is None:
            t = self._trim_between(speed, near)
        a, _ = t.linearize()
        lam, vec = np.linalg.eig(a)
        return lam, vec, t

    def _trim_between(self, speed: float, near: Any) -> Any:
        """Newton at an internal speed from the interpolated bracketing grid trims."""
        k = int(np.clip(np.searchsorted(self.speeds, speed), 1, len(self.speeds) - 1))
        t0, t1 = self.trims[k - 1], self.trims[k]
        w = (speed - t0.speed) / (t1.speed - t0.speed)
        guess = [(1 - w) * a + w * b for a, b in ((t0.x, t1.x), (t0.z, t1.z),
                                                  (np.asarray(t0.u), np.asarray(t1.u)))]
        t = newton(self.model, speed, self.radius, *guess)
        if not t.converged and near is not None:
            t = newton(self.model, speed, self.radius, near.x, near.z, near.u)
        return t

    def rows(self, include_constraint: bool = False,
             internal: bool = False) -> list[dict[str, Any]]:
        """Eigen rows (docs/contracts.md): one per real root or pair (im >= 0) and speed.

        ``mode`` is what the root is at that speed, ``branch`` the continuity id;
        ``out_of_plane`` and ``content`` give its eigenvector content. ``internal`` adds the
        speeds the tracker inserted between grid speeds (field ``on_grid`` False).
        """
        b = self.branches
        grid = set(b.on_grid.tolist())
        out = []
        for k in (range(len(b.snapshots)) if internal else b.on_grid):
            t = b.snapshots[k].payload
            shares = self.basis.content(b.lam[:, k], self._vectors(k))
            oop = self.basis.share(shares, *modal.OUT_OF_PLANE)
            for i in np.flatnonzero(b.lam[:, k].imag >= 0):
                name, z = self.tracks.label[i, k], b.lam[i, k]
                if name == 'constraint' and not include_constraint:
                    continue
                wn = abs(z)
                out.append({'speed_mps': float(b.params[k]), 'mode': name, 'branch': int(i),
                            're': float(z.real), 'im': float(abs(z.imag)),
                            'freq_hz': float(abs(z.imag) / (2 * math.pi)),
                            'damping_ratio': float(-z.real / wn) if wn > 0 else float('nan'),
                            'out_of_plane': float(oop[i]),
                            'content': _content_text(self.basis.groups, shares[:, i]),
                            'converged': bool(t.converged), 'residual': float(t.residual),
                            'on_grid': k in grid})
        return out

    def _vectors(self, k: int) -> NDArray[np.complex128]:
        """(n, nb) eigenvectors of the branches at snapshot k (branch order)."""
        b = self.branches
        return b.snapshots[k].vec[:, b.root[:, k]]

    def carrier(self, name: str) -> NDArray[np.intp]:
        """(ngrid,) branch carrying mode ``name`` at each grid speed (-1 where absent)."""
        return self.branches.grid(self.tracks.carrier[name][None, :])[0]

    def mode_series(self, name: str) -> NDArray[np.complex128]:
        """(ngrid,) eigenvalue (im >= 0) of the root that is mode ``name``; nan where absent."""
        c = self.carrier(name)
        z = self.branches.grid(self.branches.lam)[np.maximum(c, 0), np.arange(c.size)]
        return np.where(c >= 0, np.where(z.imag < 0, np.conj(z), z), np.nan)

    @functools.cached_property
    def events(self) -> list[dict[str, Any]]:
        """Tracker and mode events as rows (docs/contracts.md), sorted by speed.

        Built when first read: a mode event's speed is bisected on the pointwise names,
        which costs a few trims that `eigen` and `critical` do not need.
        """
        b = self.branches
        out = []
        for ev in b.events:
            k = ev['snapshot'] + 1
            modes = [self.tracks.label[i, k] for i in ev['branches']]
            out.append(self._event_row(ev['kind'], ev['param'], ev['branches'],
                                       ';'.join(modes), ev['lam'], ''))
        for ev in self.tracks.events:
            k, i = ev['k'], ev['branches'][-1]
            speed = self._event_speed(ev)
            out.append(self._event_row(ev['kind'], speed, ev['branches'], ev['mode'],
                                       b.lam[i, k], ev['detail']))
        return sorted(out, key=lambda r: r['speed_mps'])

    @staticmethod
    def _event_row(kind: str, speed: float, branches: Sequence[int], modes: Sequence[str],
                   lam: complex, detail: str) -> dict[str, Any]:
        return {'kind': kind, 'speed_mps': float(speed),
                'branches': ';'.join(str(int(i)) for i in branches), 'modes': modes,
                're': float(lam.real), 'im': float(abs(lam.imag)), 'detail': detail}

    def main_events(self) -> list[dict[str, Any]]:
        """Return the short list: exchange, appear and vanish of capsize, weave and wobble."""
        return [e for e in self.events if e['kind'] in MODE_EVENTS]

    def _event_speed(self, ev: Mapping[str, Any], halvings: int = 6) -> float:
        """Speed of a mode event, bisected on the pointwise names between two snapshots."""
        b = self.branches
        k, mode = ev['k'], ev['mode']
        lo, hi = b.params[k - 1], b.params[k]
        was = self._root_of(mode, b.snapshots[k - 1])
        for _ in range(halvings):
            mid = 0.5 * (lo + hi)
            snap = self._snapshot(mid, b.snapshots[k - 1].payload)
            now = self._root_of(mode, snap)
            same = (was is None and now is None) or (
                was is not None and now is not None and _same_root(b.snapshots[k - 1], was,
                                                                   snap, now))
            lo, hi = (mid, hi) if same else (lo, mid)
        return 0.5 * (lo + hi)

    def _snapshot(self, v: float, near: Any) -> Snapshot:
        lam, vec, t = self._solve(v, near)
        return br.Snapshot(v, lam, vec, normalise=self.basis.displacement, payload=t)

    def _root_of(self, mode: str, snap: Snapshot) -> int | None:
        """Index of the root of ``snap`` that is ``mode`` (upper member), or None."""
        names = modal.classify(self.basis, snap.lam, snap.vec, snap.partner)
        hits = [r for r, n in enumerate(names) if n == mode and snap.lam[r].imag >= 0]
        return hits[0] if hits else None

    def crossings(self, names: Sequence[str] = MAIN_MODES) -> list[dict[str, Any]]:
        """Stability changes of the modes ``names``: [dict(mode, branch, speed_mps, ...)].

        A mode's real part is followed on the root that *is* the mode at each speed (even
        across a change of branch); a sign change between snapshots is refined by Brent's
        method on that pointwise real part, so the critical speed stays where the mode
        crosses zero, whichever branch carries it. ``branch`` is the carrier just above.
        """
        b = self.branches
        out = []
        for name in names:
            if name not in self.tracks.carrier:
                out.extend(self._branch_crossings(name))
                continue
            c = self.tracks.carrier[name]
            re = np.where(c >= 0, b.lam[np.maximum(c, 0), np.arange(c.size)].real, np.nan)
            for k in range(c.size - 1):
                lo, hi = re[k], re[k + 1]
                if not (np.isfinite(lo) and np.isfinite(hi)) or lo == 0 or \
                        np.sign(lo) == np.sign(hi):
                    continue
                v, z = self._mode_root_find(name, k, lo, hi)
                out.append({'mode': name, 'branch': int(c[k + 1]), 'speed_mps': v,
                            'direction': 'destabilising' if hi > lo else 'stabilising',
                            'freq_hz': float(abs(z.imag) / (2 * math.pi))})
        return sorted(out, key=lambda r: r['speed_mps'])

    def _mode_root_find(self, name: str, k: int, fa: float,
                        fb: float) -> tuple[float, complex]:
        """Zero of Re(mode ``name``) between snapshots k and k + 1: (speed, eigenvalue)."""
        b = self.branches
        a, c = b.params[k], b.params[k + 1]
        near = b.snapshots[k].payload
        seen: dict[float, complex] = {}

        def re(v: float) -> float:
            snap = self._snapshot(v, near)
            r = self._root_of(name, snap)
            seen[v] = snap.lam[r] if r is not None else complex(np.nan)
            return seen[v].real if r is not None else 0.5 * (fa + fb)
        try:
            v = float(brentq(re, a, c, xtol=1e-10, rtol=1e-12))
        except ValueError:            # the mode left in between: interpolate
            v = float(a - fa * (c - a) / (fb - fa))
        z = seen.get(v)
        if z is None or not np.isfinite(z):
            z = b.lam[self.tracks.carrier[name][k + 1], k + 1]
        return v, z

    def _branch_crossings(self, name: str) -> list[dict[str, Any]]:
        """Sign changes of every branch labelled ``name`` (any other mode name)."""
        b = self.branches
        out = []
        for i in range(b.count):
            hit = np.flatnonzero((self.tracks.label[i] == name) & (b.lam[i].imag >= 0))
            for k in hit[:-1]:
                if k + 1 not in hit:
                    continue
                lo, hi = b.lam[i, k].real, b.lam[i, k + 1].real
                if lo == 0 or np.sign(lo) == np.sign(hi):
                    continue
                v = self._root_find(i, b.params[k], b.params[k + 1], lo, hi)
                out.append({'mode': name, 'branch': i, 'speed_mps': v,
                            'direction': 'destabilising' if hi > lo else 'stabilising',
                            'freq_hz': float(abs(self._branch_value(i, v).imag)
                                             / (2 * math.pi))})
        return out

    def critical(self) -> list[tuple[str, float, str]]:
        """Speeds where capsize, weave or wobble change stability: [(mode, v, direction)]."""
        return [(c['mode'], c['speed_mps'], c['direction']) for c in self.crossings()]

    def _root_find(self, branch: int, a: float, b: float, fa: float, fb: float) -> float:
        def re(v: float) -> float:
            return self._branch_value(branch, v).real
        try:
            return float(brentq(re, a, b, xtol=1e-10, rtol=1e-12))
        except ValueError:            # the continued root changed sign twice: interpolate
            return float(a - fa * (b - a) / (fb - fa))

    def _branch_value(self, branch: int, v: float) -> complex:
        """Eigenvalue of ``branch`` at speed v, continued from the snapshot just below v."""
        b = self.branches
        k = int(np.clip(np.searchsorted(b.params, v, side='right') - 1, 0, b.params.size - 1))
        s0 = b.snapshots[k]
        if v == s0.param:
            return s0.lam[b.root[branch, k]]
        s1 = self._snapshot(v, s0.payload)
        perm, _amb, _fast = br.match(s0, s1)
        return s1.lam[perm[b.root[branch, k]]]


def _same_root(s0: Snapshot, r0: int, s1: Snapshot, r1: int) -> bool:
    """Whether root r1 of snapshot s1 continues root r0 of s0 (the tracker's match)."""
    perm, _amb, _fast = br.match(s0, s1)
    return perm[r0] == r1 or s1.partner[perm[r0]] == r1


def _content_text(groups: Sequence[str], shares: NDArray[np.float64],
                  floor: float = 0.05) -> str:
    """'roll 0.52; steer 0.30' - the groups holding at least ``floor`` of the content."""
    order = np.argsort(-shares)
    return '; '.join(f'{groups[g]} {shares[g]:.2f}' for g in order if shares[g] >= floor)
