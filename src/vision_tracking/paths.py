"""Target paths: closed or open 2D curves walked at constant speed.

Every path is a dense polyline re-parameterized by arc length, so ``at(s)`` gives the
point and unit tangent at distance ``s`` (m) along it. Coordinates are in the world/map
frame (m).
"""
import math

import numpy as np
import yaml

from vision_tracking.config import ConfigError, existing_file, non_negative, positive, vector

SHAPES = ('rectangle', 'circle', 'figure8', 'waypoints')


class Path2D(object):
    """A polyline ``points`` (N, 2) walked by arc length; ``closed`` joins its ends."""

    def __init__(self, points, closed=True, name='path'):
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2:
            raise ConfigError('%s needs at least 2 points (x, y)' % name)
        if closed and np.linalg.norm(pts[0] - pts[-1]) > 1e-9:
            pts = np.vstack([pts, pts[:1]])
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        keep = np.concatenate([[True], seg > 1e-12])
        pts = pts[keep]
        seg = seg[seg > 1e-12]
        self.points = pts
        self.closed = closed
        self.name = name
        self.s = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(self.s[-1])

    def at(self, s):
        """(point (2,), unit tangent (2,)) at arc length ``s``, clamped to [0, length]."""
        s = min(max(s, 0.0), self.length)
        i = int(np.searchsorted(self.s, s, side='right')) - 1
        i = min(max(i, 0), len(self.points) - 2)
        a, b = self.points[i], self.points[i + 1]
        L = self.s[i + 1] - self.s[i]
        f = (s - self.s[i]) / L
        return a + f * (b - a), (b - a) / L

    @property
    def start(self):
        return self.points[0].copy()


def rectangle(center, size):
    """Counter-clockwise rectangle from its (min x, min y) corner (the paper's path)."""
    cx, cy = center
    w, h = size
    x0, x1, y0, y1 = cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2
    return Path2D([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], closed=True, name='rectangle')


def circle(center, radius, n=720):
    """Counter-clockwise circle starting at its lowest point (min y)."""
    a = -math.pi / 2 + np.arange(n) * 2 * math.pi / n
    return Path2D(np.stack([center[0] + radius * np.cos(a),
                            center[1] + radius * np.sin(a)], 1), True, 'circle')


def figure8(center, size, n=1440):
    """A figure eight (lemniscate of Gerono) of extents ``size`` (w, h), from its centre."""
    t = np.arange(n) * 2 * math.pi / n
    return Path2D(np.stack([center[0] + size[0] / 2 * np.sin(t),
                            center[1] + size[1] / 2 * np.sin(2 * t)], 1), True, 'figure8')


def load_waypoints(path):
    """(points (N, 2), closed) from a YAML file ``{waypoints: [[x, y], ...], closed: bool}``."""
    existing_file('~waypoints_file', path)
    with open(path) as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or 'waypoints' not in data:
        raise ConfigError('~waypoints_file %s must hold a mapping with a waypoints list'
                          % path)
    pts = [vector('~waypoints_file: waypoints[%d]' % i, p, 2)
           for i, p in enumerate(data['waypoints'])]
    return pts, bool(data.get('closed', False))


def make_path(shape, center=(-2.4, -0.2), size=(2.0, 1.6), radius=0.8,
              waypoints_file=None):
    """The named path; a bad shape or size raises ConfigError naming the param."""
    center = vector('~center', center, 2)
    if shape == 'rectangle':
        return rectangle(center, [positive('~size', s) for s in vector('~size', size, 2)])
    if shape == 'circle':
        return circle(center, positive('~radius', radius))
    if shape == 'figure8':
        return figure8(center, [positive('~size', s) for s in vector('~size', size, 2)])
    if shape == 'waypoints':
        pts, closed = load_waypoints(waypoints_file)
        return Path2D(pts, closed, 'waypoints')
    raise ConfigError('~path must be one of %s or teleop, got %r' % (', '.join(SHAPES), shape))


class PathFollower(object):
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

    def __init__(self, path, speed, altitude, repeats=1, kp=1.5, kp_z=1.5, max_speed=None,
                 start_tolerance=0.1, accel=0.5, corner_angle=0.5, min_speed=0.03, lag=0.0):
        self.path = path
        self.speed = positive('~speed', speed)
        self.altitude = float(altitude)
        self.repeats = int(positive('~repeats', repeats))
        self.kp, self.kp_z = float(kp), float(kp_z)
        self.max_speed = max_speed or 3.0 * self.speed + 0.5
        self.tol = start_tolerance
        self.accel = positive('~accel', accel)
        self.min_speed = min_speed
        self.lag = non_negative('~vehicle_lag', lag)
        self.phase = 'transit'
        self.s = 0.0               # arc length travelled by the reference (all laps)
        self.t_prev = None
        self.corners = self._corners(corner_angle)

    def _corners(self, angle):
        """(arc lengths, speed caps) over all laps: sharp vertices (turns above ``angle``)
        and the ends at min_speed, the vertices of a curve at sqrt(accel * radius)."""
        pts, sv = self.path.points, self.path.s
        d = np.diff(pts, axis=0)
        h = np.arctan2(d[:, 1], d[:, 0])
        seg = np.diff(sv)
        turn = np.abs(np.arctan2(np.sin(np.diff(h)), np.cos(np.diff(h))))
        at, cap = list(sv[1:-1]), []
        for k, th in enumerate(turn):
            if th > angle:
                cap.append(self.min_speed)
            else:       # curvature = turn / arc length around the vertex
                kappa = th / max(0.5 * (seg[k] + seg[k + 1]), 1e-9)
                cap.append(math.sqrt(self.accel / kappa) if kappa > 0 else float('inf'))
        if self.path.closed and len(d) > 1:
            t0 = abs(math.atan2(math.sin(h[0] - h[-1]), math.cos(h[0] - h[-1])))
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

    def command(self, t, pos):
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
