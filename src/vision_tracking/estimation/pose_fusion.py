"""Another SLAM's 2D pose made a full pose: what ``pose_fusion`` runs.

hector_mapping (and any 2D lidar SLAM) gives x, y and yaw in ``map`` (its
``slam_out_pose``: z = 0, roll = pitch = 0). The altitude comes from the same barometer +
sonar filter the scan matcher uses (:mod:`.altitude`), roll and pitch from the IMU at the
2D pose's stamp (:class:`.attitude.AttitudeHistory`): a 2D pose waits for the IMU to
reach its stamp (as the scan matcher's scans do: the attitude of 10 ms before, while
the tracker pitches to accelerate, put the target 1 cm off). A 2D pose whose values cannot be
true (not finite, a non-unit quaternion) never enters; a 2D pose with no IMU attitude
within ``max_attitude_age`` of its stamp gives a pose marked not ok (the attitude is not
known); until the barometer has anchored its bias the altitude is ``initial_z`` (as the
scan matcher's); no 2D pose for ``pose_timeout`` is localization lost (:meth:`PoseFusion.status`).
Poses in ``map`` (m, rad), times in s.
"""
import collections
import math

from vision_tracking import constants
from vision_tracking import params as P
from vision_tracking.estimation.altitude import (ALTITUDE, altitude_filter, take_baro,
                                                take_sonar)
from vision_tracking.estimation.attitude import AttitudeHistory, roll_pitch_of_quat
from vision_tracking.geometry import yaw_of_quat
from vision_tracking.params import configure

SCHEMA = P.Schema('pose_fusion', [
    P.num('initial_z', constants.PAPER_START[2], "the tracker's altitude at the start (the "
          "barometer's bias is anchored there)", 'm'),
] + ALTITUDE + [
    P.integer('sync_depth', 3, lo=1, unit='-', doc='2D poses waiting for the IMU to reach '
              'their stamp at most (1: none waits; the oldest is then fused with the '
              'nearest attitude)'),
    P.pos('max_attitude_age', 0.1, 'the IMU sample nearest a 2D pose may be this far from '
          'its stamp (else the pose is not ok: its tilt is not known)', 's'),
    P.pos('pose_timeout', 0.3, 'no 2D pose for this long (sim time): localization lost',
          's'),
    P.pos('max_abs_position', 1000.0, 'a 2D pose farther than this from the origin cannot '
          'be true: dropped', 'm'),
    P.pos('default_xy_variance', 1e-4, "the x, y variance when the 2D pose has no "
          "covariance (no poseupdate)", 'm²'),
    P.pos('default_yaw_variance', 1e-4, 'the yaw variance then', 'rad²'),
    P.pos('time_jump_back', 0.5, 'a 2D pose stamped this much before the last resets '
          '(a bag looped)', 's'),
])

Fused = collections.namedtuple('Fused', 'stamp xyz rpy ok reason cov')
"""One full pose: ``stamp`` as the 2D pose had it; xyz (m) and rpy (rad) in map; ``ok``
False (``reason`` says why) when its attitude is not known; ``cov`` the 6x6 covariance
(x, y, z, roll, pitch, yaw) as 36 floats, row-major."""


class PoseFusion(object):
    """2D poses, IMU, barometer and sonar in; :class:`Fused` poses out. Params:
    :data:`SCHEMA`. ``warn(text)`` is told what a user should see."""

    def __init__(self, params=None, warn=None, **overrides):
        self.p = p = configure(SCHEMA, params, overrides)
        self.warn = warn or (lambda text: None)
        self.alt = altitude_filter(p, p.initial_z)
        self.attitude = AttitudeHistory(1.0)
        self.rp = None                   # the latest IMU sample's (roll, pitch, var)
        self.last_t = None               # stamp of the last 2D pose (s)
        self.cov2d = None                # (t, 3x3 x, y, yaw) of the latest poseupdate
        self.pending = collections.deque()   # 2D poses waiting for the IMU
        self.count = 0

    def reset(self):
        self.alt.reset()
        self.attitude.clear()
        self.pending.clear()
        self.rp = None
        self.last_t = None
        self.cov2d = None

    # -- inputs --------------------------------------------------------------------
    def imu(self, t, quat, var):
        """An IMU orientation ``quat`` (x, y, z, w), variance ``var`` (rad^2) at ``t``: the
        :class:`Fused` poses it releases (a list); None when dropped (not a unit
        quaternion)."""
        rp = roll_pitch_of_quat(quat)
        if rp is None:
            self.warn('IMU orientation is not a unit quaternion, dropped')
            return None
        var = var if math.isfinite(var) and var > 0 else 1e-4
        self.rp = (rp[0], rp[1], var)
        self.attitude.add(t, rp[0], rp[1], var)
        return self._drain()

    def baro(self, t, z):
        """A barometer altitude ``z`` (m) at ``t``; False when dropped."""
        return take_baro(self.alt, t, z, self.warn)

    def sonar(self, t, r, r_min, r_max):
        """A sonar range ``r`` (m; valid in (r_min, r_max)) at ``t``; True when fused."""
        return take_sonar(self.alt, t, r, self.rp, r_min, r_max)

    def covariance(self, t, cov36):
        """A 2D pose's covariance (poseupdate: 36 floats, x, y, yaw used) stamped ``t``;
        False when it cannot be a covariance (not finite, a negative variance)."""
        if len(cov36) != 36 or not all(math.isfinite(c) for c in cov36):
            self.warn('poseupdate covariance not 36 finite numbers, dropped')
            return False
        idx = (0, 1, 5)
        c = [[float(cov36[6 * i + j]) for j in idx] for i in idx]
        if min(c[0][0], c[1][1], c[2][2]) < 0:
            self.warn('poseupdate covariance with a negative variance, dropped')
            return False
        self.cov2d = (t, c)
        return True

    def pose2d(self, t, position, quat, stamp=None):
        """A 2D pose at ``t`` (s): ``position`` (x, y[, z ignored]) m and orientation
        ``quat`` (x, y, z, w; only its yaw is used) in map. It waits for the IMU to reach
        its stamp (roll and pitch interpolated there), or for ``sync_depth`` - 1 more 2D
        poses. Returns the :class:`Fused` poses made now (a list: empty while it waits, or
        when the 2D pose cannot be true: dropped, with a warning)."""
        x, y = float(position[0]), float(position[1])
        if not all(math.isfinite(v) for v in (t, x, y)) or \
                math.hypot(x, y) > self.p.max_abs_position:
            self.warn('2D pose not finite or farther than %g m, dropped' % self.p.max_abs_position)
            return []
        if not all(math.isfinite(v) for v in quat) or \
                abs(math.sqrt(sum(v * v for v in quat)) - 1.0) > 0.1:
            self.warn('2D pose orientation is not a unit quaternion, dropped')
            return []
        if self.last_t is not None and t < self.last_t - self.p.time_jump_back:
            self.warn('time went backwards (%.3f -> %.3f s): reset' % (self.last_t, t))
            self.reset()
        if self.last_t is not None and t <= self.last_t:
            return []                    # a copy or out of order: the last one stands
        self.last_t = t
        self.count += 1
        self.pending.append((t, x, y, yaw_of_quat(quat), stamp if stamp is not None else t))
        return self._drain()

    def _drain(self):
        out = []
        while self.pending:
            t = self.pending[0][0]
            if not self.attitude.covers(t) and len(self.pending) < self.p.sync_depth and \
                    len(self.attitude) > 0:
                break                    # the IMU has not reached it yet: wait
            out.append(self._fuse(*self.pending.popleft()))
        return out

    def _fuse(self, t, x, y, yaw, stamp):
        age = self.attitude.age(t)
        ok, reason = True, ''
        if age > self.p.max_attitude_age:
            ok = False
            reason = 'no IMU attitude within %.2f s of the 2D pose (%s)' % (
                self.p.max_attitude_age, 'none yet' if math.isinf(age) else
                'the nearest %.2f s away' % age)
            roll, pitch, rp_var = self.rp or (0.0, 0.0, 1e-2)
            rp_var = max(rp_var, 1e-2)
        else:
            roll, pitch, rp_var = self.attitude.at(t)
        C = [0.0] * 36
        c2 = self.cov2d[1] if self.cov2d is not None else \
            [[self.p.default_xy_variance, 0, 0], [0, self.p.default_xy_variance, 0],
             [0, 0, self.p.default_yaw_variance]]
        for a, i in enumerate((0, 1, 5)):
            for b, j in enumerate((0, 1, 5)):
                C[6 * i + j] = float(c2[a][b])
        C[14] = self.alt.variance
        C[21] = C[28] = rp_var
        return Fused(stamp, (x, y, self.alt.z), (roll, pitch, yaw), ok, reason, C)

    def status(self, now):
        """(ok, reason) of the 2D pose stream at ``now`` (s): lost while no 2D pose came
        for ``pose_timeout``."""
        if self.last_t is None:
            return False, 'no 2D pose yet'
        age = now - self.last_t
        if age > self.p.pose_timeout:
            return False, 'no 2D pose for %.2f s (timeout %.2f s)' % (age, self.p.pose_timeout)
        return True, ''
