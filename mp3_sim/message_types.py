# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""ROS message type names as strings (no ROS import): ``pkg/msg/Type`` <-> (pkg, Type).

Shared by the MCAP writer of the cores (``mp3_analysis.recording.mcap_log``) and the nodes
(``mp3_sim.ros.node_common.message_class``), so both read a type name the same way.
"""

from mp3_sim.errors import InputError


def split_type(type_name: str) -> tuple[str, str]:
    """Split ``pkg/msg/Type`` or ``pkg/Type`` into (pkg, Type).

    >>> split_type('geometry_msgs/msg/TransformStamped')
    ('geometry_msgs', 'TransformStamped')
    """
    parts = type_name.split('/')
    if len(parts) == 3 and parts[1] == 'msg':
        return parts[0], parts[2]
    if len(parts) == 2:
        return parts[0], parts[1]
    raise InputError(f'not a ROS message type name: {type_name!r} (expected pkg/msg/Type)')
