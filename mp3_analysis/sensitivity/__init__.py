# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Exact eigenvalue sensitivities (issue 19): which numbers decide stability, and by how much.

``exact`` holds the derivative of one eigenvalue of a steady state with respect to the model's
parameter vector p (left and right eigenvectors, CasADi second derivatives, the trim's own
dependence through the implicit-function theorem); ``keys`` maps p to the vehicle's ranged keys;
``analysis`` runs it over a sweep's named modes and critical speeds; ``figures`` draws the
tornado charts; ``cli`` is the `sensitivity` sub-command. No ROS, no Dask.
"""
