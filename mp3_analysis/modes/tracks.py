# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Which branch carries each mode at each speed of a sweep, and where a mode changes branch.

Two identities per root (docs/numerics.md, "Mode names"): the *branch* is eigenvalue
continuity (mp3_analysis.modes.branches), the *mode* is what the root is at that speed
(mp3_sim.modes.classify, a function of the operating point alone). Where the two part - a
veering, where two roots approach and swap eigenvectors, or a coalescence - the mode moves to
another branch; this module records that as an event:

  exchange - mode M moves from branch a to branch b (``branches`` 'a;b')
  appear   - M is given to a root that was something else (``detail`` says what)
  vanish   - M's root becomes something else, e.g. mainly in-plane (``detail`` says what)

A mode is never pinned to a branch it has left.
"""

from typing import Any

import numpy as np
from numpy.typing import NDArray

from mp3_sim.modes import MAIN, classify
from mp3_analysis.modes.branches import Branches
from mp3_sim.modes import ModeBasis

MODE_EVENTS = ('exchange', 'appear', 'vanish')


class ModeTracks:
    """Mode labels of every branch at every snapshot of a tracked sweep, and mode events.

    Attributes: ``label`` (nb, nk) object array, the mode of branch b at snapshot k (a pair's
    two branches alike); ``carrier`` {mode: (nk,) int} the branch standing for the mode at
    each snapshot (the upper member of a pair; -1 where absent); ``events`` [dict(kind, k,
    mode, branches, detail)], k the snapshot after the change.
    """

    def __init__(self, branches: Branches, basis: ModeBasis) -> None:
        """Classify every snapshot's roots (``basis`` the model's mp3_sim.modes.ModeBasis)."""
        b = branches
        nb, nk = b.count, len(b.snapshots)
        self.label = np.empty((nb, nk), object)
        for k, s in enumerate(b.snapshots):
            names = np.array(classify(basis, s.lam, s.vec, s.partner), object)
            self.label[:, k] = names[b.root[:, k]]
        stands = (b.lam.imag >= 0)                    # upper member of a pair, or a real root
        self.carrier: dict[str, NDArray[np.intp]] = {}
        for mode in MAIN:
            hit = (self.label == mode) & stands
            self.carrier[mode] = np.where(hit.any(axis=0), np.argmax(hit, axis=0), -1)
        self.events = self._events(b)

    def _events(self, b: Branches) -> list[dict[str, Any]]:
        """Exchange, appear and vanish events of the main modes, in snapshot order."""
        out: list[dict[str, Any]] = []
        for mode in MAIN:
            c = self.carrier[mode]
            for k in range(1, c.size):
                was, now = int(c[k - 1]), int(c[k])
                if was == now or (was >= 0 and now >= 0 and b.partner[was, k] == now):
                    continue                           # same branch, or the same pair
                if was >= 0 and now >= 0:
                    detail = (f'branch {was} becomes {self.label[was, k]}; '
                              f'branch {now} was {self.label[now, k - 1]}')
                    out.append(dict(kind='exchange', k=k, mode=mode, branches=(was, now),
                                    detail=detail))
                elif now >= 0:
                    out.append(dict(kind='appear', k=k, mode=mode, branches=(now,),
                                    detail=f'was {self.label[now, k - 1]}'))
                else:
                    out.append(dict(kind='vanish', k=k, mode=mode, branches=(was,),
                                    detail=f'becomes {self.label[was, k]}'))
        return sorted(out, key=lambda e: e['k'])
