# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Vehicle modes: eigenvector content, and names given once per branch (mp3_analysis.branches).

Names follow the motorcycle literature (Sharp 1971; Meijaard et al. 2007; Cossalter 2006):
  capsize   - non-oscillatory or slow, roll/yaw/lateral (lean) motion
  weave     - low-frequency oscillation of roll, yaw, steer and lateral motion (at walking
              speed the benchmark bicycle's weave is two real roots)
  wobble    - steer-dominated oscillation of the front assembly
  others    - the dominant content: castering (real steer), longitudinal, bounce, pitch,
              front_hop (front suspension), front_tilt (four-link beta), frame_twist and
              rider_lean (the full model's compliance joints, out of plane), tyre_<wheel>
              (relaxation), roll, yaw, lateral, constraint (the stiff non-slip dampers).

Content is measured on displacement amplitudes: rates are divided by the eigenvalue
(w = lambda q), and every coordinate becomes a displacement over the wheelbase (lengths as
they are, wheel spin times the radius, suspension levers times their length, four-link arms
times their half-length; angles of whole bodies as they are).
There are no thresholds on shares or frequencies: each of capsize, weave and wobble goes to
the branch that scores best for it (a product of shares, oscillation ratio |Im|/|lam| and a
soft preference for slow capsize and weave roots and a fast wobble, against the vehicle's own
rate sqrt(g / wheelbase)), at the speed where that choice is least ambiguous (largest margin
over the runner-up, where the winner shows that kind), and the name is then
carried along the branch. Where a named branch's content turns into another kind, an
``exchange`` event says so; the name stays.
"""

import math

import numpy as np

from mp3_analysis import branches as br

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
WEAVE_SCALE = 4.0        # weave competes on slowness at ~4 sqrt(g/w) (~10 1/s, 1.7 Hz)
CONSTRAINT_LIMIT = 1e4   # |lambda| above this (1/s) belongs to the stiff non-slip realisation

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

    def __init__(self, model):
        """Precompute the row scaling and the linear map from states to content rows."""
        names = model.state_names
        wb = float(model.vehicle.get('wheelbase'))
        self.rate = np.array([n in set(model.defn.w_names) for n in names])
        lengths = _lengths(model)
        self.scale = np.array([lengths.get(n.removesuffix('_dot'), wb) / wb for n in names])
        self.omega0 = math.sqrt(float(model.vehicle.get('gravity')) / wb)
        self.groups, self.mix, self.indicator = _content_map(model, names)
        self.group_index = {g: k for k, g in enumerate(self.groups)}

    def displacement(self, lam, vec):
        """(n, m) eigenvectors in displacement amplitudes (rates / lambda, angles for x, y)."""
        lam = np.asarray(lam, complex)
        div = np.where(np.abs(lam) > 1e-3, lam, 1e-3)
        rows = np.where(self.rate[:, None], 1.0 / div[None, :], 1.0)
        return vec * rows * self.scale[:, None]

    def content(self, lam, vec):
        """(ngroups, m) shares of each state group in each eigenvector (columns sum to 1)."""
        amp = self.indicator @ (np.abs(self.mix @ self.displacement(lam, vec)) ** 2)
        tot = amp.sum(axis=0)
        return amp / np.where(tot > 0, tot, 1.0)

    def share(self, shares, *groups):
        """Sum of the shares of ``groups`` (rows of ``shares``; absent groups count 0)."""
        rows = [self.group_index[g] for g in groups if g in self.group_index]
        return shares[rows].sum(axis=0) if rows else np.zeros(shares.shape[1])


def _lengths(model):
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


def _content_map(model, names):
    """Return (groups, M, G): the content of group g is (G @ |M @ amplitudes|^2)[g].

    When the vehicle leans on level ground the four-link follows beta = -k phi, so tilt is
    measured from that kinematic lean and a leaning mode is not mistaken for a tilt mode.
    """
    idx = {n: i for i, n in enumerate(names)}
    rows, groups = [], []

    def add(group, coeffs):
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


def _lean_ratio(vehicle):
    """-d(beta)/d(phi) at upright for both front wheels on the ground (small angles).

    k = (1 + tube_offset / b) / cos(caster), b the arm half-length track/2 - tube_offset.
    """
    track = float(vehicle.get('track'))
    toff = float(vehicle.get('four_link.tube_offset'))
    half = track / 2 - toff
    return (1 + toff / half) / math.cos(float(vehicle.get('steering.caster')))


def content(model, lam, vec):
    """Share (sum 1) of each state group in one eigenvector's displacement amplitudes."""
    mb = ModeBasis(model)
    shares = mb.content(np.array([lam]), np.asarray(vec)[:, None])[:, 0]
    return {g: float(s) for g, s in zip(mb.groups, shares)}


def kind_scores(mb, lam, shares):
    """Return (kinds, (nkinds, m) scores in [0, 1]): how much each root is of each kind.

    capsize = lean share x (1 - oscillation ratio); weave = lean share x oscillation ratio;
    wobble = steer share x oscillation ratio; castering = steer share x (1 - oscillation
    ratio); each times the out-of-plane share.
    The remaining kinds (front_tilt, longitudinal, bounce, pitch, front_hop, tyre_*) score
    their group's share. Constraint roots score 0 everywhere.
    """
    lam = np.asarray(lam, complex)
    mag = np.abs(lam)
    osc = np.abs(lam.imag) / np.where(mag > 0, mag, 1.0)
    oop = mb.share(shares, *OUT_OF_PLANE)
    lean = mb.share(shares, *LEAN)
    steer = mb.share(shares, 'steer')
    live = (mag <= CONSTRAINT_LIMIT).astype(float)
    rest = [k for k, g in enumerate(mb.groups) if g not in LEAN + ('steer',)]
    main = np.array([lean * (1 - osc) * oop, lean * osc * oop,
                     steer * osc * oop, steer * (1 - osc) * oop])
    kinds = list(MAIN) + ['castering'] + [OTHER_NAMES.get(mb.groups[k], mb.groups[k])
                                          for k in rest]
    return kinds, np.vstack([main, shares[rest]]) * live


def other_name(mb, lam, shares):
    """Descriptive name of a root that is none of capsize, weave, wobble (its main content)."""
    if abs(lam) > CONSTRAINT_LIMIT:
        return 'constraint'
    g = mb.groups[int(np.argmax(shares))]
    if g == 'steer':
        return 'castering' if lam.imag == 0 else 'steer'
    return OTHER_NAMES.get(g, g)


class ModeNames:
    """Names of the branches of one sweep, and exchange events (see the module doc).

    Attributes: ``names`` (nb,) per branch; ``character`` (nb, ngrid) the kind each branch's
    content shows at each grid speed; ``events`` [dict(kind='exchange', param, branches,
    from_kind, to_kind)].
    """

    def __init__(self, model, branches, basis=None):
        """Score every branch at every grid speed, assign the main names, name the rest."""
        self.mb = basis or ModeBasis(model)
        b = branches
        ks = b.on_grid
        nb, ng = b.count, ks.size
        self.kinds = None
        scores, shares = [], []
        for k in ks:
            s = b.snapshots[k]
            lam = s.lam[b.root[:, k]]
            sh = self.mb.content(lam, s.vec[:, b.root[:, k]])
            kinds, sc = kind_scores(self.mb, lam, sh)
            sc = sc * (lam.imag >= 0)            # a pair is scored once, on its upper member
            self.kinds = kinds
            scores.append(sc)
            shares.append(sh)
        self.scores = np.stack(scores, axis=2)   # (nkinds, nb, ng)
        # among capsize and weave candidates the slow one wins, among wobble candidates the
        # fast one: slowness 1 / (1 + |lam| / w), w = omega0 for capsize and the weave scale
        # w = WEAVE_SCALE x omega0 for weave; wobble takes the complement |lam| / (|lam| + w)
        self.select = self.scores[:len(MAIN)].copy()
        mag = np.abs(b.grid(b.lam))
        w = WEAVE_SCALE * self.mb.omega0
        self.select[0] /= 1.0 + mag / self.mb.omega0
        self.select[1] /= 1.0 + mag / w
        self.select[2] *= mag / (mag + w)
        self.shares = np.stack(shares, axis=2)   # (ngroups, nb, ng)
        self.lam = b.grid(b.lam)
        self.partner = b.grid(b.partner)
        self.reference = {}                     # main name -> (branch, grid index)
        self.names = self._assign_main(nb, ng)
        self._name_others(b)
        self.character = self._character()
        self.events = self._exchanges(b)

    def _assign_main(self, nb, ng):
        """Greedy on margin: the kind whose best branch leads the runner-up most goes first.

        A kind's reference speed is where its best free branch leads the runner-up most,
        among the speeds where that branch is more of this kind than of the out-of-plane
        kinds still unassigned (suspension or tyre content that couples in, as in tight
        turns, does not count against it; nor does a steer-rich low-speed weave once the
        wobble has its own branch). A kind with no such speed does not exist here.
        """
        names = [None] * nb
        todo = list(MAIN)
        while todo:
            best = None
            free = np.array([n is None for n in names])
            rivals = [self.kinds.index(q) for q in todo + ['castering']]
            for kind in todo:
                sc = np.where(free[:, None], self.select[MAIN.index(kind)], 0.0)
                top2 = np.sort(sc, axis=0)[-2:] if nb > 1 else np.vstack([0 * sc, sc])
                winner = np.argmax(sc, axis=0)
                shows = np.array(rivals)[np.argmax(self.scores[rivals][:, winner, np.arange(ng)],
                                                   axis=0)] == self.kinds.index(kind)
                margin = np.where(shows, top2[1] - top2[0], 0.0)
                k = int(np.argmax(margin))
                cand = (margin[k], kind, int(winner[k]), k)
                if best is None or cand[0] > best[0]:
                    best = cand
            margin, kind, branch, k = best
            todo.remove(kind)
            if margin > 0:
                names[branch] = kind
                self.reference[kind] = (branch, k)
                if self.partner[branch, k] >= 0:     # its conjugate is not another mode
                    names[self.partner[branch, k]] = f'{kind}_pair'
        return names

    def _name_others(self, b):
        """Other branches: their main content where it is most pronounced.

        (The conjugate of a main branch at its reference speed was already named
        ``<name>_pair``: it shows only where the pair is split into two real roots, as the
        benchmark's low-speed weave.)
        """
        for i, name in enumerate(self.names):
            if name is not None:
                continue
            sh = self.shares[:, i, :]
            live = np.abs(self.lam[i]) <= CONSTRAINT_LIMIT
            k = int(np.argmax(np.where(live, sh.max(axis=0), -1.0)))
            self.names[i] = other_name(self.mb, self.lam[i, k], sh[:, k])

    def _character(self):
        """(nb, ng) kind index with the highest score at each grid speed (-1: lower member)."""
        ch = np.argmax(self.scores, axis=0)
        return np.where(self.scores.max(axis=0) > 0, ch, -1)

    def _exchanges(self, b):
        """Where a main branch's content turns into another kind (and back): events."""
        out = []
        params = b.params[b.on_grid]
        for i, name in enumerate(self.names):
            if name not in MAIN:
                continue
            ch = self.character[i]
            for k in range(1, ch.size):
                if ch[k] < 0 or ch[k - 1] < 0 or ch[k] == ch[k - 1]:
                    continue
                out.append(dict(kind='exchange', param=float(0.5 * (params[k - 1] + params[k])),
                                branches=(i,), name=name, from_kind=self.kinds[ch[k - 1]],
                                to_kind=self.kinds[ch[k]], lam=complex(self.lam[i, k])))
        return out


def eigen(a):
    """All eigenvalues and eigenvectors of A, sorted by |lambda| (conjugates kept)."""
    lam, vec = np.linalg.eig(a)
    order = np.lexsort((-lam.imag, np.abs(lam)))
    return lam[order], vec[:, order]


def analyse(model, a):
    """[(lambda, name, vector)] of one state matrix: the naming of a one-speed sweep."""
    lam, vec = eigen(a)
    b = br.track_sequence([0.0], [lam], [vec])
    names = ModeNames(model, b).names
    out = [None] * lam.size
    for i in range(b.count):
        out[b.root[i, 0]] = (lam[b.root[i, 0]], names[i], vec[:, b.root[i, 0]])
    for j, (lm, name, v) in enumerate(out):     # a conjugate carries its partner's name
        if lm.imag < 0:
            out[j] = (lm, out[b.snapshots[0].partner[j]][1], v)
    return out
