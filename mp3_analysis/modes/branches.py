# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Eigenvalue branches of a one-parameter matrix family, by continuation (no vehicle knowledge).

Given the eigen-decomposition of A(p) along a parameter grid, every root is followed from one
parameter value to the next. The match cost of root i (at p0) and root j (at p1) is

    |lam_i - lam_j| / max(1, (|lam_i| + |lam_j|) / 2)  +  (1 - s_ij)

where s_ij is the similarity of their real invariant subspaces: a real root spans a line, a
complex-conjugate pair spans a plane (Re w, Im w), and s is the mean squared cosine of the
principal angles between the two subspaces (Bjorck & Golub 1973; scipy.linalg.subspace_angles
computes the same angles one pair at a time). A pair is thus one 2-D object, and two real roots
about to merge both lie (almost) in the plane of the pair they become: a coalescence does not
break the match. The assignment is the Hungarian one (scipy.optimize.linear_sum_assignment).

Where the match is ambiguous or a root moves fast, the step is halved (the caller's callable is
evaluated at the extra parameter values; the result keeps them, flagged as internal). Events
are recorded: ``merge`` (two real roots become a pair), ``split`` (a pair becomes two real
roots), with the parameter value where the discriminant (lam_1 - lam_2)^2 changes sign, and
``near_crossing`` (a match that stayed ambiguous at the smallest step).

Conventions: each root is a branch (a conjugate pair is two branches, ``partner`` links them);
the upper member (im > 0) of a pair that splits continues as the real root with the larger real
part, and at a merge the real root with the larger real part becomes the upper member. Both
rules depend only on the roots, so the branches do not depend on the grid.

Vectors should be given in comparable units (``normalise``): for a mechanical state vector
[q, w], divide the rates w by lambda (displacement amplitudes).
"""

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from scipy.optimize import linear_sum_assignment
from numpy.typing import ArrayLike, NDArray

from mp3_sim.modes import conjugates

AMBIGUITY_MARGIN = 0.1   # cost gap to the next candidate below which a match is ambiguous
FAST_MOVE = 0.3          # relative eigenvalue change per step above which the step is halved
DISTINCT = 0.5           # candidates more similar than this to each other are one object


#: ``normalise(lam, vec) -> vec``: rescales eigenvector rows before matching
Normaliser = Callable[[NDArray[np.complex128], NDArray[np.complex128]], NDArray[Any]]
#: ``solve(p, near) -> (lam, vec, payload)``: the decomposition at parameter ``p`` (``near``: the
#: payload of the neighbouring snapshot, a warm start)
Solver = Callable[[float, Any], tuple[ArrayLike, ArrayLike, Any]]


class Snapshot:
    """Eigen-decomposition at one parameter value, with the subspace basis for matching.

    Attributes: ``param``; ``lam`` (n,) complex; ``vec`` (n, n) complex eigenvectors (columns);
    ``basis`` (n, n) real orthonormal-per-block columns (root i owns column i); ``block`` (n,)
    block id per root; ``dim`` (nb,) block dimensions; ``partner`` (n,) index of the conjugate
    root or -1; ``payload`` whatever the caller attached (e.g. the steady state).
    """

    def __init__(self, param: float, lam: ArrayLike, vec: ArrayLike,
                 normalise: Normaliser | None = None, payload: Any = None) -> None:
        """Build the blocks: conjugate pairs (exact in LAPACK's output) and real roots."""
        self.param = float(param)
        self.lam = np.asarray(lam, complex)
        self.vec = np.asarray(vec, complex)
        self.payload = payload
        n = self.lam.size
        w = normalise(self.lam, self.vec) if normalise else self.vec
        self.partner = conjugates(self.lam)
        upper = np.flatnonzero(self.lam.imag > 0)
        real = np.flatnonzero(self.partner < 0)
        basis = np.zeros((w.shape[0], n))
        k = np.argmax(np.abs(w[:, real]), axis=0)          # real vectors: remove the phase
        ph = np.exp(-1j * np.angle(w[k, real]))
        basis[:, real] = _columns_unit((w[:, real] * ph).real)
        a = _columns_unit(w[:, upper].real)                # pairs: Gram-Schmidt on Re, Im
        b = w[:, upper].imag
        b = _columns_unit(b - a * np.sum(a * b, axis=0))
        basis[:, upper], basis[:, self.partner[upper]] = a, b
        self.basis = basis
        self.block = np.empty(n, int)
        self.block[real] = np.arange(real.size)
        self.block[upper] = real.size + np.arange(upper.size)
        self.block[self.partner[upper]] = self.block[upper]
        self.dim = np.concatenate([np.ones(real.size, int), np.full(upper.size, 2)])
        self._indicator = np.zeros((n, self.dim.size))
        self._indicator[np.arange(n), self.block] = 1.0
        self._self_similarity: NDArray[np.float64] | None = None

    def indicator(self) -> NDArray[np.float64]:
        """(n, nb) 0/1 matrix: root i belongs to block b."""
        return self._indicator

    def self_similarity(self) -> NDArray[np.float64]:
        """similarity(self, self), computed once (the match asks for it at every step)."""
        if self._self_similarity is None:
            self._self_similarity = similarity(self, self)
        return self._self_similarity


def _columns_unit(x: NDArray[np.float64]) -> NDArray[np.float64]:
    nrm = np.linalg.norm(x, axis=0)
    return x / np.where(nrm > 0, nrm, 1.0)


def similarity(s0: Snapshot, s1: Snapshot) -> NDArray[np.float64]:
    """(n0, n1) subspace similarity of the roots of two snapshots, in [0, 1].

    The mean squared cosine of the principal angles between their blocks' subspaces: for a
    line against a plane the squared cosine of the one angle; for two planes the mean of the
    two (the squared singular values of Q0^T Q1 sum to the squared Frobenius norm).
    """
    p2 = (s0.basis.T @ s1.basis) ** 2
    e0, e1 = s0.indicator(), s1.indicator()
    blocks = e0.T @ p2 @ e1 / np.minimum.outer(s0.dim, s1.dim)
    return blocks[s0.block][:, s1.block]


def match_cost(s0: Snapshot, s1: Snapshot) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(n0, n1) cost matrix: relative eigenvalue distance + subspace dissimilarity."""
    la, lb = s0.lam[:, None], s1.lam[None, :]
    dist = np.abs(la - lb) / np.maximum(1.0, 0.5 * (np.abs(la) + np.abs(lb)))
    return dist + (1.0 - similarity(s0, s1)), dist


def match(s0: Snapshot, s1: Snapshot
          ) -> tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.intp]]:
    """Assign the roots of s0 to those of s1, and say whether the match is trustworthy.

    Returns (perm, ambiguous, fast): ``perm[i]`` is the root of s1 continuing root i of s0;
    ``ambiguous`` lists roots of s0 whose best and second-best distinct candidates are within
    AMBIGUITY_MARGIN; ``fast`` lists roots that moved more than FAST_MOVE (relative).
    """
    cost, dist = match_cost(s0, s1)
    rows, cols = linear_sum_assignment(cost)
    perm = np.empty(s0.lam.size, int)
    perm[rows] = cols
    _pair_conventions(s0, s1, perm)
    own = cost[np.arange(perm.size), perm]
    same = s1.self_similarity()[perm]          # closeness of every candidate to the chosen one
    alt = np.where((same < DISTINCT) & (s1.block[None, :] != s1.block[perm][:, None]),
                   cost, np.inf).min(axis=1)
    ambiguous = np.flatnonzero(alt - own < AMBIGUITY_MARGIN)
    fast = np.flatnonzero(dist[np.arange(perm.size), perm] > FAST_MOVE)
    return perm, ambiguous, fast


def _pair_conventions(s0: Snapshot, s1: Snapshot, perm: NDArray[np.intp]) -> None:
    """Upper stays upper within a pair; merges and splits follow the larger real part."""
    inv = np.empty_like(perm)
    inv[perm] = np.arange(perm.size)
    for j in np.flatnonzero((s1.partner >= 0) & (s1.lam.imag >= 0)):   # pairs at p1 fed
        k = s1.partner[j]                                                # by two roots of p0
        a, b = inv[j], inv[k]
        if s0.partner[a] == b:                  # a pair stays a pair
            upper = a if s0.lam[a].imag > 0 else b
        elif s0.partner[a] < 0 and s0.partner[b] < 0:   # merge
            upper = a if s0.lam[a].real >= s0.lam[b].real else b
        else:
            continue
        lower = b if upper == a else a
        perm[upper], perm[lower] = j, k
    for i in np.flatnonzero((s0.partner >= 0) & (s0.lam.imag >= 0)):   # pairs at p0 going
        k = s0.partner[i]                                                # to two real roots
        a, b = perm[i], perm[k]
        if s1.partner[a] < 0 and s1.partner[b] < 0 and s1.lam[a].real < s1.lam[b].real:
            perm[i], perm[k] = b, a


class Branches:
    """Roots followed along the parameter; ``root[b, k]`` is branch b's root at snapshot k.

    Attributes: ``snapshots`` (all, internal ones included), ``params`` (their parameters),
    ``on_grid`` (indices of the snapshots on the caller's grid, in grid order), ``lam``
    (nb, nk) eigenvalue of each branch, ``partner`` (nb, nk) the conjugate branch or -1,
    ``events`` [dict(kind, param, branches)].
    """

    def __init__(self, snapshots: list[Snapshot], links: list[NDArray[np.intp]],
                 on_grid: list[int], events: list[dict[str, Any]]) -> None:
        """Chain the step-to-step permutations ``links[k]`` (snapshot k -> k + 1)."""
        self.snapshots = snapshots
        self.params = np.array([s.param for s in snapshots])
        self.on_grid = np.asarray(on_grid, int)
        self.events = events
        n = snapshots[0].lam.size
        root = np.empty((n, len(snapshots)), int)
        root[:, 0] = np.arange(n)
        for k, perm in enumerate(links):
            root[:, k + 1] = perm[root[:, k]]
        self.root = root
        self.lam = np.take_along_axis(np.stack([s.lam for s in snapshots], axis=1), root, 0)
        cols = np.arange(len(snapshots))
        where = np.empty_like(root)             # branch of root i at snapshot k
        where[root, cols[None, :]] = np.arange(n)[:, None]
        mate = np.take_along_axis(np.stack([s.partner for s in snapshots], axis=1), root, 0)
        self.partner = np.where(mate >= 0, where[np.maximum(mate, 0), cols[None, :]], -1)
        for ev in events:                       # roots of snapshot k -> branch ids
            ev['branches'] = tuple(int(where[r, ev['snapshot']]) for r in ev.pop('roots'))

    @property
    def count(self) -> int:
        """Number of branches (= matrix size)."""
        return self.root.shape[0]

    def grid(self, values: NDArray[Any]) -> NDArray[Any]:
        """Restrict a (nb, nk) array to the caller's grid: (nb, len(grid))."""
        return values[:, self.on_grid]


def track(grid: Sequence[float] | NDArray[np.float64], solve: Solver,
          normalise: Normaliser | None = None, refine: bool = True,
          max_halvings: int = 4) -> Branches:
    """Follow every eigenvalue of A(p) along ``grid`` (monotonic) by continuation.

    Parameters
    ----------
    grid : sequence of float
        Parameter values (e.g. speeds in m/s) where the caller wants results.
    solve : callable
        ``solve(p, near)`` -> (lam (n,), vec (n, n), payload); ``near`` is the payload of the
        last accepted snapshot (a starting guess for the caller's own continuation) or None.
    normalise : callable, optional
        ``normalise(lam, vec)`` -> vectors in comparable units (e.g. displacement amplitudes).
    refine : bool
        Halve the step (up to ``max_halvings`` times) where the match is ambiguous or fast.

    Returns
    -------
    Branches
    """
    grid = [float(p) for p in grid]
    first = _snapshot(grid[0], solve, None, normalise)
    snaps, on_grid = [first], [0]
    links: list[NDArray[np.intp]] = []
    events: list[dict[str, Any]] = []
    for target in grid[1:]:
        _advance(snaps, links, events, target, solve, normalise,
                 max_halvings if refine else 0)
        on_grid.append(len(snaps) - 1)
    return Branches(snaps, links, on_grid, events)


def _snapshot(p: float, solve: Solver, near: Any, normalise: Normaliser | None) -> Snapshot:
    lam, vec, payload = solve(p, near)
    return Snapshot(p, lam, vec, normalise=normalise, payload=payload)


def _advance(snaps: list[Snapshot], links: list[NDArray[np.intp]], events: list[dict[str, Any]],
             target: float, solve: Solver, normalise: Normaliser | None,
             max_halvings: int) -> None:
    """Append snapshots from the last one up to ``target``, halving steps where needed."""
    start = snaps[-1].param
    h = target - start
    depth = 0
    cache = {}
    while snaps[-1].param != target:
        s0 = snaps[-1]
        p = s0.param + h if abs(target - s0.param) > abs(h) * (1 + 1e-9) else target
        if p not in cache:
            cache[p] = _snapshot(p, solve, s0.payload, normalise)
        s1 = cache[p]
        perm, ambiguous, fast = match(s0, s1)
        found = _coalescences(s0, s1, perm, len(snaps) - 1)
        roots = [r for ev in found for r in ev['roots']]
        compound = len(roots) != len(set(roots))      # a split and a merge in one step
        if (ambiguous.size or fast.size or compound) and depth < max_halvings:
            h *= 0.5
            depth += 1
            continue
        if ambiguous.size:
            events.extend(_near_crossings(s0, s1, perm, ambiguous, len(snaps) - 1))
        events.extend(found)
        snaps.append(s1)
        links.append(perm)
        if depth:                                # grow back once a hard part is passed
            h *= 2.0
            depth -= 1


def _coalescences(s0: Snapshot, s1: Snapshot, perm: NDArray[np.intp],
                  k: int) -> list[dict[str, Any]]:
    """Merge and split events between snapshots k and k + 1 (roots of s0 named).

    A split: the two roots of a pair at p0 are no longer each other's conjugate at p1. A
    merge: the two roots of a pair at p1 were not a pair at p0. Both may happen in one step
    (a pair splits and one of its roots meets a third root).
    """
    inv = np.empty_like(perm)
    inv[perm] = np.arange(perm.size)
    out: list[dict[str, Any]] = []
    for i in np.flatnonzero(s0.lam.imag > 0):
        a = s0.partner[i]
        if s1.partner[perm[i]] != perm[a]:
            out.append(_event('split', s0, s1, (i, a), (perm[i], perm[a]), k))
    for j in np.flatnonzero(s1.lam.imag > 0):
        a, b = inv[j], inv[s1.partner[j]]
        if s0.partner[a] != b:
            out.append(_event('merge', s0, s1, (a, b), (j, s1.partner[j]), k))
    return out


def _event(kind: str, s0: Snapshot, s1: Snapshot, roots0: Sequence[Any], roots1: Sequence[Any],
           k: int) -> dict[str, Any]:
    """Event with the parameter where the discriminant (lam_1 - lam_2)^2 changes sign."""
    d0 = ((s0.lam[roots0[0]] - s0.lam[roots0[1]]) ** 2).real
    d1 = ((s1.lam[roots1[0]] - s1.lam[roots1[1]]) ** 2).real
    w = d0 / (d0 - d1) if d0 != d1 and np.sign(d0) != np.sign(d1) else 0.5
    p = s0.param + float(np.clip(w, 0, 1)) * (s1.param - s0.param)
    lam = s1.lam[roots1[0]] if kind == 'merge' else s0.lam[roots0[0]]
    return dict(kind=kind, param=p, snapshot=k, roots=tuple(int(r) for r in roots0),
                lam=complex(lam))


def _near_crossings(s0: Snapshot, s1: Snapshot, perm: NDArray[np.intp],
                    ambiguous: NDArray[np.intp], k: int) -> list[dict[str, Any]]:
    """One event per ambiguous root (the match stayed ambiguous at the smallest step)."""
    return [dict(kind='near_crossing', param=0.5 * (s0.param + s1.param), snapshot=k,
                 roots=(int(i),), lam=complex(s1.lam[perm[i]])) for i in ambiguous
            if s0.lam[i].imag >= 0]


def track_sequence(params: Sequence[float], lams: Sequence[ArrayLike], vecs: Sequence[ArrayLike],
                   normalise: Normaliser | None = None) -> Branches:
    """Branches of precomputed decompositions (no refinement): lams[k] (n,), vecs[k] (n, n).

    Examples
    --------
    The damped oscillator x'' + 2 p x' + x = 0 as a 2x2 family: roots -p +- sqrt(p^2 - 1), a
    complex pair below critical damping (p = 1) that splits into two real roots above it:

    >>> import numpy as np
    >>> from mp3_sim.modes import eigen
    >>> ps = np.linspace(0.5, 1.5, 11)
    >>> lams, vecs = zip(*(eigen(np.array([[0.0, 1.0], [-1.0, -2.0 * p]])) for p in ps))
    >>> b = track_sequence(list(ps), lams, vecs)
    >>> [(e['kind'], round(e['param'], 9)) for e in b.events]
    [('split', 1.0)]
    >>> b.grid(b.lam)[:, -1].real.round(4).tolist()   # -1.5 -+ sqrt(1.25) at p = 1.5
    [-0.382, -2.618]
    """
    table = {float(p): (lam, vec, None) for p, lam, vec in zip(params, lams, vecs)}
    return track(list(table), lambda p, _near: table[p], normalise=normalise, refine=False)
