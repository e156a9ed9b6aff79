"""The tracker's pose at an image's stamp before the scan of that stamp is matched.

An image and the scan of the same stamp leave the simulator (or a drone) together; the
scan's pose comes 3-4 ms later, the image's detection in 1.5 ms. Waiting for the pose
was most of an image's latency to its target position. ``PosePredictor`` gives the pose
at the image's stamp at once: x, y, z and yaw moved on from the latest matched pose at
the velocity between it and the pose just before (one scan period, 25 ms, at most a
fraction of a millimetre off at the tracker's accelerations), roll and pitch from the IMU
at the stamp itself (interpolated as the scan matcher levels its scans: the same numbers
the scan matcher will publish for that stamp). Only forwards and only a little: beyond
``max_ahead`` of the latest pose, or while the IMU has not reached the stamp, there is
no prediction (the caller waits for the pose as before).

Times in s; poses map -> base_link as :class:`~vision_tracking.geometry.Transform`;
angles rad (REP-103 roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)).
"""
import math

import numpy as np

from vision_tracking.estimation.attitude import AttitudeHistory, roll_pitch_of_quat
from vision_tracking.geometry import Transform, matrix_to_rpy, rpy_to_matrix, wrap_angle


class PosePredictor(object):
    """IMU attitudes in (:meth:`imu`); :meth:`predict` the base pose at a stamp from the
    two latest matched poses. ``max_ahead`` (s): the furthest a pose is carried on."""

    def __init__(self, max_ahead=0.06, horizon=1.0):
        if not (max_ahead >= 0.0 and math.isfinite(max_ahead)):
            raise ValueError('max_ahead must be finite and >= 0, got %r' % (max_ahead,))
        self.max_ahead = float(max_ahead)
        self.attitude = AttitudeHistory(horizon)

    def imu(self, t, quat):
        """The IMU's orientation ``quat`` (x, y, z, w) at ``t`` (s); False (and nothing
        kept) when it is not a finite unit quaternion."""
        rp = roll_pitch_of_quat(quat)
        if rp is None:
            return False
        self.attitude.add(t, rp[0], rp[1], 0.0)
        return True

    def clear(self):
        self.attitude.clear()

    def predict(self, t, t1, pose1, t0, pose0):
        """map -> base_link at ``t`` (s), from the matched ``pose1`` at ``t1`` and
        ``pose0`` at ``t0`` < ``t1`` (Transforms); None when ``t`` is not in
        [t1, t1 + max_ahead] or the IMU has not reached ``t``."""
        dt = t - t1
        if not (0.0 <= dt <= self.max_ahead) or not t0 < t1 or \
                not self.attitude.covers(t):
            return None
        rate = dt / (t1 - t0)
        _, _, yaw1 = matrix_to_rpy(pose1.R)
        _, _, yaw0 = matrix_to_rpy(pose0.R)
        yaw = yaw1 + rate * wrap_angle(yaw1 - yaw0)
        xyz = pose1.t + rate * (pose1.t - pose0.t)
        roll, pitch, _ = self.attitude.at(t)
        return Transform(rpy_to_matrix(roll, pitch, yaw), np.array(xyz, dtype=float))
