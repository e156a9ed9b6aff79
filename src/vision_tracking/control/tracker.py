"""The tracker's controller: what ``trajectory_follower`` runs, in the paper's mode or live.

:func:`make_controller` makes the one ``~mode`` names. :class:`PaperTracker`: ``capturing``
(hold the initial position while the target flies its path and the desired points come
in) -> ``following`` (the N frames of the capture window, re-based on the tracker's
position, point to point) -> ``done`` (hold). :class:`LiveTracker`: ``live`` (above the
target) or ``holding`` (no target yet, or lost), then ``searching`` (with
``search_altitude`` > 0: after ``search_after`` s without the target it climbs to the
search altitude, where the camera sees more, and returns to its own altitude once the
target is back). Both (:class:`TrackerController`, what they share): ``holding`` (brake to
zero velocity) while localization is not ok, or the pose or localization_ok is stale (the
watchdogs of :mod:`.safety`), and back when they are fresh and ok. The command never
leaves the safety envelope (geofence, altitude band, speed limits) and is never
non-finite.

Inputs by method (each with its stamp, s): ``pose``, ``localization``,
``desired_point`` and ``target_state`` (paper), ``target`` and ``no_target`` (live);
``step(t)`` gives the command. Positions in map (m), yaw rad, velocities m/s; the command
is in the yaw-aligned body frame of cmd_vel.
"""
import collections
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.control import live as live_mod
from vision_tracking.control import waypoints as ptp_mod
from vision_tracking.control.live import LiveController
from vision_tracking.control import safety
from vision_tracking.control.pid import brake_step, limit_rate
from vision_tracking.control.safety import Envelope
from vision_tracking.control.states import FollowerState as S
from vision_tracking.control.waypoints import PointToPoint, pick_frames, rebase
from vision_tracking.geometry import wrap_angle
from vision_tracking.params import configure

OWN = [
    P.choice('mode', 'paper', ('paper', 'live'), "paper: the paper's capture then point to "
             'point | live: stay above the moving target'),
    P.integer('n_frames', 23, lo=2, doc="N: frames of the target's lap that make the desired "
              'trajectory', unit='-'),
    P.choice('capture', 'driver', ('driver', 'duration'), "the capture window: the target "
             "driver's running..done on target_state, or capture_duration s from the first "
             'desired point'),
    P.pos('capture_duration', 30.0, 'capture window with capture = duration', 's'),
    P.integer('max_desired_points', 100000, lo=2, unit='-',
              doc='desired points kept during the capture'),
    P.num('altitude', -1.0, 'altitude held (< 0: the altitude of the first pose)', 'm'),
    P.nonneg('kz', 1.0, 'altitude hold gain', '1/s'),
    P.nonneg('kyaw', 1.0, 'yaw hold gain', '1/s'),
    P.pos('max_accel', 1.5, 'rate limit of the horizontal command outside live tracking (a '
          'gentle tilt keeps the lidar on the walls)', 'm/s²'),
    P.num('search_altitude', -1.0, 'live: without the target for search_after s, climb to '
          'this altitude to widen the view, and return once it is back (< 0: no search)', 'm'),
    P.nonneg('search_after', 1.0, 'live: time without the target before the search', 's'),
    P.nonneg('hold_kp', 0.8, 'position gain of a hold', '1/s'),
    P.pos('hold_max_speed', 0.5, 'per-axis speed limit of a hold', 'm/s'),
]

#: the live loop's params are ``live/...`` (``~live/kp``); ``live_kp`` and the like are
#: their old names, taken with a deprecation until the next release
SCHEMA = P.Schema('tracker', OWN + safety.SCHEMA.prefixed('') + ptp_mod.SCHEMA.prefixed('') +
                  live_mod.SCHEMA.prefixed('live/'),
                  renamed=live_mod.SCHEMA.renames('live/', 'live_'))

Command = collections.namedtuple('Command', 'vx vy vz wz')
"""cmd_vel in the yaw-aligned body frame: vx, vy, vz (m/s), wz (rad/s)."""


def tick_commands(now, target_cmd_t, period, fill_after):
    """Whether a ~rate tick at ``now`` (s) commands while commands are made on each target
    estimate (the last at ``target_cmd_t``, s, or None): only when no estimate came for
    ``fill_after`` periods (``period`` s). With ``fill_after`` below 1 a tick can fall
    between two estimates at some phases of the timer (a respawn picks one): the second
    command's short dt feeds noise through the derivative and the lag feed-forward."""
    if target_cmd_t is None:
        return True
    return not -period <= now - target_cmd_t < fill_after * period


def world_to_body(vx, vy, yaw):
    """World-frame (vx, vy) into the yaw-aligned frame of cmd_vel."""
    c, s = math.cos(yaw), math.sin(yaw)
    return c * vx + s * vy, -s * vx + c * vy


class TrackerController(object):
    """What the paper's and the live controller share (see the module): the pose and
    localization inputs and their watchdogs, stop / start / restart, the hold, the brake
    while no pose is trusted, the altitude and yaw hold and the envelope of every command.
    A mode's class gives its own following (:meth:`_follow`); :func:`make_controller` makes
    the one ``~mode`` names. Params: :data:`SCHEMA`.

    Callbacks (all optional): ``on_state(state, why)``; ``on_waypoints(frames (N, 2),
    altitude)`` once the desired trajectory is made; ``on_reached(i, n)`` per waypoint;
    ``warn(text)`` for what a user should see.
    """

    mode = None                          # 'paper' or 'live': the class's
    first_state = None                   # the state it starts (and restarts) in

    def __init__(self, params=None, on_state=None, on_waypoints=None, on_reached=None,
                 warn=None, **overrides):
        self.p = p = configure(SCHEMA, params, overrides)
        self.on_state = on_state or (lambda s, why: None)
        self.on_waypoints = on_waypoints or (lambda frames, z: None)
        self.on_reached = on_reached or (lambda i, n: None)
        self.warn = warn or (lambda text: None)
        self.envelope = Envelope(p)
        self.rejected = {}               # kind -> estimates dropped as impossible
        self.reset()

    def reset(self):
        """Back to the start: no pose, no desired points, the first state."""
        self.stopped = False
        self.pose_ = None                # (t, x, y, z, yaw)
        self.loc_ok = True
        self.loc_t = None                # when localization_ok was last heard (s)
        self.altitude = self.p.altitude
        self.yaw_hold = None
        self.hold_xy = None
        self.v_prev = np.zeros(2)
        self.brake_v = None              # the braking velocity while no pose is trusted
        self.brake_u = None              # and its last command
        self.t = None
        self.alt_target = None           # the altitude held instead of ``altitude`` (m)
        self.state = None
        self.resume_state = self.first_state
        self._set_state(self.resume_state)

    def stop(self):
        """Hover and hold where the tracker is until ``start()`` (a user's stop)."""
        self.stopped = True
        self._set_state(S.STOPPED, 'stop requested')

    def start(self):
        """Go on after ``stop()``: live tracking again, or paper mode where it was."""
        if self.stopped:
            self.stopped = False
            self._set_state(self.resume_state, 'start requested')

    def restart(self):
        """Paper mode: capture the target's lap again (live: forget the target), keeping
        the pose and the altitude and yaw being held."""
        pose, loc, alt, yaw = self.pose_, (self.loc_ok, self.loc_t), self.altitude, \
            self.yaw_hold
        self.reset()
        self.pose_, (self.loc_ok, self.loc_t), self.altitude, self.yaw_hold = \
            pose, loc, alt, yaw

    def _set_state(self, s, why=''):
        s = S(s)                         # a FollowerState, or ValueError
        if s != self.state:
            if self.state not in (None, S.STOPPED, S.HOLDING, S.SEARCHING):
                self.resume_state = self.state   # where start() goes back to
            # a hold starts where the vehicle is now (a search goes on with the hold it
            # climbs from: a new one while it still brakes would pull it back)
            if {self.state, s} != {S.HOLDING, S.SEARCHING}:
                self.hold_xy = None
            self.state = s
            self.on_state(s, why)

    # -- inputs ------------------------------------------------------------------
    def pose(self, t, xyz, yaw):
        """The tracker's pose: ``xyz`` (m, map) and ``yaw`` (rad) at ``t`` (s); one that
        cannot be true (not finite, far outside the envelope) is dropped: False."""
        if not (self.envelope.plausible_pose(xyz) and math.isfinite(yaw) and
                math.isfinite(t)):
            self.rejected['pose'] = self.rejected.get('pose', 0) + 1
            self.warn('pose (%s) dropped: outside the envelope or not finite'
                      % ', '.join('%.2f' % v for v in xyz[:3]))
            return False
        x, y, z = (float(v) for v in xyz)
        self.pose_ = (t, x, y, z, float(yaw))
        self._pose_taken(t, x, y)
        if self.yaw_hold is None:
            self.yaw_hold = float(yaw)
        if self.altitude < 0:
            self.altitude = z
        return True

    def _pose_taken(self, t, x, y):
        """A mode's use of a pose just taken (``t`` s, ``x``, ``y`` m)."""

    def localization(self, ok, t=None):
        """localization_ok heard at ``t`` (s; None: no watchdog on it)."""
        self.loc_ok = bool(ok)
        self.loc_t = t

    def progress(self):
        """What a restarted follower takes up (paper mode: :meth:`PaperTracker.progress`);
        None."""
        return None

    def resume(self, progress):
        """Take a :meth:`progress` up (paper mode only); False: nothing changed."""
        return False

    def hold(self, xy):
        """Velocity (2,) back to where the hold started."""
        if self.hold_xy is None:
            self.hold_xy = np.array(xy)
        e = self.hold_xy - np.asarray(xy)
        return np.clip(self.p.hold_kp * e, -self.p.hold_max_speed, self.p.hold_max_speed)

    # -- the loop ----------------------------------------------------------------
    def step(self, t):
        """The Command at ``t`` (s), or None while there is no pose yet."""
        dt = 0.0 if self.t is None else t - self.t
        self.t = t
        if self.pose_ is None:
            return None
        pose_t, x, y, z, yaw = self.pose_
        why = 'localization lost' if not self.loc_ok else \
            self.envelope.stale(t, pose_t, self.loc_t)
        if self.stopped:
            return self._command(self.hold((x, y)), x, y, z, yaw)
        if why:
            # no trustworthy pose: brake to zero velocity and say so
            self._untrusted(why)
            return self._brake(dt, x, y, yaw)
        self.brake_v = self.brake_u = None
        vxy = self._follow(t, x, y)
        # acceleration limit: a gentle tilt keeps the lidar on the walls (live tracking
        # limits its reference velocity itself)
        if self.state != S.LIVE:
            vxy = limit_rate(vxy, self.v_prev, self.p.max_accel, dt)
        return self._command(vxy, x, y, z, yaw)

    def _untrusted(self, why):
        """The pose cannot be trusted (``why``): the state the mode shows then."""

    def _follow(self, t, x, y):
        """The mode's world-frame velocity (2,) m/s at ``t`` (s), the tracker at ``x``,
        ``y`` (m) with a trusted pose."""
        raise NotImplementedError

    # the brake's start velocity (m/s, world), its deceleration (m/s²) and the vehicle's
    # velocity lag fed forward (s; 0: none)
    def _brake_from(self):
        return self.v_prev

    def _brake_accel(self):
        return self.p.max_accel

    def _vehicle_lag(self):
        return self.p['live/vehicle_lag']

    def _brake(self, dt, x, y, yaw):
        """The Command while no pose can be trusted: the velocity (the last one the poses
        showed, live mode; else the last command) brought to zero at the max_accel of the
        mode, open loop, with the vehicle's velocity lag (live/vehicle_lag) fed forward as
        the live loop does: a vehicle at 0.5 m/s stops in 0.05 m, not the 0.17 m of a zero
        command into hector's 1/3 s velocity loop. Then zero; no climb, no turn. Without a
        known lag (live/vehicle_lag 0) a zero command at once (a ramp would only be
        slower)."""
        lag = self._vehicle_lag()
        if lag <= 0:
            self.v_prev = np.zeros(2)
            return Command(0.0, 0.0, 0.0, 0.0)
        if self.brake_v is None:
            self.brake_v = np.array(self._brake_from(), dtype=float)
        if dt <= 0:                      # a command at the same (or an earlier) time: again
            u = self.brake_u if self.brake_u is not None else self.brake_v
        else:
            self.brake_v, u = brake_step(self.brake_v, self._brake_accel(), lag, dt)
        self.brake_u = u
        self.v_prev = np.zeros(2)
        if not np.all(np.isfinite(u)):
            return Command(0.0, 0.0, 0.0, 0.0)
        bx, by = world_to_body(*self.envelope.limit_xy(u, (x, y)), yaw)
        return Command(bx, by, 0.0, 0.0)

    def live_outputs(self, t):
        """What the live loop shows at ``t`` (s), copies: (aim (2,) m or None, the
        reference velocity (2,) m/s or None, the altitude held (m, 0 when none), the target
        filter's (position (2,), xy covariance (2, 2)) or None); outside live mode only
        the altitude."""
        return None, None, self._altitude_shown(), None

    def _altitude_shown(self):
        return self.altitude if self.altitude is not None else 0.0

    def _command(self, vxy, x, y, z, yaw):
        """The Command for the world-frame ``vxy``, inside the envelope, altitude and yaw
        held; zero if anything in it is not finite."""
        vxy = self.envelope.limit_xy(vxy, (x, y))
        self.v_prev = np.asarray(vxy, dtype=float)
        alt = self.altitude if self.alt_target is None else self.alt_target
        vz = self.envelope.limit_vz(self.p.kz * (self.envelope.altitude(alt) - z), z)
        bx, by = world_to_body(vxy[0], vxy[1], yaw)
        cmd = Command(bx, by, vz, self.p.kyaw * wrap_angle(self.yaw_hold - yaw))
        if not all(math.isfinite(c) for c in cmd):
            self.warn('a non-finite command was computed; zero sent instead')
            self.v_prev = np.zeros(2)
            return Command(0.0, 0.0, 0.0, 0.0)
        return cmd


class PaperTracker(TrackerController):
    """The paper's mode: ``capturing`` (hold while the target flies its lap and the desired
    points come in), ``following`` (the N frames of the capture window, re-based on the
    tracker's position, point to point), ``done`` (hold). Inputs beside the pose:
    ``desired_point`` and ``target_state``; or ``follow`` a given path."""

    mode = 'paper'
    first_state = S.CAPTURING

    def __init__(self, params=None, **kw):
        super(PaperTracker, self).__init__(params, **kw)
        p = self.p
        self.ptp_params = ptp_mod.SCHEMA.resolve({k: p[k] for k in ptp_mod.SCHEMA.defaults()},
                                                 p.prefix)

    def reset(self):
        self.path = None                 # desired points (t, x, y) of the capture
        self.window = [None, None]       # capture window (s): target running .. done
        self.first_path_t = None
        self.ptp = None
        self.frames = None
        super(PaperTracker, self).reset()

    def desired_point(self, t, xy, now):
        """A desired point ``xy`` (m) stamped ``t``, received at ``now`` (s)."""
        if self.path is None:
            self.path = []
            self.first_path_t = now
        if len(self.path) < self.p.max_desired_points:
            self.path.append((t, float(xy[0]), float(xy[1])))

    def target_state(self, state, now):
        """The target driver's state at ``now`` (s): the capture window."""
        if state == 'running' and self.window[0] is None:
            self.window[0] = now
        elif state == 'done' and self.window[1] is None:
            self.window[1] = now

    def capture_done(self, now):
        if self.path is None:
            return False
        if self.p.capture == 'driver':
            return self.window[1] is not None
        return now - self.first_path_t >= self.p.capture_duration

    def start_following(self):
        _, x0, y0, _, _ = self.pose_
        t0, t1 = self.window if self.p.capture == 'driver' else (None, None)
        pts = [(x, y) for t, x, y in self.path
               if (t0 is None or t >= t0 - 1e-6) and (t1 is None or t <= t1 + 1e-6)]
        if len(pts) < 2:
            self.warn('only %d desired points in the capture window; waiting' % len(pts))
            return
        self.frames = rebase(pick_frames(pts, self.p.n_frames), (x0, y0))
        waypoints = self.frames[1:]      # frame 1 is the initial position: N-1 targets
        self.ptp = PointToPoint(waypoints, self.ptp_params, on_reached=self.on_reached)
        self.on_waypoints(self.frames, self.altitude)
        self._set_state(S.FOLLOWING, '%d frames, %d waypoints'
                        % (len(self.frames), len(waypoints)))

    def follow(self, points):
        """Follow ``points`` [(x, y), ...] m in map point to point (a given desired path,
        e.g. an action's goal) instead of capturing the target's lap; from the current
        pose. False (nothing changed) before the first pose, or with no point."""
        pts = [(float(x), float(y)) for x, y in points]
        if self.pose_ is None or not pts or \
                not all(math.isfinite(v) for p in pts for v in p):
            return False
        self.stopped = False
        self.frames = [self.pose_[1:3]] + pts
        self.ptp = PointToPoint(pts, self.ptp_params, on_reached=self.on_reached)
        self.on_waypoints(self.frames, self.altitude)
        self.resume_state = S.FOLLOWING
        self._set_state(S.FOLLOWING, '%d waypoints given' % len(pts))
        return True

    def progress(self):
        """The progress a restarted follower takes up (:meth:`resume`): [altitude (m), yaw
        held (rad), waypoints reached, x0, y0, x1, y1, ...] (the frames in map, m: the first
        is where following started, the rest the waypoints), or None before the path is
        made."""
        if self.ptp is None or self.frames is None:
            return None
        return [round(float(self.altitude), 4), round(float(self.yaw_hold), 4),
                int(self.ptp.reached)] + [round(float(v), 4) for f in self.frames for v in f]

    def resume(self, progress):
        """Take a :meth:`progress` up, following on from its first unreached waypoint (done
        when none is left). False (nothing changed) when it is not one."""
        try:
            alt, yaw, reached = float(progress[0]), float(progress[1]), int(progress[2])
            frames = np.asarray(progress[3:], dtype=float).reshape(-1, 2)
        except (TypeError, ValueError, IndexError):
            return False
        if len(frames) < 2 or not np.isfinite(frames).all() or \
                not (math.isfinite(alt) and math.isfinite(yaw)) or \
                not 0 <= reached <= len(frames) - 1:
            return False
        self.frames, self.altitude, self.yaw_hold = frames, alt, yaw
        self.ptp = PointToPoint(frames[1:], self.ptp_params, on_reached=self.on_reached)
        self.ptp.index = reached
        self.on_waypoints(frames, alt)
        if reached:
            self.on_reached(reached, len(frames) - 1)
        self.resume_state = S.FOLLOWING
        self._set_state(S.DONE if self.ptp.done else S.FOLLOWING, 'resumed: %d of %d '
                        'waypoints reached' % (reached, len(frames) - 1))
        return True

    def _untrusted(self, why):
        if self.state == S.FOLLOWING:    # a capture or a hold at the end goes on
            self._set_state(S.HOLDING, why)

    def _follow(self, t, x, y):
        vxy = np.zeros(2)
        if self.state == S.CAPTURING and self.capture_done(t):
            self.start_following()
        if self.state == S.HOLDING:
            self._set_state(S.FOLLOWING, 'localization back')
        if self.state == S.FOLLOWING:
            vxy = self.ptp.step(t, (x, y))
            if self.ptp.done:
                self._set_state(S.DONE, 'all %d waypoints reached' % len(self.ptp.waypoints))
        if self.state in (S.CAPTURING, S.DONE):
            vxy = self.hold((x, y))
        return vxy


class LiveTracker(TrackerController):
    """Live mode: ``live`` (above the target, the loop of :class:`.live.LiveController`)
    or ``holding`` (no target yet, or lost), then ``searching`` (with ``search_altitude`` >
    0: after ``search_after`` s without the target it climbs to the search altitude and
    returns to its own once the target is back). Inputs beside the pose: ``target`` and
    ``no_target``."""

    mode = 'live'
    first_state = S.LIVE

    def reset(self):
        self.lost_t = None               # since when there has been no target (s)
        self.live = LiveController(self.p.section('live/'))
        super(LiveTracker, self).reset()

    def _pose_taken(self, t, x, y):
        self.live.pose(t, (x, y))

    def target(self, t, xy, now=None):
        """A target estimate ``xy`` (m, map) stamped ``t`` (s), arrived at ``now`` (s;
        None: at its stamp); one that cannot be true (not finite, far outside the
        geofence) is dropped: False."""
        if not self.envelope.plausible_target(xy):
            self.rejected['target'] = self.rejected.get('target', 0) + 1
            self.warn('target estimate (%s) dropped: outside the geofence or not finite'
                      % ', '.join('%.2f' % v for v in xy[:2]))
            return False
        self.live.target(t, xy, now)
        return True

    def no_target(self, now):
        """An image without the target came at ``now`` (s): the camera is alive, the target
        hidden."""
        self.live.no_target(now)

    def _untrusted(self, why):
        self._set_state(S.HOLDING, why)

    def _follow(self, t, x, y):
        v = self.live.step(t, (x, y))
        if v is not None:
            self._set_state(S.LIVE, 'following the target')
            self.alt_target, self.lost_t = None, None
            return v
        if self.state not in (S.HOLDING, S.SEARCHING):
            # the hold's rate limit starts from the velocity the loop asked for, not from
            # its command (which has the lag fed forward)
            if self.live.v_ref is not None:
                self.v_prev = self.live.v_ref.copy()
            self.live.reset()
            self.lost_t = t
        if self.lost_t is None:
            self.lost_t = t
        if self.p.search_altitude > 0 and t - self.lost_t >= self.p.search_after:
            self._set_state(S.SEARCHING, 'climbing to %.2f m' % self.p.search_altitude)
            self.alt_target = self.p.search_altitude
        else:
            self._set_state(S.HOLDING, 'target lost' if self.live.last else 'no target yet')
        return self.hold((x, y))

    def _brake_from(self):
        own = self.live.own_velocity
        return own if own is not None else self.v_prev

    def _brake_accel(self):
        return self.live.p.max_accel if self.live.p.max_accel > 0 else self.p.max_accel

    def _vehicle_lag(self):
        return self.live.p.vehicle_lag

    def live_outputs(self, t):
        live = self.live if self.state == S.LIVE else None
        aim = None if live is None or live.setpoint is None else live.setpoint.copy()
        ref = None if live is None or live.v_ref is None else live.v_ref.copy()
        f = self.live.filter
        filt = None if f.t is None else (f.predict(t)[0], f.covariance(t))
        return aim, ref, self._altitude_shown(), filt


def make_controller(params=None, **kw):
    """The controller of the ``mode`` in ``params`` (dict or Params) or the keywords: a
    :class:`PaperTracker` or a :class:`LiveTracker`. Keywords as TrackerController's."""
    callbacks = {k: kw.pop(k) for k in ('on_state', 'on_waypoints', 'on_reached', 'warn')
                 if k in kw}
    p = configure(SCHEMA, params, kw)
    cls = LiveTracker if p.mode == 'live' else PaperTracker
    return cls(p, **callbacks)
