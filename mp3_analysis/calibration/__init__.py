# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Calibration to the paper's conclusions (issue 19): the most plausible pair that obeys them.

``margins``: each conclusion as smooth margins (>= 0 holds) of the eigenvalue series of the
straight-running sweeps, with exact gradients through :mod:`mp3_analysis.sensitivity`;
``problem``: the range-normalised variables, the data maps and one evaluation; ``solve``: SLSQP
(gradient-based), feasibility, binding bounds, the study's own checks at the result; ``files``:
the calibrated vehicle and tyre files; ``report``; ``cli`` (`mp3-stability calibrate`).
"""
