"""Localization: a 2D lidar scan matcher and an altitude filter."""
