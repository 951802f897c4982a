# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Core 3 of 3: mode sweeps, studies, sensitivities, nonlinear analysis, MCAP, the CLI.

Imports mp3_sim and mp3_driver, no rclpy (the analysis node is in mp3_analysis.ros). Rooms
(docs/architecture.md, "Layers"): cli/ (parser and sub-commands), modes/ (branches, mode
tracks, EigenSweep), recording/ (MCAP), validation/, study/, robustness/, sensitivity/,
calibration/, nonlinear/, ros/. Start reading at cli/parser.py, then modes/sweep.py and
mp3_sim/modes.py (what a root is), then study/.
"""
