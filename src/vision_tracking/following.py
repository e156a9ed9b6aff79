"""Trajectory following: the paper's point-to-point PID velocity control, and a live mode.

Paper (Section 5): per axis a PID on e = dp - cp (desired minus current position),
vel = kp e + ki int(e) + kd de/dt; the tracker moves on to the next desired point when
|e| < the tolerant radius; constant altitude. Beyond the paper: saturation and
anti-windup (the integral stops growing while the output saturates, and is clamped).

Live: the setpoint is the latest target estimate, with the target's velocity as a
feed-forward, so the tracker stays above the moving target.

All positions in the map frame (m), velocities in m/s, world-frame axes.
"""
import math

import numpy as np

from vision_tracking.config import ConfigError, non_negative, positive


class PID(object):
    """One axis: vel = kp e + ki int(e) dt + kd de/dt, |vel| <= ``limit``.

    Anti-windup: while the output is saturated in the direction of the error the
    integral is frozen, and |ki * integral| never exceeds ``limit``.
    """

    def __init__(self, kp, ki, kd, limit):
        self.kp = non_negative('~kp', kp)
        self.ki = non_negative('~ki', ki)
        self.kd = non_negative('~kd', kd)
        self.limit = positive('~max_speed', limit)
        self.reset()

    def reset(self):
        self.integral = 0.0
        self.prev_e = None

    def update(self, e, dt):
        """Output (m/s) for error ``e`` (m) after ``dt`` (s)."""
        d = 0.0 if self.prev_e is None or dt <= 0 else (e - self.prev_e) / dt
        self.prev_e = e
        trial = self.integral + e * dt if dt > 0 else self.integral
        u = self.kp * e + self.ki * trial + self.kd * d
        saturated = abs(u) > self.limit and (u > 0) == (e > 0)
        if not saturated:
            self.integral = trial
        if self.ki > 0:
            cap = self.limit / self.ki
            self.integral = max(-cap, min(cap, self.integral))
        u = self.kp * e + self.ki * self.integral + self.kd * d
        return max(-self.limit, min(self.limit, u))


class PointToPoint(object):
    """The paper's following law over ``waypoints`` (N, 2) in map, per-axis PIDs.

    ``update(pos_xy, dt)`` -> (vx, vy) world; ``index`` the current waypoint (0-based),
    ``done`` once the last one is reached. ``on_reached(i, n)`` is called per waypoint.
    """

    def __init__(self, waypoints, kp=0.5, ki=0.002, kd=0.0005, tolerant_radius=0.1,
                 max_speed=1.0, on_reached=None):
        self.waypoints = np.asarray(waypoints, dtype=float).reshape(-1, 2)
        self.radius = positive('~tolerant_radius', tolerant_radius)
        self.pid = [PID(kp, ki, kd, max_speed), PID(kp, ki, kd, max_speed)]
        self.max_speed = positive('~max_speed', max_speed)
        self.index = 0
        self.on_reached = on_reached or (lambda i, n: None)

    @property
    def done(self):
        return self.index >= len(self.waypoints)

    @property
    def reached(self):
        return min(self.index, len(self.waypoints))

    def update(self, pos, dt):
        if self.done:
            return np.zeros(2)
        e = self.waypoints[self.index] - np.asarray(pos, dtype=float)[:2]
        while np.linalg.norm(e) < self.radius:
            self.index += 1
            self.on_reached(self.index, len(self.waypoints))
            for p in self.pid:
                p.reset()
            if self.done:
                return np.zeros(2)
            e = self.waypoints[self.index] - np.asarray(pos, dtype=float)[:2]
        v = np.array([self.pid[0].update(e[0], dt), self.pid[1].update(e[1], dt)])
        n = np.linalg.norm(v)
        if n > self.max_speed:
            v *= self.max_speed / n
        return v


class LiveFollower(object):
    """Stay above the target: PID on (target - tracker) plus the target's velocity.

    ``lead`` (s) aims that far ahead of the target along its velocity.
    ``target(t, xy)`` feeds an estimate; ``update(pos, t, dt)`` -> (vx, vy) or None when
    the target is lost (no estimate for ``timeout`` s).
    """

    def __init__(self, kp=1.2, ki=0.0, kd=0.05, max_speed=1.5, feedforward=1.0,
                 velocity_filter=0.3, timeout=0.5, lead=0.0):
        self.pid = [PID(kp, ki, kd, max_speed), PID(kp, ki, kd, max_speed)]
        self.max_speed = positive('~max_speed', max_speed)
        self.ff = non_negative('~feedforward', feedforward)
        self.alpha = non_negative('~velocity_filter', velocity_filter)
        if self.alpha > 1:
            raise ConfigError('~velocity_filter must be in [0, 1], got %r' % velocity_filter)
        self.timeout = positive('~target_timeout', timeout)
        self.lead = non_negative('~lead', lead)
        self.last = None          # (t, xy)
        self.velocity = np.zeros(2)

    def target(self, t, xy):
        xy = np.asarray(xy, dtype=float)[:2]
        if self.last is not None and t > self.last[0]:
            v = (xy - self.last[1]) / (t - self.last[0])
            if np.linalg.norm(v) < 5.0:               # ignore jumps (a wrong blob)
                self.velocity = (1 - self.alpha) * self.velocity + self.alpha * v
        self.last = (t, xy)

    def lost(self, t):
        return self.last is None or t - self.last[0] > self.timeout

    def reset(self):
        for p in self.pid:
            p.reset()

    def update(self, pos, t, dt):
        if self.lost(t):
            return None
        # where the target is now (its last estimate moved on by its velocity), and
        # ``lead`` s ahead to make up for the detection's and the vehicle's lag
        goal = self.last[1] + self.velocity * (max(0.0, t - self.last[0]) + self.lead)
        e = goal - np.asarray(pos, dtype=float)[:2]
        v = np.array([self.pid[0].update(e[0], dt), self.pid[1].update(e[1], dt)])
        v += self.ff * self.velocity
        n = np.linalg.norm(v)
        if n > self.max_speed:
            v *= self.max_speed / n
        return v


def pick_frames(points, n):
    """``n`` of ``points`` (M, k) evenly spaced, first and last included (the paper's N
    frames over the target's lap)."""
    points = np.asarray(points, dtype=float)
    if len(points) <= n:
        return points
    idx = np.round(np.linspace(0, len(points) - 1, n)).astype(int)
    return points[idx]


def world_to_body(vx, vy, yaw):
    """World-frame (vx, vy) into the yaw-aligned frame of cmd_vel."""
    c, s = math.cos(yaw), math.sin(yaw)
    return c * vx + s * vy, -s * vx + c * vy
