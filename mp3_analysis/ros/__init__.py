# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""ROS 2 outer layer of mp3_analysis: the analysis node (live MCAP recording, linearize calls).

May import rclpy, ROS messages and any core; no core imports it. Start with analysis_node.py;
mcap_ros.py adds rclpy serialization and topic recording to mp3_analysis.recording.mcap_log.
"""
