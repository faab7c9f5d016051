"""Longitudinal Zeppelin NT-class airship model, environment and simulation (no ROS)."""
