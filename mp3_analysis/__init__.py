# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Steady states, linearization, modal analysis, study report and the `mp3-stability` CLI."""
