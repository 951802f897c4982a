# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The mode namer of the simulator's ``~/linearize``: ``name_roots(model, lam, vec)``.

One operating point's eigen-decomposition in, one mode name per eigenvalue out (a complex
pair shares its name). This is the only place the simulator layer reaches the analysis layer's
mode naming; it goes when the pointwise namer lands in the simulator core.
"""

from __future__ import annotations

import numpy as np


def name_roots(model, lam: np.ndarray, vec: np.ndarray) -> list:
    """Mode names of the eigenvalues ``lam`` (n,) with eigenvectors ``vec`` (n, n)."""
    # TODO(lead): mp3_sim.modes -- replace this body by mp3_sim.modes.name_roots.
    # It is mp3_analysis.modes.analyse after its eigen() call: a one-speed branch set named
    # by ModeNames, conjugates taking their partner's name.
    from mp3_analysis import branches, modes

    b = branches.track_sequence([0.0], [lam], [vec])
    per_branch = modes.ModeNames(model, b).names
    names = [''] * lam.size
    for i in range(b.count):
        names[b.root[i, 0]] = per_branch[i]
    partner = b.snapshots[0].partner
    for j in range(lam.size):
        if lam[j].imag < 0:
            names[j] = names[partner[j]]
    return names
