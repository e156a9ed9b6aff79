"""Constants of the paper's scenario, written once.

Positions in the world/map frame (m, REP-103), yaw in rad. Launch files cannot import
Python: their defaults of the same values are checked against these by a unit test.
"""
import math

PAPER_START = (-2.3744, -0.6065, 2.68734, math.pi / 2)
"""The tracker's initial pose in the paper: x, y, z (m), yaw (rad; pi/2 aligns the
image's right with world +x)."""

PAPER_START_POSITION = PAPER_START[:3]
"""The tracker's initial position (m): Eq. (1)'s origin."""

TARGET_HEIGHT = 0.3
"""m, the plane the target flies in (the target's altitude)."""

TARGET_TOP = 0.335
"""m, the plane the camera sees the target in: the top of its rotors, 3.5 cm above the
centre of the quadrotor flying at TARGET_HEIGHT (fitted: the pinhole estimate's error over
random poses is least for 0.33-0.34 m at 1.6, 2.2 and 2.7 m altitude)."""

TARGET_START = (-3.4, -1.0, TARGET_HEIGHT, 0.0)
"""The target's spawn pose: x, y, z (m), yaw (rad)."""

TARGET_PATH_CENTER = (-2.4, -0.2)
"""m, the centre of the target's rectangle, circle and figure eight."""

TF_SCALE = 32.0
"""Eq. (1)'s TF_scale: 2.5 cm in the image for 0.8 m real."""

TF_RESOLUTION = 3780.0
"""Eq. (1)'s TF_resolution, px/m (96 dpi)."""
