# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""rclpy messages of ``mp3_stability_interfaces`` from the field dicts of the cores.

The cores build the fields without ROS (:func:`mp3_sim.operating_point.modal_analysis_fields`,
the same dicts the MCAP writer encodes); this module turns them into the generated message
objects a node publishes or a service returns.
"""

from __future__ import annotations

from typing import Any

from builtin_interfaces.msg import Time
from mp3_stability_interfaces.msg import Eigenvalue, ModalAnalysis, SteadyState
from std_msgs.msg import Header


def modal_analysis_message(fields: dict[str, Any]) -> ModalAnalysis:
    """Return the ``ModalAnalysis`` of :func:`~mp3_sim.operating_point.modal_analysis_fields`."""
    head = fields['header']
    plain = {k: v for k, v in fields.items()
             if k not in ('header', 'steady_state', 'eigenvalues')}
    return ModalAnalysis(
        header=Header(stamp=Time(**head['stamp']), frame_id=head['frame_id']),
        steady_state=SteadyState(**fields['steady_state']),
        eigenvalues=[Eigenvalue(**e) for e in fields['eigenvalues']], **plain)
