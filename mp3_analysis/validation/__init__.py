# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Validation against published results: Sharp (1971) standard machine, Tables 1-3 (`sharp1971`).

The Meijaard et al. (2007) benchmark is checked by the tests (test/test_whipple_benchmark.py).
"""
