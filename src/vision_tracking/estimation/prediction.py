"""The tracker's pose at an image's stamp before the scan of that stamp is matched.

An image and the scan of the same stamp leave the simulator (or a drone) together; the
scan's pose comes 3-4 ms later, the image's detection in 1.5 ms. Waiting for the pose
was most of an image's latency to its target position. ``PosePredictor`` gives the pose
at the image's stamp at once: x, y and z moved on from the latest matched pose at the
velocity between it and the pose just before; yaw turned on by the gyro's yaw rate
integrated from the latest pose's stamp to the image's (the tracker's yaw wobbles with
its attitude, which the gyro follows and the last two poses' rate does not); roll and
pitch from the IMU at the stamp itself (interpolated as the scan matcher levels its
scans: the same numbers the scan matcher will publish for that stamp). Without gyro
samples around both stamps the yaw is carried on at the poses' rate. Only forwards and
only a little: beyond ``max_ahead`` of the latest pose, or while the IMU has not reached
the stamp, there is no prediction (the caller waits for the pose).

Times in s; poses map -> base_link as :class:`~vision_tracking.geometry.Transform`;
angles rad (REP-103 roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)); body rates rad/s
in the IMU's (base_link's) axes.
"""
import bisect
import collections
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.estimation.attitude import AttitudeHistory, roll_pitch_of_quat
from vision_tracking.geometry import Transform, matrix_to_rpy, rpy_to_matrix, wrap_angle


#: rad/s: beyond any MEMS gyro's full scale (2000 deg/s is 34.9): not a measurement
MAX_RATE = 35.0

#: the target localizer's prediction ~params
SCHEMA = P.Schema('prediction', [
    P.flag('predict_pose', True, "pinhole: when tf has no pose at a detection's stamp yet, "
           'predict it (the latest pose at its velocity, turned by the gyro, roll and pitch '
           'from raw_imu) instead of waiting for it'),
    P.nonneg('max_prediction', 0.06, 'the furthest ahead of the latest pose in tf a pose '
             'is predicted (beyond: wait for tf)', 's'),
])


class YawRateHistory(object):
    """The last ``horizon`` s of (t, yaw rate) samples; :meth:`integral` over a span."""

    def __init__(self, horizon=1.0):
        self.horizon = float(horizon)
        self.t = collections.deque()
        self.rate = collections.deque()

    def __len__(self):
        return len(self.t)

    def clear(self):
        self.t.clear()
        self.rate.clear()

    def add(self, t, rate):
        if self.t and t <= self.t[-1]:
            if t == self.t[-1]:
                return                    # a copy
            self.clear()                  # time went back (a bag looped)
        self.t.append(float(t))
        self.rate.append(float(rate))
        while self.t[0] < t - self.horizon:
            self.t.popleft()
            self.rate.popleft()

    def integral(self, a, b):
        """The yaw turned from ``a`` to ``b`` >= ``a`` (s), rad: the rate linear between
        samples (trapezoids); None unless samples at or before ``a`` and at or after
        ``b`` are in."""
        ts, rs = self.t, self.rate
        if not ts or ts[0] > a or ts[-1] < b:
            return None

        def at(t):                        # ts[0] <= t <= ts[-1]
            k = bisect.bisect_left(ts, t)  # ts[k - 1] < t <= ts[k]
            if k == 0 or ts[k] == t:
                return rs[k]
            return rs[k - 1] + (t - ts[k - 1]) / (ts[k] - ts[k - 1]) * (rs[k] - rs[k - 1])
        knots = [(a, at(a))] + [(ts[k], rs[k]) for k in range(bisect.bisect_right(ts, a),
                                                              bisect.bisect_left(ts, b))]
        knots.append((b, at(b)))
        return sum(0.5 * (r0 + r1) * (t1 - t0) for (t0, r0), (t1, r1) in zip(knots, knots[1:]))


def yaw_rate(roll, pitch, gyro):
    """REP-103 yaw rate (rad/s, about the world's z) from body rates ``gyro`` (x, y, z)
    rad/s at ``roll``, ``pitch`` rad: (q sin(roll) + r cos(roll)) / cos(pitch)."""
    return (gyro[1] * math.sin(roll) + gyro[2] * math.cos(roll)) / math.cos(pitch)


class PosePredictor(object):
    """IMU attitudes and body rates in (:meth:`imu`); :meth:`predict` the base pose at a
    stamp from the two latest matched poses. ``max_ahead`` (s): the furthest a pose is
    carried on."""

    def __init__(self, max_ahead=0.06, horizon=1.0):
        if not (max_ahead >= 0.0 and math.isfinite(max_ahead)):
            raise ValueError('max_ahead must be finite and >= 0, got %r' % (max_ahead,))
        self.max_ahead = float(max_ahead)
        self.attitude = AttitudeHistory(horizon)
        self.yaw_rate = YawRateHistory(horizon)

    def imu(self, t, quat, gyro=None):
        """The IMU's orientation ``quat`` (x, y, z, w) and body rates ``gyro`` (x, y, z;
        rad/s, None: not measured) at ``t`` (s); False (and nothing kept) when the
        quaternion is not a finite unit one or a rate is not finite or beyond MAX_RATE."""
        rp = roll_pitch_of_quat(quat)
        if rp is None:
            return False
        if gyro is not None:
            if not all(math.isfinite(w) and abs(w) <= MAX_RATE for w in gyro):
                return False
            if abs(rp[1]) < 1.5:          # yaw rate defined away from pitch +-90 deg
                self.yaw_rate.add(t, yaw_rate(rp[0], rp[1], gyro))
        self.attitude.add(t, rp[0], rp[1], 0.0)
        return True

    def clear(self):
        self.attitude.clear()
        self.yaw_rate.clear()

    def predict(self, t, t1, pose1, t0, pose0):
        """map -> base_link at ``t`` (s), from the matched ``pose1`` at ``t1`` and
        ``pose0`` at ``t0`` < ``t1`` (Transforms): x, y, z at their velocity between the
        two, yaw turned by the gyro when its samples span [t1, t] (else at the poses'
        rate), roll and pitch the IMU's at ``t``; None when ``t`` is not in
        [t1, t1 + max_ahead] or the IMU has not reached ``t``."""
        dt = t - t1
        if not (0.0 <= dt <= self.max_ahead) or not t0 < t1 or \
                not self.attitude.covers(t):
            return None
        rate = dt / (t1 - t0)
        _, _, yaw1 = matrix_to_rpy(pose1.R)
        turned = self.yaw_rate.integral(t1, t)
        if turned is None:
            _, _, yaw0 = matrix_to_rpy(pose0.R)
            turned = rate * wrap_angle(yaw1 - yaw0)
        yaw = yaw1 + turned
        xyz = pose1.t + rate * (pose1.t - pose0.t)
        roll, pitch, _ = self.attitude.at(t)
        return Transform(rpy_to_matrix(roll, pitch, yaw), np.array(xyz, dtype=float))
