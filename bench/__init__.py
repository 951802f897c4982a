# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Benchmarks: medians over repeated runs. Never tests, never fail on time."""
