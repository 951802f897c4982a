# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Modes against speed: roots followed as branches, each named for what it is, critical speeds.

- `branches`: eigenvalue continuity of a matrix family (no vehicle knowledge);
- `tracks`: which branch carries each mode at each speed, and where a mode changes branch;
- `sweep`: :class:`~mp3_analysis.modes.sweep.EigenSweep`, trims, linearization, branches, names
  and critical speeds at a list of speeds.

What a root *is* at one operating point is decided in ``mp3_sim.modes`` (docs/numerics.md,
"Mode names").
"""
