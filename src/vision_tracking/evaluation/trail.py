"""A decimated trail of a vehicle's poses, for display (ground_truth_path, rviz).

Positions in the frame of the poses (m); times in s.
"""
import math


class Trail(object):
    """Keeps a pose when it is at least ``min_distance`` (xy distance + |dz|, m) from the
    last kept one, at most ``max_poses`` (the oldest go first); time going back (a bag
    looped) starts a new trail (as ``reset()`` does). ``add(t, xyz, item)`` -> True when
    ``item`` was kept;
    ``items`` the kept ones, oldest first."""

    def __init__(self, min_distance, max_poses):
        self.min_distance, self.max_poses = float(min_distance), int(max_poses)
        self.last_t = None
        self.reset()

    def reset(self):
        """Start a new trail (the next pose is kept whatever its distance)."""
        self.items, self.last = [], None

    def add(self, t, xyz, item):
        if self.last_t is not None and t < self.last_t:
            self.reset()
        self.last_t = t
        if self.last is not None:
            q = self.last
            if math.hypot(xyz[0] - q[0], xyz[1] - q[1]) + abs(xyz[2] - q[2]) < self.min_distance:
                return False
        self.last = tuple(xyz)
        self.items.append(item)
        if len(self.items) > self.max_poses:
            del self.items[0]
        return True
