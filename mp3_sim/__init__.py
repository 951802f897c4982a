# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Vehicle models, tyres and integrators (no ROS imports in the core)."""
