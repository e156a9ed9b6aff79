"""Thin ROS 1 nodes wiring the core modules to topics, params and tf."""
