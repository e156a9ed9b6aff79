"""A stand-in for another SLAM in the testbed: hector_mapping's 2D pose from ground truth.

``localization:=external_2d external_pose:=stand_in``: x, y and yaw of the vehicle's ground
truth at ``rate`` (a 2D lidar SLAM's scan rate), z = 0 and roll = pitch = 0 as
hector_mapping's ``slam_out_pose``, with seeded errors of two kinds, as a scan matcher on
an occupancy grid has them: a slowly wandering offset (first-order Gauss-Markov:
``drift_xy`` m and ``drift_yaw`` rad standard deviation, correlation time ``drift_tau``;
the map's own error, shared by consecutive poses) and a per-pose jitter (white:
``xy_noise`` m, ``yaw_noise`` rad). Poses in ``map`` = world (m, rad), times in s.
"""
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.params import configure

SCHEMA = P.Schema('slam_stand_in', [
    P.pos('rate', 40.0, "2D poses per second (hector_mapping: one per scan)", 'Hz'),
    P.nonneg('xy_noise', 0.002, 'white jitter sigma of x and y, per pose', 'm'),
    P.nonneg('yaw_noise', 0.001, 'white jitter sigma of the yaw, per pose', 'rad'),
    P.nonneg('drift_xy', 0.01, 'standard deviation of the wandering x, y offset', 'm'),
    P.nonneg('drift_yaw', 0.002, 'standard deviation of the wandering yaw offset', 'rad'),
    P.pos('drift_tau', 5.0, 'correlation time of the wandering offset', 's'),
    P.integer('seed', 0, lo=0, unit='-', doc='seed of the errors'),
])


class SlamStandIn(object):
    """Ground truth in, 2D poses with errors out at ``rate``. Params: :data:`SCHEMA`."""

    def __init__(self, params=None, **overrides):
        self.p = configure(SCHEMA, params, overrides)
        self.rng = np.random.default_rng(self.p.seed)
        self.next_t = None
        self.t = None                    # time of the last pose (s)
        self.drift = np.zeros(3)         # x, y (m), yaw (rad) offsets now

    def _drift(self, t):
        """The wandering offset moved on to ``t`` (exact discretization of the process)."""
        sd = np.array([self.p.drift_xy, self.p.drift_xy, self.p.drift_yaw])
        if self.t is None or t < self.t:
            self.drift = sd * self.rng.standard_normal(3)        # stationary start
        else:
            a = math.exp(-(t - self.t) / self.p.drift_tau)
            self.drift = a * self.drift + sd * math.sqrt(1 - a * a) * \
                self.rng.standard_normal(3)
        self.t = t

    def pose(self, t, x, y, yaw):
        """Ground truth at ``t`` (s): ``(x, y, yaw)`` of the 2D pose to publish now, or None
        (not due yet). The next one is due a period after this one."""
        period = 1.0 / self.p.rate
        if self.next_t is not None and self.next_t - 2.0 * period <= t < self.next_t - 1e-9:
            return None
        # due: the next a period on (a gap, or time gone back: a period from now)
        keep = self.next_t is not None and self.next_t - 1e-9 <= t < self.next_t + period
        self.next_t = self.next_t + period if keep else t + period
        self._drift(t)
        n = self.rng.standard_normal(3)
        a = yaw + self.drift[2] + self.p.yaw_noise * n[2]
        return (x + self.drift[0] + self.p.xy_noise * n[0],
                y + self.drift[1] + self.p.xy_noise * n[1], math.atan2(math.sin(a), math.cos(a)))

    def covariance(self):
        """The 2D pose's covariance as poseupdate's 36 floats (x, y, yaw set)."""
        C = [0.0] * 36
        C[0] = C[7] = max(self.p.xy_noise ** 2 + self.p.drift_xy ** 2, 1e-8)
        C[35] = max(self.p.yaw_noise ** 2 + self.p.drift_yaw ** 2, 1e-8)
        return C
