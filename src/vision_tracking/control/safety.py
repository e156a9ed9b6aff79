"""The tracker's safety envelope and watchdogs, ROS-free.

A geofence box and an altitude band in ``map`` (m) that the tracker's command never leaves:
a velocity toward a side of the box is limited to what can still brake before it
(v <= sqrt(2 a d), d the distance left), so a target that leaves the fence is followed to the
fence and no further. Watchdogs: the pose (and ``localization_ok``, once it has been heard)
must be fresh, in sim time. Velocities m/s, times s.
"""
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.health import JUMP_BACK
from vision_tracking.params import configure

SCHEMA = P.Schema('safety', [
    P.vector('geofence', (-8.8, -2.0, 6.8, 7.6), 4, 'x_min, y_min, x_max, y_max of the box the '
             "tracker stays in (map; default: inside the indoor world's walls)", 'm'),
    P.num('min_altitude', 0.5, 'the command never takes the tracker below this', 'm'),
    P.num('max_altitude', 2.9, 'nor above this (below the wall tops: the lidar needs the '
          'walls)', 'm'),
    P.pos('max_vz', 1.0, 'vertical speed limit of the command', 'm/s'),
    P.pos('fence_accel', 1.0, 'the braking deceleration the fence and the altitude band '
          'allow for', 'm/s²'),
    P.pos('target_margin', 1.0, 'a target estimate farther than this outside the geofence '
          'cannot be true: dropped', 'm'),
    P.pos('pose_margin', 2.0, 'a pose farther than this outside the geofence or the altitude '
          'band cannot be true: dropped', 'm'),
    P.pos('pose_timeout', 0.4, 'a pose older than this (sim time): brake and hover (a pose '
          'source that crashed; one going down says localization_ok false first)', 's'),
    P.pos('localization_timeout', 0.5, 'localization_ok not refreshed for this long, once '
          'heard: brake and hover', 's'),
])

#: the geofence from a world file (the follower node's ~params)
WORLD = P.Schema('world_fence', [
    P.text('world_file', '', "a world file (config/worlds/*.yaml format): unless ~geofence "
           "is given, the geofence is the room its walls enclose around the middle of its "
           "boxes' extent, ~geofence_margin in ('': none)"),
    P.nonneg('geofence_margin', 0.2, "the geofence from ~world_file: this far inside the "
             "walls' inner faces", 'm'),
])


def world_geofence(path, margin):
    """(x_min, y_min, x_max, y_max) m: the room the walls of world file ``path`` enclose,
    ``margin`` m inside their inner faces (a bad file raises ConfigError naming
    ~world_file)."""
    from vision_tracking.sim.world import load_world
    return load_world(path, '~world_file').interior(margin)


class Envelope(object):
    """The geofence, the altitude band and the watchdogs. Params: :data:`SCHEMA`."""

    def __init__(self, params=None, **overrides):
        self.p = p = configure(SCHEMA, params, overrides)
        x0, y0, x1, y1 = p.geofence
        if not (x1 > x0 and y1 > y0):
            raise ConfigError('%s must have x_min < x_max and y_min < y_max, got %r'
                                % (p.label('geofence'), p.geofence))
        if not p.max_altitude > p.min_altitude:
            raise ConfigError('%s must be > %s' % (p.label('max_altitude'),
                                                     p.label('min_altitude')))
        self.lo = np.array([x0, y0])
        self.hi = np.array([x1, y1])

    def inside(self, xy, margin=0.0):
        xy = np.asarray(xy, dtype=float)[:2]
        return bool(np.all(xy >= self.lo - margin) and np.all(xy <= self.hi + margin))

    def plausible_target(self, xy):
        """False for an estimate that cannot be true: not finite, or far outside the fence."""
        xy = np.asarray(xy, dtype=float)[:2]
        return bool(np.all(np.isfinite(xy))) and self.inside(xy, self.p.target_margin)

    def plausible_pose(self, xyz):
        """False for a pose that cannot be true: not finite, or farther than pose_margin
        outside the geofence or the altitude band."""
        xyz = np.asarray(xyz, dtype=float)[:3]
        m = self.p.pose_margin
        return bool(np.all(np.isfinite(xyz))) and self.inside(xyz[:2], m) and \
            self.p.min_altitude - m <= xyz[2] <= self.p.max_altitude + m

    def _brake_limit(self, d):
        return math.sqrt(2.0 * self.p.fence_accel * max(d, 0.0))

    def limit_xy(self, v, xy):
        """``v`` (2,) world with each axis' speed toward a side of the fence limited to what
        can brake before it; outside the fence, only back in."""
        v = np.array(v, dtype=float)
        xy = np.asarray(xy, dtype=float)[:2]
        for k in (0, 1):
            if v[k] > 0:
                v[k] = min(v[k], self._brake_limit(self.hi[k] - xy[k]))
            elif v[k] < 0:
                v[k] = max(v[k], -self._brake_limit(xy[k] - self.lo[k]))
        return v

    def altitude(self, z):
        """An altitude setpoint ``z`` (m) clamped into the band."""
        return min(max(z, self.p.min_altitude), self.p.max_altitude)

    def limit_vz(self, vz, z):
        """``vz`` (m/s) within +-max_vz and braking before the band's ends."""
        vz = min(max(vz, -self.p.max_vz), self.p.max_vz)
        if vz > 0:
            vz = min(vz, self._brake_limit(self.p.max_altitude - z))
        elif vz < 0:
            vz = max(vz, -self._brake_limit(z - self.p.min_altitude))
        return vz

    def stale(self, t, pose_t, loc_t):
        """Why the inputs at ``t`` cannot be flown on ('' if they can): the pose's time
        ``pose_t``, the last localization_ok's arrival ``loc_t`` (None: never heard)."""
        if pose_t is not None and t - pose_t > self.p.pose_timeout:
            return 'pose %.2f s old' % (t - pose_t)
        if loc_t is not None and t - loc_t > self.p.localization_timeout:
            return 'localization_ok not refreshed for %.2f s' % (t - loc_t)
        # the clock went back (a bag looping, a simulator reset): what came before it is of
        # another timeline, however young it looks (t - pose_t < 0), until heard again
        for what, stamp in (('pose', pose_t), ('localization_ok', loc_t)):
            if stamp is not None and stamp - t > JUMP_BACK:
                return '%s from %.2f s ahead of the clock: the clock went back' \
                    % (what, stamp - t)
        return ''
