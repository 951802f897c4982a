# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""MCAP files: writing, recovery and the 3D channels.

The writer of whole, typed logs (`mcap_log`), recovery of a file whose writer died
(`recover`) and the 3D channels of a simulation (`visual`).
"""
