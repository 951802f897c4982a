# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Modal analysis: eigenvalues, mode labels from eigenvector content, tracking, critical speeds.

Labels follow the motorcycle literature (Sharp 1971; Meijaard et al. 2007; Cossalter 2006):
  capsize   - real, slow, roll dominated (lean falls over or recovers monotonically)
  weave     - low-frequency out-of-plane oscillation of roll, yaw, steer and lateral motion
              (and its two real roots at walking speed for the benchmark bicycle)
  wobble    - higher-frequency (4-15 Hz) steer-dominated oscillation of the front assembly
  castering - fast real steer-dominated mode (the benchmark's)
  others    - bounce, pitch, front_tilt (four-link beta), front_hop, rear_hop, longitudinal,
              tyre_<wheel> (relaxation-dominated), constraint (the stiff non-slip dampers).

Eigenvector content is measured on displacement amplitudes: rate states are divided by the
eigenvalue (w = lambda q), lateral displacements are divided by the wheelbase to become angles.
Tracking across speed matches neighbours by the Hungarian assignment on a cost that mixes
eigenvalue distance and the modal assurance criterion (MAC) of the eigenvectors.
"""

import math

import numpy as np
from scipy.optimize import brentq, linear_sum_assignment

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
}
OUT_OF_PLANE = ('roll', 'steer', 'yaw', 'lateral', 'tilt')
CONSTRAINT_LIMIT = 1e4   # |lambda| above this (1/s) belongs to the stiff non-slip realisation


# Left/right pairs of the three-wheeler: their sum moves in the symmetry plane, their
# difference out of it (differential spin goes with yaw, differential lever travel with tilt).
PAIRS = (('chi11_dot', 'chi12_dot', 'forward', 'yaw'),
         ('theta11', 'theta12', 'front_susp', 'tilt'),
         ('theta11_dot', 'theta12_dot', 'front_susp', 'tilt'),
         ('left.slip_x', 'right.slip_x', 'tyre_front', 'tyre_front'),
         ('left.slip_y', 'right.slip_y', 'tyre_front', 'tyre_front'))


def content(model, lam, vec):
    """Share (sum 1) of each state group in an eigenvector's displacement amplitudes."""
    names = model.state_names
    scale = abs(lam) if abs(lam) > 1e-6 else 1.0
    wb = float(model.vehicle.get('wheelbase'))
    rates = set(model.defn.w_names)
    amp = {}
    for i, n in enumerate(names):
        a = vec[i] / scale if n in rates else vec[i]
        if n in ('u', 'v'):
            a = a / wb                      # displacement -> angle over the wheelbase
        elif n.startswith('chi'):
            a = a * model.wheel_radius('rear' if n.startswith('chi2') else 'front') / wb
        amp[n] = a
    # When the vehicle leans on level ground the four-link follows beta = -k phi (k = 1 when
    # the wheel planes contain the tube axes and the arm axis is along x; in general
    # k = (1 + tube_offset/b) / cos(caster), b the arm half-length). Tilt is measured from
    # that kinematic lean, so a leaning mode is not mistaken for a tilt mode.
    if 'beta' in amp:
        k = _lean_ratio(model.vehicle)
        for arm, roll in (('beta', 'phi'), ('beta_dot', 'phi_dot')):
            amp[arm] = amp[arm] + k * amp[roll]
    out = {}

    def put(group, a):
        out[group] = out.get(group, 0.0) + abs(a) ** 2
    for left, right, sym, anti in PAIRS:
        if left in amp and right in amp:
            al, ar = amp.pop(left), amp.pop(right)
            put(sym, (al + ar) / np.sqrt(2))
            put(anti, (al - ar) / np.sqrt(2))
    for n, a in amp.items():
        group = next((g for g, members in GROUPS.items() if n in members), None)
        if group is None:
            group = 'tyre_' + n.split('.')[0] if '.' in n else 'other'
        put(group, a)
    tot = sum(out.values()) or 1.0
    return {k: v / tot for k, v in out.items()}


def _lean_ratio(vehicle):
    """-d(beta)/d(phi) at upright for both front wheels on the ground (small angles)."""
    track = float(vehicle.get('track'))
    toff = float(vehicle.get('four_link.tube_offset'))
    half = track / 2 - toff
    return (1 + toff / half) / math.cos(float(vehicle.get('steering.caster')))


def label(model, lam, vec):
    """Descriptive label of one mode from its eigenvalue and eigenvector content."""
    if abs(lam) > CONSTRAINT_LIMIT:
        return 'constraint'
    c = content(model, lam, vec)
    tyre = sum(v for k, v in c.items() if k.startswith('tyre_'))
    if tyre > 0.6:
        return max((k for k in c if k.startswith('tyre_')), key=c.get)
    oop = sum(c.get(k, 0) for k in OUT_OF_PLANE)
    freq = abs(lam.imag) / (2 * math.pi)
    if c.get('forward', 0) > 0.5:
        return 'longitudinal'
    if oop < 0.5:
        for g, name in (('bounce', 'bounce'), ('pitch', 'pitch'),
                        ('front_susp', 'front_hop')):
            if c.get(g, 0) == max(c.get(k, 0) for k in ('bounce', 'pitch', 'front_susp')):
                return name
    # Lever travel and arm tilt join weave and wobble at speed; only a mode made mostly of
    # them is the four-link's own.
    if c.get('tilt', 0) > 0.6:
        return 'front_tilt'
    steer, roll = c.get('steer', 0), c.get('roll', 0)
    if abs(lam.imag) > 1e-9:
        if freq > 4.0 and steer >= roll:
            return 'wobble'
        # a slow, stable, almost pure roll oscillation is capsize that has met another real
        # root (tyre-relaxation machines at speed), not weave
        if roll > 0.9 and freq < 1.5 and lam.real < 0:
            return 'capsize'
        return 'weave'
    if steer > roll:
        return 'castering'
    return 'capsize'


def eigen(model, a):
    """All eigenvalues and eigenvectors of A, sorted by |lambda| (conjugates kept)."""
    lam, vec = np.linalg.eig(a)
    order = np.lexsort((-lam.imag, np.abs(lam)))
    return lam[order], vec[:, order]


def analyse(model, a):
    """[(lambda, label, vector)] for a state matrix A, labelled, with one weave/wobble each.

    The per-mode rule can name two oscillatory modes alike; then the lower-frequency,
    roll-richer one keeps 'weave' and the steer-richer one keeps 'wobble', and extra ones get
    a numbered suffix, so labels stay unique at each speed.
    """
    lam, vec = eigen(model, a)
    modes = [[lam[i], label(model, lam[i], vec[:, i]), vec[:, i]] for i in range(lam.size)]
    upper = [m for m in modes if m[0].imag >= 0]
    for name in ('weave', 'wobble', 'capsize', 'castering'):
        same = [m for m in upper if m[1] == name]
        if len(same) > 1:
            if name == 'wobble':
                same.sort(key=lambda m: -content(model, m[0], m[2]).get('steer', 0))
            elif name == 'weave':
                same.sort(key=lambda m: abs(m[0].imag))
            elif name == 'castering':       # the fast, stable steer root
                same.sort(key=lambda m: m[0].real)
            else:                           # capsize: the slowest roll root
                same.sort(key=lambda m: abs(m[0]))
            for k, m in enumerate(same[1:], start=2):
                m[1] = f'{name}_{k}'
    for m in modes:   # a conjugate carries its partner's label
        if m[0].imag < 0:
            partner = min(upper, key=lambda o: abs(o[0] - np.conj(m[0])))
            m[1] = partner[1]
    return [tuple(m) for m in modes]


def track(sweep_modes):
    """Order modes consistently across speeds: list of tracks, each a list of (lam, vec).

    ``sweep_modes`` is a list (per speed) of lists of (lambda, label, vector). Returns
    ``tracks[k][i] = index of the mode of track k at speed i``.
    """
    if not sweep_modes:
        return []
    n = min(len(m) for m in sweep_modes)
    tracks = [[j] for j in range(n)]
    for i in range(1, len(sweep_modes)):
        prev, cur = sweep_modes[i - 1], sweep_modes[i]
        cost = np.zeros((n, len(cur)))
        for a, tr in enumerate(tracks):
            la, _, va = prev[tr[-1]]
            for b, (lb, _, vb) in enumerate(cur):
                mac = abs(np.vdot(va, vb)) ** 2 / max(
                    np.vdot(va, va).real * np.vdot(vb, vb).real, 1e-300)
                dist = abs(la - lb) / (1.0 + abs(la) + abs(lb))
                cost[a, b] = dist + 0.5 * (1 - mac)
        rows, cols = linear_sum_assignment(cost)
        for a, b in zip(rows, cols):
            tracks[a].append(b)
    return tracks


def critical_speeds(speeds, real_parts_by_mode):
    """Speeds where a mode's real part changes sign: [(mode, speed, direction)].

    ``real_parts_by_mode`` maps a mode label to a callable re(v) (exact, from the model) and a
    sampled array; sign changes between samples are refined with Brent's method on re(v).
    direction is 'destabilising' (re goes + with speed) or 'stabilising'.
    """
    out = []
    for mode, (func, samples) in real_parts_by_mode.items():
        for i in range(len(speeds) - 1):
            a, b = samples[i], samples[i + 1]
            if not (np.isfinite(a) and np.isfinite(b)) or a == 0 or np.sign(a) == np.sign(b):
                continue
            try:
                v = brentq(func, speeds[i], speeds[i + 1], xtol=1e-10, rtol=1e-12)
            except ValueError:
                v = speeds[i] - a * (speeds[i + 1] - speeds[i]) / (b - a)
            out.append((mode, float(v), 'destabilising' if b > a else 'stabilising'))
    return sorted(out, key=lambda t: t[1])
