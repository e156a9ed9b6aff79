"""A stand-in for another SLAM in the testbed: hector_mapping's 2D pose from ground truth.

``localization:=external_2d external_pose:=stand_in``: x, y and yaw of the vehicle's ground
truth, with seeded white noise, at ``rate`` (a 2D lidar SLAM's scan rate), z = 0 and roll =
pitch = 0 as hector_mapping's ``slam_out_pose``. Poses in ``map`` = world (m, rad), times
in s.
"""
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.params import configure

SCHEMA = P.Schema('slam_stand_in', [
    P.pos('rate', 40.0, "2D poses per second (hector_mapping: one per scan)", 'Hz'),
    P.nonneg('xy_noise', 0.005, 'white noise sigma of x and y', 'm'),
    P.nonneg('yaw_noise', 0.002, 'white noise sigma of the yaw', 'rad'),
    P.integer('seed', 0, lo=0, unit='-', doc='seed of the noise'),
])


class SlamStandIn(object):
    """Ground truth in, noisy 2D poses out at ``rate``. Params: :data:`SCHEMA`."""

    def __init__(self, params=None, **overrides):
        self.p = configure(SCHEMA, params, overrides)
        self.rng = np.random.default_rng(self.p.seed)
        self.next_t = None

    def pose(self, t, x, y, yaw):
        """Ground truth at ``t`` (s): ``(x, y, yaw)`` of the 2D pose to publish now, or None
        (not due yet). The next one is due a period after this one."""
        period = 1.0 / self.p.rate
        if self.next_t is not None and self.next_t - 2.0 * period <= t < self.next_t - 1e-9:
            return None
        # due: the next a period on (a gap, or time gone back: a period from now)
        keep = self.next_t is not None and self.next_t - 1e-9 <= t < self.next_t + period
        self.next_t = self.next_t + period if keep else t + period
        n = self.rng.standard_normal(3)
        yaw_out = math.atan2(math.sin(yaw + self.p.yaw_noise * n[2]),
                             math.cos(yaw + self.p.yaw_noise * n[2]))
        return (x + self.p.xy_noise * n[0], y + self.p.xy_noise * n[1], yaw_out)

    def covariance(self):
        """The 2D pose's covariance as poseupdate's 36 floats (x, y, yaw set)."""
        C = [0.0] * 36
        C[0] = C[7] = max(self.p.xy_noise, 1e-4) ** 2
        C[35] = max(self.p.yaw_noise, 1e-4) ** 2
        return C
