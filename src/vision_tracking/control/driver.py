"""What drives the target: along a path at constant speed, or by keyboard; the
``target_driver`` node's logic.

World frame (m, m/s), times in s; the command is in the target's yaw-aligned body frame.
"""
import math

import numpy as np

from vision_tracking import constants
from vision_tracking import params as P
from vision_tracking.config import non_negative, positive
from vision_tracking.control.lookalike import SCHEMA as CROSSING
from vision_tracking.control.lookalike import Crossing
from vision_tracking.control.paths import SHAPES, make_path
from vision_tracking.control.teleop import Teleop
from vision_tracking.control.tracker import Command, world_to_body
from vision_tracking.geometry import wrap_angle
from vision_tracking.params import configure

SCHEMA = P.Schema('target_driver', [
    P.choice('path', 'rectangle', SHAPES + ('teleop', 'crossing'), 'the path (teleop: keys in '
             "the node's terminal; crossing: a look-alike crossing the target's path, "
             'control.lookalike)'),
    P.vector('center', constants.TARGET_PATH_CENTER, 2,
             'centre of the rectangle, circle and figure eight', 'm'),
    P.vector('size', (2.0, 1.6), 2, 'rectangle and figure-eight extents (x, y)', 'm'),
    P.pos('radius', 0.8, 'circle radius', 'm'),
    P.pos('random/length', 40.0, 'path = random: its length (an open path, walked once)', 'm'),
    P.pos('random/min_radius', 0.4, 'path = random: its sharpest turn (the curvature '
          "limit; the driver's ~accel caps the speed there)", 'm'),
    P.integer('random/seed', 0, unit='-', doc='path = random: the seed of its shape'),
    P.text('waypoints_file', '', 'path = waypoints: a YAML file {waypoints: [[x, y], ...], '
           'closed: bool}'),
    P.pos('speed', 0.3, 'constant speed along the path', 'm/s'),
    P.num('altitude', constants.TARGET_HEIGHT, 'flight height', 'm', lo=0.0, above=True),
    P.integer('repeats', 1, lo=1, unit='-', doc='laps of a closed path'),
    P.nonneg('start_delay', 2.0, 'sim time to wait before moving (the tracker settles)', 's'),
    P.pos('kp', 3.0, 'position gain around the moving reference', '1/s'),
    P.pos('accel', 0.5, 'how hard the reference brakes into corners and tight curves',
          'm/s²'),
    P.nonneg('vehicle_lag', 0.0, "the vehicle's velocity time constant: the reference's "
             'velocity is commanded that far ahead (1/3 s for hector\'s kp 3)', 's'),
    P.pos('rate', 50.0, 'command rate', 'Hz'),
] + CROSSING.prefixed(''))


def target_path(params=None, **overrides):
    """The target's path (a Path2D) from :data:`SCHEMA`'s params (``path``, ``center``,
    ``size``, ``radius``, ``waypoints_file``; the defaults but ``params`` and ``overrides``)."""
    p = configure(SCHEMA, params, overrides)
    return make_path(p.path, p.center, p.size, p.radius, p.waypoints_file,
                     (p['random/length'], p['random/min_radius'], p['random/seed']))


class PathDriver(object):
    """Velocity commands that walk a path at constant ``speed`` (m/s).

    A reference point moves along the path at ``speed``, slowing down with deceleration
    ``accel`` (m/s^2) into sharp vertices (turns above ``corner_angle`` rad) and speeding
    up out of them, as a driver at the keyboard stops at a corner; on a curve it keeps the
    lateral acceleration below ``accel`` too (v <= sqrt(accel * radius)); the command is the
    reference's velocity (taken ``lag`` s ahead: the vehicle's velocity time constant)
    plus ``kp`` (1/s) times the position error, limited to
    ``max_speed``; the altitude is held at ``altitude`` (m) with ``kp_z``. Phases:
    'transit' (to the path's start), 'running' (``repeats`` laps), 'done' (hold the end).
    """

    def __init__(self, path, speed, altitude, repeats=None, kp=None, kp_z=1.5, max_speed=None,
                 start_tolerance=0.1, accel=None, corner_angle=0.5, min_speed=0.03, lag=None):
        # repeats, kp, accel and lag None: :data:`SCHEMA`'s defaults (the target driver's)
        d = SCHEMA.defaults()
        self.path = path
        self.speed = positive('~speed', speed)
        self.altitude = float(altitude)
        self.repeats = int(positive('~repeats', d['repeats'] if repeats is None else repeats))
        self.kp, self.kp_z = float(d['kp'] if kp is None else kp), float(kp_z)
        self.max_speed = max_speed or 3.0 * self.speed + 0.5
        self.tol = start_tolerance
        self.accel = positive('~accel', d['accel'] if accel is None else accel)
        self.min_speed = min_speed
        self.lag = non_negative('~vehicle_lag', d['vehicle_lag'] if lag is None else lag)
        self.corners = self._corners(corner_angle)
        self.reset()

    def reset(self):
        """Back to the start: transit to the path's start, then the laps."""
        self.phase = 'transit'
        self.s = 0.0               # arc length travelled by the reference (all laps)
        self.t_prev = None

    def _corners(self, angle):
        """(arc lengths, speed caps) over all laps: sharp vertices (turns above ``angle``)
        and the ends at min_speed, the vertices of a curve at sqrt(accel * radius)."""
        pts, sv = self.path.points, self.path.s
        d = np.diff(pts, axis=0)
        h = np.arctan2(d[:, 1], d[:, 0])
        seg = np.diff(sv)
        turn = np.abs(wrap_angle(np.diff(h)))
        at, cap = list(sv[1:-1]), []
        for k, th in enumerate(turn):
            if th > angle:
                cap.append(self.min_speed)
            else:       # curvature = turn / arc length around the vertex
                kappa = th / max(0.5 * (seg[k] + seg[k + 1]), 1e-9)
                cap.append(math.sqrt(self.accel / kappa) if kappa > 0 else float('inf'))
        if self.path.closed and len(d) > 1:
            t0 = abs(wrap_angle(h[0] - h[-1]))
            at.append(0.0)
            kappa = t0 / max(0.5 * (seg[0] + seg[-1]), 1e-9)
            cap.append(self.min_speed if t0 > angle else
                       (math.sqrt(self.accel / kappa) if kappa > 0 else float('inf')))
        at, cap = np.array(at), np.array(cap)
        keep = cap < self.speed
        at, cap = at[keep], cap[keep]
        laps = self.repeats if self.path.closed else 1
        s_all = [np.array([0.0, self.total_length])]
        v_all = [np.array([self.min_speed, self.min_speed])]
        for k in range(laps):
            s_all.append(at + k * self.path.length)
            v_all.append(cap)
        return np.concatenate(s_all), np.concatenate(v_all)

    @property
    def total_length(self):
        return self.path.length * (self.repeats if self.path.closed else 1)

    def ref_speed(self, s):
        """Reference speed (m/s) at arc length ``s``: no faster than it can brake
        (``accel``) to any cap ahead, nor than it can have sped up from any cap behind."""
        at, cap = self.corners
        v2 = cap ** 2 + 2 * self.accel * np.abs(at - s)
        return min(self.speed, math.sqrt(float(v2.min())))

    def reference(self, s):
        """(point, tangent) of the reference at arc length ``s`` (all laps)."""
        s = min(s, self.total_length)
        if self.path.closed:
            s = s % self.path.length if s < self.total_length else self.path.length
        return self.path.at(s)

    def step(self, t, pos):
        """World-frame velocity (vx, vy, vz) m/s at time ``t`` (s) for position ``pos`` (3,)."""
        pos = np.asarray(pos, dtype=float)
        vz = self.kp_z * (self.altitude - pos[2])
        if self.phase == 'transit':
            e = self.path.start - pos[:2]
            d = np.linalg.norm(e)
            if d < self.tol and abs(self.altitude - pos[2]) < self.tol:
                self.phase, self.t_prev = 'running', t
            else:
                v = e / max(d, 1e-9) * min(self.speed, self.kp * d)
                return np.array([v[0], v[1], vz])
        dt = max(0.0, t - self.t_prev)
        self.t_prev = t
        v_ref = 0.0
        if self.phase == 'running':
            v_ref = self.ref_speed(self.s)
            self.s = min(self.s + v_ref * dt, self.total_length)
            if self.s >= self.total_length - 1e-9:
                self.phase, v_ref = 'done', 0.0
        p_ref, _ = self.reference(self.s)
        # the velocity the reference will have ``lag`` s on: the vehicle's velocity loop
        # lags its command by about that much, so that it moves as the reference does now
        v_ff, s_ahead = v_ref, self.s
        if self.phase == 'running' and self.lag > 0:
            s_ahead = min(self.s + v_ref * self.lag, self.total_length)
            v_ff = self.ref_speed(s_ahead) if s_ahead < self.total_length else 0.0
        _, tangent = self.reference(s_ahead)
        v = tangent * v_ff + self.kp * (p_ref - pos[:2])
        n = np.linalg.norm(v)
        if n > self.max_speed:
            v *= self.max_speed / n
        return np.array([v[0], v[1], vz])


class TargetDriver(object):
    """The target driver: a :class:`PathDriver` (or :class:`Teleop`) after ``start_delay``,
    the yaw held at 0. Params: :data:`SCHEMA`.

    ``step(t, pos, yaw, target)`` -> Command (body frame) or None while it waits;
    ``state``: waiting | transit | running | done; ``key(ch, t)`` for teleop. Path
    ``crossing`` (a look-alike, :class:`~vision_tracking.control.lookalike.Crossing`) needs
    ``target``: (position (3,), velocity (3,)) of the vehicle it crosses, None: it waits;
    it too waits ``start_delay`` (it sets off when the target does, not while the tracker
    is finding the target); its vehicle's lag is ``vehicle_lag``.
    """

    def __init__(self, params=None, **overrides):
        self.p = p = configure(SCHEMA, params, overrides)
        self.teleop = Teleop(p.speed) if p.path == 'teleop' else None
        self.crossing = p.path == 'crossing'
        self.path = None if self.teleop or self.crossing else target_path(p)
        self.reset()

    def reset(self):
        p = self.p
        self.state = 'waiting'
        if self.crossing:
            self.driver = Crossing(p['crossing/distance'], p['crossing/span'],
                                   p['crossing/speed'], p['crossing/seed'], kp=p.kp,
                                   lag=p.vehicle_lag,
                                   keep_out_gain=p['crossing/keep_out_gain'])
        elif self.teleop is None:
            self.driver = PathDriver(self.path, p.speed, p.altitude, p.repeats, kp=p.kp,
                                     accel=p.accel, lag=p.vehicle_lag)

    def key(self, ch, t):
        return self.teleop.key(ch, t) if self.teleop else False

    def step(self, t, pos, yaw, target=None):
        """Command for the target at ``pos`` (3,) m with ``yaw`` (rad) at ``t`` (s)."""
        if self.teleop:
            v = self.teleop.step(t)
            self.state = 'running'
        elif self.crossing:
            if target is None or t < self.p.start_delay:
                return None           # it sets off when the target does
            v = self.driver.step(t, pos, *target)
            self.state = 'running'
        else:
            if t < self.p.start_delay:
                return None
            v = self.driver.step(t, pos)
            self.state = self.driver.phase
        bx, by = world_to_body(v[0], v[1], yaw)
        return Command(bx, by, v[2], -wrap_angle(yaw))
