"""The tracker's pose: scan matcher, altitude filter and IMU attitude together.

What ``scan_matcher`` runs. A scan is matched once the IMU has reached its stamp (roll
and pitch are interpolated there), or when ``sync_depth - 1`` more scans have come (the
IMU is behind; the latest attitude is used if it is within ``max_attitude_age``). With
``imu_required`` (the default) a scan without an IMU attitude that near is not matched:
localization is lost until the IMU is back; without it, such a scan is levelled with
the nearest attitude, or as if level (and at once) while there is no IMU at all. Time
going back (a bag looping) resets everything. Poses in ``map`` (m, rad), times in s.
"""
import collections
import heapq
import math

import numpy as np

from vision_tracking import constants
from vision_tracking import params as P
from vision_tracking.estimation import scan_matcher as sm
from vision_tracking.estimation.altitude import (ALTITUDE, altitude_filter, take_baro,
                                                take_sonar)
from vision_tracking.estimation.attitude import AttitudeHistory, roll_pitch_of_quat
from vision_tracking.params import configure

SCHEMA = P.Schema('localizer', [
    P.vector('initial_pose', constants.PAPER_START, 4,
             'x, y, z, yaw of the tracker at the start (the first scan is placed there)',
             'm, rad'),
] + ALTITUDE + [
    P.integer('sync_depth', 3, lo=1, unit='-', doc='scans waiting for the IMU at most '
              '(1: none waits)'),
    P.flag('imu_required', True, 'a scan is matched only with an IMU attitude within '
           '~max_attitude_age of its stamp, else localization is lost (the follower holds): '
           'a tilted scan levelled as if level can be 20 cm off; false: such a scan is '
           'levelled with the nearest attitude, or as if level while there is none (a 2D '
           'lidar alone, as hector_mapping)'),
    P.pos('max_attitude_age', 0.1, 'the IMU sample nearest a scan may be this far from its '
          'stamp', 's'),
    P.pos('laser_z_band', 1.0, 'levelled returns farther than this above the base, or below '
          'it (unless still ~min_return_height above the floor), are dropped (hector\'s '
          'laser_z_min/max_value)', 'm'),
    P.nonneg('min_return_height', 0.6, 'levelled returns lower than this above the floor '
             '(the altitude estimate) are dropped: the floor, and what a tilted scan hits of '
             'low furniture. Above 2 m a band of 1 m below the base alone dropped the far '
             'walls a 12-19 deg tilt (the follower braking) hits: the scans went degenerate',
             'm'),
    P.pos('time_jump_back', 0.5, 'a scan stamped this much before the last resets '
          'localization (a bag looped); a barometer reading that old is dropped (late)', 's'),
] + sm.SCHEMA.prefixed(''))

Estimate = collections.namedtuple('Estimate', 'stamp result xyz rpy rp_var z_var')
"""One matched scan: ``stamp`` as the scan had it; ``result`` the scan matcher's Result;
xyz (m) and rpy (rad) in map; rp_var (rad^2) of roll and pitch; z_var (m^2)."""


class Localizer(object):
    """Scans, IMU, barometer and sonar in; :class:`Estimate` s out. Params: :data:`SCHEMA`.

    ``warn(text)`` is told what a user should see (``on_reset()`` when time went back).
    """

    def __init__(self, params=None, warn=None, on_reset=None, **overrides):
        self.p = p = configure(SCHEMA, params, overrides)
        self.warn = warn or (lambda text: None)
        self.on_reset = on_reset or (lambda: None)
        x, y, z, yaw = p.initial_pose
        self.matcher = sm.ScanMatcher({k: p[k] for k in sm.SCHEMA.defaults()}, (x, y, yaw))
        self.alt = altitude_filter(p, z)
        self.attitude = AttitudeHistory(1.0)
        self.pending = collections.deque()
        self.rp = None                   # (roll, pitch, var), the latest IMU sample
        # the barometer's and the sonar's readings not yet fused: each scan fuses those
        # stamped before it, in stamp order (fused as they came, the altitude a scan got
        # was that of whichever had come: a reading of the scan's instant, on its own
        # connection, came before the scan's IMU sample or after it, a run different on
        # every machine)
        self.heights = []                # heap of (t, not baro, n, kind, args)
        self._n = 0
        self.last_t = None               # stamp of the last scan (s)
        self.last = None                 # the last scan matcher Result

    def set_pose(self, x, y, yaw):
        """Start again at (x, y, yaw) in map (rviz's 2D Pose Estimate): a new map there;
        the altitude filter is kept."""
        self.matcher.reset((float(x), float(y), float(yaw)))
        self.pending.clear()

    def reset(self):
        self.matcher.reset()
        self.alt.reset()
        self.attitude.clear()
        self.pending.clear()
        del self.heights[:]
        self.rp = None
        self.last_t = None

    def _check_time(self, t):
        """Reset when ``t`` is older than the last scan by more than time_jump_back."""
        if self.last_t is not None and t < self.last_t - self.p.time_jump_back:
            self.warn('time went backwards (%.3f -> %.3f s): reset' % (self.last_t, t))
            self.reset()
            self.on_reset()
            return True
        return False

    # -- inputs --------------------------------------------------------------------
    def imu(self, t, quat, var):
        """An IMU orientation ``quat`` (x, y, z, w) with variance ``var`` (rad^2) at ``t``:
        the scans it releases, as Estimates (a list). A non-unit quaternion is dropped."""
        rp = roll_pitch_of_quat(quat)
        if rp is None:
            self.warn('IMU orientation is not a unit quaternion, dropped')
            return []
        roll, pitch = rp
        var = var if math.isfinite(var) and var > 0 else 1e-4
        self.rp = (roll, pitch, var)
        self.attitude.add(t, roll, pitch, var)
        return self._drain()

    def baro(self, t, z):
        """A barometer altitude ``z`` (m) at ``t``, fused with the next scan after it
        (:meth:`_fuse`); False when it was dropped. Only the scans tell that time went
        back: a reading ``time_jump_back`` s older than the last scan is a late one (a
        starved callback), dropped, not a reason to reset."""
        if self.last_t is not None and t < self.last_t - self.p.time_jump_back:
            self.warn('a barometer reading %.2f s older than the last scan: dropped'
                      % (self.last_t - t))
            return False
        self._height(t, 'baro', (z,))
        return True

    def sonar(self, t, r, r_min, r_max):
        """A sonar range ``r`` (m; valid in (r_min, r_max)) at ``t``, fused with the next
        scan after it, tilted by the attitude at its stamp."""
        self._height(t, 'sonar', (r, r_min, r_max))

    #: s: readings this much older than the newest one are fused without waiting for a
    #: scan (the lidar is out: the altitude goes on)
    HEIGHTS_SPAN = 0.5

    def _height(self, t, kind, args):
        # in stamp order, and at one stamp the barometer first: not in the order they came
        heapq.heappush(self.heights, (float(t), kind != 'baro', self._n, kind, args))
        self._n += 1
        self._fuse(t - self.HEIGHTS_SPAN, inclusive=True)

    def _fuse(self, t, inclusive=False):
        """Fuse the altitude readings stamped before ``t`` (s), oldest first."""
        while self.heights and (self.heights[0][0] < t or
                                (inclusive and self.heights[0][0] <= t)):
            ts, _, _, kind, args = heapq.heappop(self.heights)
            if kind == 'baro':
                take_baro(self.alt, ts, args[0], self.warn)
            else:
                att = self.attitude.at(ts)
                take_sonar(self.alt, ts, args[0], att or self.rp, args[1], args[2])

    def scan(self, t, angles, ranges, range_min, range_max, laser, stamp=None):
        """A scan at ``t`` (s): beam ``angles`` and ``ranges`` (N,), the lidar's range
        limits (m), ``laser`` the Transform base_link -> laser frame; ``stamp`` is handed
        back in its Estimate. Returns the Estimates of the scans matched now (a list)."""
        if self._check_time(t):
            self.pending.clear()
        self.last_t = t
        self.pending.append((t, stamp, angles, ranges, range_min, range_max, laser))
        return self._drain()

    def _drain(self):
        out = []
        p = self.p
        while self.pending:
            t = self.pending[0][0]
            behind = not self.attitude.covers(t) and (len(self.attitude) > 0 or p.imu_required)
            if behind and len(self.pending) < p.sync_depth:
                break
            t, stamp, angles, ranges, rmin, rmax, T = self.pending.popleft()
            # the altitude of the readings before the scan (those of its instant may have
            # come or not)
            self._fuse(t - 1e-6)
            age = self.attitude.age(t)
            if p.imu_required and age > p.max_attitude_age:
                # what the tilt was is not known: no scan levelled on a guess enters the map
                why = 'no IMU attitude within %.2f s of the scan (%s)' % (
                    p.max_attitude_age, 'none yet' if math.isinf(age) else
                    'the nearest %.2f s away' % age)
                self.warn(why + ': not matched')
                res = self.matcher.hold(t, why)
                roll, pitch, rp_var = self.rp or (0.0, 0.0, 1e-2)
                rp_var = max(rp_var, 1e-2)
            else:
                if behind:
                    self.warn('the IMU is behind the scans; levelling with its latest attitude')
                roll, pitch, rp_var = self.attitude.at(t) or (0.0, 0.0, 1e-2)
                below = max(p.laser_z_band, self.alt.z - p.min_return_height)
                pts = sm.level_points(angles, ranges, rmin, rmax, T.R, T.t, roll, pitch,
                                      -below, p.laser_z_band)
                res = self.matcher.process(t, pts)
            self.last = res
            x, y, yaw = res.pose
            out.append(Estimate(stamp, res, (x, y, self.alt.z), (roll, pitch, yaw), rp_var,
                                self.alt.variance))
        return out


class PoseMemory(object):
    """The last good pose and the map, kept where a restarted node finds them (amcl's
    save_pose_rate): a scan matcher that dies and is respawned starts where the tracker is,
    not at the run's start, and matches its first scan against the map it had.

    ``offer(t, e)`` (s, an :class:`Estimate`) -> [x, y, z, yaw] (m, rad, in map) to store as
    ``~initial_pose`` when ``e`` was matched (a pose predicted while lost is not kept) and
    1/``rate`` s passed since the last one kept (or time went back), else None; ``rate`` 0
    keeps nothing. ``latest`` is the last matched pose offered (kept at shutdown).
    ``map_due(t, n)``: the map (``n`` points) is to be stored: it changed since the last
    one stored and ``map_period`` s passed (0: never)."""

    def __init__(self, rate, map_period=0.0):
        self.period = 1.0 / rate if rate > 0 else None
        self.map_period = map_period if map_period > 0 else None
        self.last_t = None
        self.latest = None
        self.map_t, self.map_n = None, 0

    def offer(self, t, e):
        if self.period is None or not e.result.ok:
            return None
        self.latest = [round(float(v), 4) for v in (e.xyz[0], e.xyz[1], e.xyz[2], e.rpy[2])]
        if self.last_t is not None and self.last_t <= t < self.last_t + self.period:
            return None
        self.last_t = t
        return self.latest

    def map_due(self, t, n):
        if self.map_period is None or n == self.map_n:
            return False
        if self.map_t is not None and self.map_t <= t < self.map_t + self.map_period:
            return False
        self.map_t, self.map_n = t, n
        return True


def pose_covariance(res_cov, z_var, rp_var):
    """The 6x6 covariance (x, y, z, roll, pitch, yaw) of an :class:`Estimate`, row-major
    (36,) list: the matcher's (x, y, yaw) ``res_cov`` (3, 3), ``z_var`` m² (the altitude
    filter's), ``rp_var`` rad² (roll and pitch)."""
    C = np.zeros((6, 6))
    C[np.ix_([0, 1, 5], [0, 1, 5])] = res_cov
    C[2, 2] = z_var
    C[3, 3] = C[4, 4] = rp_var
    return C.reshape(-1).tolist()
