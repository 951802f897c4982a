# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""What each root of one operating point is: eigenvector content and mode names.

A root's mode is a function of the operating point alone (vehicle, model, speed, radius):
it is judged from the root's eigenvector content and its eigenvalue against the vehicle's own
rate omega0 = sqrt(g / wheelbase), never from other speeds, so two sweeps that share a speed
name its roots alike (docs/numerics.md, "Mode names"). Branch continuity across speed is the
tracker's business (mp3_analysis.modes.branches); the mode moves from branch to branch where the
physics moves.

Names follow the motorcycle literature (Sharp 1971; Meijaard et al. 2007; Cossalter 2006):
  capsize   - the slow lean mode: a real or slow root, mainly out of plane, lean (roll, yaw,
              lateral) more than steer, |lambda| <= 3 omega0
  weave     - the lean/steer oscillation below the wobble (below its birth at walking speed,
              the two unstable real roots that merge into it: ``weave`` and ``weave_pair``)
  wobble    - the steer oscillation of the front assembly against the tyres' lateral
              compliance (a model whose wheels cannot slip sideways has none)
  others    - the dominant content: castering (real steer), longitudinal, bounce, pitch,
              front_hop (front suspension), front_tilt (four-link beta), frame_twist and
              rider_lean (the compliance joints), tyre_<wheel> (relaxation), roll, yaw, lateral,
              steer, constraint (the stiff non-slip dampers).

Content is measured on displacement amplitudes: rates are divided by the eigenvalue
(w = lambda q), and every coordinate becomes a displacement over the wheelbase (lengths as
they are, wheel spin times the radius, suspension levers times their length, four-link arms
times their half-length; angles of whole bodies as they are).
"""

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import linear_sum_assignment

if TYPE_CHECKING:
    from mp3_sim.model import Model
    from mp3_sim.vehicle_params import Vehicle
from numpy.typing import ArrayLike, NDArray

GROUPS = {
    'roll': ('phi', 'phi_dot'),
    'steer': ('delta', 'delta_dot'),
    'yaw': ('r',),
    'lateral': ('v',),
    'forward': ('u', 'chi2_dot', 'chi1_dot', 'chi11_dot', 'chi12_dot'),
    'bounce': ('r2', 'r2_dot'),
    'pitch': ('theta2', 'theta3', 'theta2_dot', 'theta3_dot'),
    'front_susp': ('theta1', 'theta11', 'theta12', 'z1', 'theta1_dot', 'theta11_dot',
                   'theta12_dot', 'z1_dot'),
    'tilt': ('beta', 'beta_dot'),
    # compliance joints of the full model (docs/conventions.md): the frame twists about an
    # axis normal to the steering axis in the symmetry plane (the rear unit about x), the
    # rider's upper body leans about x - all out of the symmetry plane
    'twist': ('frame_twist', 'rear_twist', 'frame_twist_dot', 'rear_twist_dot'),
    'rider_lean': ('rider_lean', 'rider_lean_dot'),
}
OUT_OF_PLANE = ('roll', 'steer', 'yaw', 'lateral', 'tilt', 'twist', 'rider_lean')
LEAN = ('roll', 'yaw', 'lateral')
MAIN = ('capsize', 'weave', 'wobble')
OTHER_NAMES = {'forward': 'longitudinal', 'bounce': 'bounce', 'pitch': 'pitch',
               'front_susp': 'front_hop', 'tilt': 'front_tilt', 'twist': 'frame_twist',
               'rider_lean': 'rider_lean'}
CONSTRAINT_LIMIT = 1e4   # |lambda| above this (1/s) belongs to the stiff non-slip realisation
# The naming rule's constants (docs/numerics.md, "Mode names"); rates in units of omega0.
CAPSIZE_LIMIT = 3.0      # capsize is never faster than 3 omega0 (~8 1/s on a motorcycle)
BAND = 8.0               # weave below, wobble above ~8 omega0 (~21 1/s, 3.4 Hz): soft scale
MIN_OUT_OF_PLANE = 0.5   # a main mode is mainly out of plane
MIN_SCORE = 0.02         # a candidate scoring below this is not that mode
CANDIDATES = 4           # best candidates per mode kept for the joint choice

# Left/right pairs of the three-wheeler: their sum moves in the symmetry plane, their
# difference out of it (differential spin goes with yaw, differential lever travel with tilt).
PAIRS = (('chi11_dot', 'chi12_dot', 'forward', 'yaw'),
         ('theta11', 'theta12', 'front_susp', 'tilt'),
         ('theta11_dot', 'theta12_dot', 'front_susp', 'tilt'),
         ('left.slip_x', 'right.slip_x', 'tyre_front', 'tyre_front'),
         ('left.slip_y', 'right.slip_y', 'tyre_front', 'tyre_front'))


class ModeBasis:
    """A model's displacement scaling and content map, built once (vectorised content).

    ``displacement(lam, vec)`` scales eigenvector rows to displacement-like amplitudes;
    ``content(lam, vec)`` gives the (ngroups, nroots) shares, columns summing to 1.
    """

    def __init__(self, model: 'Model') -> None:
        """Precompute the row scaling and the linear map from states to content rows."""
        names = model.state_names
        wb = float(model.vehicle.get('wheelbase'))
        self.rate = np.array([n in set(model.defn.w_names) for n in names])
        lengths = _lengths(model)
        self.scale = np.array([lengths.get(n.removesuffix('_dot'), wb) / wb for n in names])
        self.omega0 = math.sqrt(float(model.vehicle.get('gravity')) / wb)
        self.groups, self.mix, self.indicator = _content_map(model, names)
        self.group_index = {g: k for k, g in enumerate(self.groups)}
        # wobble is the front assembly against the tyres' lateral compliance: wheels that
        # cannot slip sideways (the Whipple bicycle's) have none (Sharp 1971; Pacejka 2006)
        self.wobble_possible = model.architecture != 'whipple'

    def displacement(self, lam: ArrayLike, vec: ArrayLike) -> NDArray[np.complex128]:
        """(n, m) eigenvectors in displacement amplitudes (rates / lambda, angles for x, y)."""
        lam = np.asarray(lam, complex)
        div = np.where(np.abs(lam) > 1e-3, lam, 1e-3)
        rows = np.where(self.rate[:, None], 1.0 / div[None, :], 1.0)
        out: NDArray[np.complex128] = np.asarray(vec) * rows * self.scale[:, None]
        return out

    def content(self, lam: ArrayLike, vec: ArrayLike) -> NDArray[np.float64]:
        """(ngroups, m) shares of each state group in each eigenvector (columns sum to 1)."""
        amp = self.indicator @ (np.abs(self.mix @ self.displacement(lam, vec)) ** 2)
        tot = amp.sum(axis=0)
        return amp / np.where(tot > 0, tot, 1.0)

    def share(self, shares: NDArray[np.float64], *groups: str) -> NDArray[np.float64]:
        """Sum of the shares of ``groups`` (rows of ``shares``; absent groups count 0)."""
        rows = [self.group_index[g] for g in groups if g in self.group_index]
        return shares[rows].sum(axis=0) if rows else np.zeros(shares.shape[1])


def _lengths(model: 'Model') -> dict[str, float]:
    """Length (m) that turns each coordinate into a displacement; angles default to wheelbase.

    Content compares coordinates as displacements over the wheelbase (an angle of the whole
    vehicle is one already): u, v, r2, z1 are lengths; wheel spin moves the rim by the
    radius; a front suspension lever moves its axle by the lever length (pivot to axle); a
    four-link arm rotation relative to the lean moves each wheel by the arm half-length.
    Without these, a 0.115 m lever turning 3 times the roll angle would outweigh the roll.
    """
    v = model.vehicle
    out = {'u': 1.0, 'v': 1.0, 'r2': 1.0, 'z1': 1.0,
           'chi2': model.wheel_radius('rear')}
    out.update({n: model.wheel_radius('front') for n in ('chi1', 'chi11', 'chi12')})
    if v.has('front_suspension.lever_pivot'):
        px, pz = (float(c) for c in v.get('front_suspension.lever_pivot'))
        lever = math.hypot(px - float(v.get('wheelbase')), pz - model.wheel_radius('front'))
        out.update({n: lever for n in ('theta1', 'theta11', 'theta12')})
    if v.has('four_link.tube_offset'):
        out['beta'] = float(v.get('track')) / 2 - float(v.get('four_link.tube_offset'))
    return out


def _content_map(model: 'Model', names: Sequence[str]
                 ) -> tuple[list[str], NDArray[np.float64], NDArray[np.float64]]:
    """Return (groups, M, G): the content of group g is (G @ |M @ amplitudes|^2)[g].

    When the vehicle leans on level ground the four-link follows beta = -k phi, so tilt is
    measured from that kinematic lean and a leaning mode is not mistaken for a tilt mode.
    """
    idx = {n: i for i, n in enumerate(names)}
    rows, groups = [], []

    def add(group: str, coeffs: Sequence[tuple[str, float]]) -> None:
        row = np.zeros(len(names))
        for n, c in coeffs:
            row[idx[n]] += c
        rows.append(row)
        groups.append(group)
    used = set()
    for left, right, sym, anti in PAIRS:
        if left in idx and right in idx:
            h = 1 / math.sqrt(2)
            add(sym, ((left, h), (right, h)))
            add(anti, ((left, h), (right, -h)))
            used |= {left, right}
    k = _lean_ratio(model.vehicle) if 'beta' in idx else 0.0
    for n in names:
        if n in used:
            continue
        coeffs = [(n, 1.0)]
        if n in ('beta', 'beta_dot'):
            coeffs.append(('phi' if n == 'beta' else 'phi_dot', k))
        group = next((g for g, members in GROUPS.items() if n in members), None)
        add(group or ('tyre_' + n.split('.')[0] if '.' in n else 'other'), coeffs)
    order = sorted(set(groups))
    indicator = np.array([[g == o for g in groups] for o in order], float)
    return order, np.array(rows), indicator


def _lean_ratio(vehicle: 'Vehicle') -> float:
    """-d(beta)/d(phi) at upright for both front wheels on the ground (small angles).

    k = (1 + tube_offset / b) / cos(caster), b the arm half-length track/2 - tube_offset.
    """
    track = float(vehicle.get('track'))
    toff = float(vehicle.get('four_link.tube_offset'))
    half = track / 2 - toff
    return (1 + toff / half) / math.cos(float(vehicle.get('steering.caster')))


def content(model: 'Model', lam: ArrayLike, vec: ArrayLike) -> dict[str, float]:
    """Share (sum 1) of each state group in one eigenvector's displacement amplitudes."""
    mb = ModeBasis(model)
    shares = mb.content(np.array([lam]), np.asarray(vec)[:, None])[:, 0]
    return {g: float(s) for g, s in zip(mb.groups, shares)}


def other_name(mb: ModeBasis, lam: complex, shares: NDArray[np.float64]) -> str:
    """Descriptive name of a root that is none of capsize, weave, wobble (its main content)."""
    if abs(lam) > CONSTRAINT_LIMIT:
        return 'constraint'
    g = mb.groups[int(np.argmax(shares))]
    if g == 'steer':
        return 'castering' if lam.imag == 0 else 'steer'
    return OTHER_NAMES.get(g, g)


def _other_names(mb: ModeBasis, lam: NDArray[np.complex128],
                 shares: NDArray[np.float64]) -> list[str]:
    """:func:`other_name` of every root at once (a list of n str)."""
    top = np.argmax(shares, axis=0)
    out = []
    for i, g in enumerate(top):
        group = mb.groups[g]
        if abs(lam[i]) > CONSTRAINT_LIMIT:
            out.append('constraint')
        elif group == 'steer':
            out.append('castering' if lam[i].imag == 0 else 'steer')
        else:
            out.append(OTHER_NAMES.get(group, group))
    return out


def eigen(a: NDArray[np.float64]) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """All eigenvalues and eigenvectors of A, sorted by |lambda| (conjugates kept)."""
    lam, vec = np.linalg.eig(a)
    order = np.lexsort((-lam.imag, np.abs(lam)))
    return lam[order], vec[:, order]


def conjugates(lam: NDArray[np.complex128]) -> NDArray[np.intp]:
    """Index of each root's complex conjugate (-1 for a real root).

    LAPACK returns the conjugates of a real matrix exactly; each upper root is paired with the
    nearest conjugate of the lower roots (Hungarian, robust to any ordering).

    Examples
    --------
    >>> conjugates(np.array([-1.0 + 2.0j, -3.0, -1.0 - 2.0j])).tolist()
    [2, -1, 0]
    """
    out = np.full(lam.size, -1)
    up, low = np.flatnonzero(lam.imag > 0), np.flatnonzero(lam.imag < 0)
    if up.size:
        r, c = linear_sum_assignment(np.abs(lam[up][:, None] - np.conj(lam[low])[None, :]))
        out[up[r]], out[low[c]] = low[c], up[r]
    return out


class Candidates:
    """The roots of one operating point that may be capsize, weave or wobble, with scores.

    Scores are in [0, 1] and depend only on the root (docs/numerics.md, "Mode names"), with
    m = |lambda| / omega0, osc = |Im lambda| / |lambda|, O the out-of-plane share, L the lean
    (roll, yaw, lateral) share and S the steer share of the eigenvector:
      capsize = O L / (L + S) (1 - osc / 2) / (1 + m^2),          only where m <= 3
      weave   = O (L + S) (0.3 + 0.7 osc) / (1 + (m / 8)^2),      complex roots
      wobble  = O S osc (m / 8)^2 / (1 + (m / 8)^2),              complex roots, slipping tyres
    and a split weave (two unstable real roots before they merge, or two real lean-dominated
    roots where the weave is overdamped) scores as a weave with 0.3 x closeness, closeness =
    1 - |l1 - l2| / (|l1| + |l2|). Roots mainly in plane
    (O < 0.5) or of the stiff constraints score 0.
    """

    def __init__(self, mb: ModeBasis, lam: ArrayLike, vec: ArrayLike,
                 partner: ArrayLike | None = None) -> None:
        """Score every root (lam (n,) complex, vec (n, n) its eigenvectors as columns).

        ``partner`` (n,): each root's conjugate (-1 for a real root), when already known.
        """
        self.lam = np.asarray(lam, complex)
        self.partner = conjugates(self.lam) if partner is None else np.asarray(partner)
        self.shares = mb.content(self.lam, np.asarray(vec, complex))
        mag = np.abs(self.lam)
        m = mag / mb.omega0
        osc = np.abs(self.lam.imag) / np.where(mag > 0, mag, 1.0)
        oop = mb.share(self.shares, *OUT_OF_PLANE)
        lean, steer = mb.share(self.shares, *LEAN), mb.share(self.shares, 'steer')
        eligible = (oop >= MIN_OUT_OF_PLANE) & (mag <= CONSTRAINT_LIMIT)
        upper = self.lam.imag > 0
        self.real = eligible & (self.partner < 0)
        frac = lean / np.maximum(lean + steer, 1e-300)
        self.capsize = np.where(eligible & (self.lam.imag >= 0) & (m <= CAPSIZE_LIMIT),
                                oop * frac * (1 - 0.5 * osc) / (1 + m ** 2), 0.0)
        self.weave = np.where(eligible & upper, oop * (lean + steer) * (0.3 + 0.7 * osc)
                              / (1 + (m / BAND) ** 2), 0.0)
        band = (m / BAND) ** 2
        self.wobble = np.where(eligible & upper & mb.wobble_possible,
                               oop * steer * osc * band / (1 + band), 0.0)
        self.lean_steer = oop * (lean + steer)
        self.leans = lean > steer
        self.m = m

    def split_weaves(self) -> list[tuple[float, tuple[int, ...]]]:
        """[(score, (i, j))]: pairs of real roots that may be a split weave, i the larger.

        Two unstable real out-of-plane roots (the walking-speed weave before it is born), or
        two real lean-dominated ones (an overdamped weave, where it turns real in between).
        """
        idx = np.flatnonzero(self.real)
        out: list[tuple[float, tuple[int, ...]]] = []
        for a in range(idx.size):
            for b in range(a + 1, idx.size):
                i, j = sorted((idx[a], idx[b]), key=lambda r: -self.lam[r].real)
                if not (self.lam[j].real > 0 or (self.leans[i] and self.leans[j])):
                    continue
                li, lj = self.lam[i].real, self.lam[j].real
                close = 1 - abs(li - lj) / (abs(li) + abs(lj))
                mean = 0.5 * (self.m[i] + self.m[j])
                ls = 0.5 * (self.lean_steer[i] + self.lean_steer[j])
                out.append((float(ls * 0.3 * close / (1 + (mean / BAND) ** 2)), (int(i), int(j))))
        return out

    def options(self) -> dict[str, list[tuple[float, tuple[int, ...]]]]:
        """Per main mode, [(score, roots)] of its best candidates (roots a tuple of indices)."""
        def best(scores: NDArray[np.float64]) -> list[tuple[float, tuple[int, ...]]]:
            pick = np.flatnonzero(scores >= MIN_SCORE)
            pick = pick[np.argsort(-scores[pick], kind='stable')][:CANDIDATES]
            return [(float(scores[i]), (int(i),)) for i in pick]
        weave = best(self.weave) + [c for c in self.split_weaves() if c[0] >= MIN_SCORE]
        weave = sorted(weave, key=lambda c: -c[0])[:CANDIDATES]
        return {'capsize': best(self.capsize), 'weave': weave, 'wobble': best(self.wobble)}


def assign_main(cand: Candidates) -> dict[str, tuple[int, ...]]:
    """{mode: roots} maximizing the summed score over disjoint roots (a mode may be absent).

    The weave's frequency stays below the wobble's. Candidates are few (CANDIDATES per mode),
    so every combination is tried; ties go to the order of the candidates (by score).
    """
    opts = cand.options()
    lists = [[(score, frozenset(roots), roots) for score, roots in opts[k]]
             + [(0.0, frozenset(), ())] for k in MAIN]
    freq = np.abs(cand.lam.imag)
    best = -1.0
    choice: tuple[tuple[int, ...], ...] = ((), (), ())   # the empty choice scores 0 > -1
    for c_score, c_set, c_roots in lists[0]:
        for w_score, w_set, w_roots in lists[1]:
            if c_set & w_set:
                continue
            used = c_set | w_set
            for b_score, b_set, b_roots in lists[2]:
                if b_set & used or (w_roots and b_roots and
                                    freq[w_roots[0]] >= freq[b_roots[0]]):
                    continue
                total = c_score + w_score + b_score
                if total > best + 1e-12:
                    best, choice = total, (c_roots, w_roots, b_roots)
    return {k: roots for k, roots in zip(MAIN, choice) if roots}


def classify(mb: ModeBasis, lam: ArrayLike, vec: ArrayLike,
             partner: ArrayLike | None = None) -> list[str]:
    """Mode name of every root of one operating point (a list of n str; conjugates alike).

    ``mb`` is the model's :class:`ModeBasis`; ``lam`` (n,) and ``vec`` (n, n) the
    eigen-decomposition of the state matrix there. Capsize, weave and wobble are each given
    to at most one root (a pair counts once; a split weave's second root is ``weave_pair``)
    by the joint choice of :func:`assign_main`; every other root is named by its content
    (:func:`other_name`). ``partner`` (n,), each root's conjugate, saves finding it again.
    """
    cand = Candidates(mb, lam, vec, partner)
    names = _other_names(mb, cand.lam, cand.shares)
    for mode, roots in assign_main(cand).items():
        for k, r in enumerate(roots):
            names[r] = mode if k == 0 else f'{mode}_pair'
    for i, j in enumerate(cand.partner):       # a conjugate carries its upper member's name
        if j >= 0 and cand.lam[i].imag < 0:
            names[i] = names[j]
    return names


def name_roots(model: 'Model', lam: ArrayLike, vec: ArrayLike,
               basis: ModeBasis | None = None) -> list[str]:
    """Mode names of the roots ``lam`` (n,) with eigenvectors ``vec`` (n, n) of ``model``.

    A pure function of the operating point's eigen-decomposition (see the module doc).
    """
    return classify(basis or ModeBasis(model), lam, vec)


def analyse(model: 'Model',
            a: NDArray[np.float64]) -> list[tuple[complex, str, NDArray[np.complex128]]]:
    """[(lambda, name, vector)] of all roots of one state matrix ``a`` (n, n).

    Examples
    --------
    The benchmark bicycle at 5 m/s; Meijaard et al. (2007), Table 2, give weave
    -0.775341882 +- 4.46486771j, capsize -0.322866429, castering -14.0783714 (1/s):

    >>> from mp3_sim.model import Model
    >>> from mp3_sim.trim import straight
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> bike = Model(load_vehicle('benchmark_bicycle'), 'simplified', compiled=False)
    >>> trim = straight(bike, 5.0)
    >>> roots = analyse(bike, bike.linearize(trim.x, trim.z, trim.u)[0])
    >>> [(name, complex(round(lam.real, 5), round(lam.imag, 5))) for lam, name, _vec in roots
    ...  if name in ('capsize', 'weave', 'castering')]
    [('capsize', (-0.32286+0j)), ('weave', (-0.77534+4.46487j)),
     ('weave', (-0.77534-4.46487j)), ('castering', (-14.0784+0j))]
    """
    lam, vec = eigen(a)
    return list(zip(lam, name_roots(model, lam, vec), vec.T))
