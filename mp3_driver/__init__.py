# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Virtual driver (controllers), driver node, rider-input injection and replay nodes."""
