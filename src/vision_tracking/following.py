"""Trajectory following: the paper's point-to-point PID velocity control, and a live mode.

Paper (Section 5): per axis a PID on e = dp - cp (desired minus current position),
vel = kp e + ki int(e) + kd de/dt; the tracker moves on to the next desired point when
|e| < the tolerant radius; constant altitude. Beyond the paper: saturation and
anti-windup (the integral stops growing while the output saturates, and is clamped).

Live: the setpoint is the target's filtered position, with its velocity as a
feed-forward, so the tracker stays above the moving target; the vehicle's velocity-loop
lag is fed forward too.

All positions in the map frame (m), velocities in m/s, world-frame axes.
"""
import math

import numpy as np

from vision_tracking.config import in_range, non_negative, positive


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


class TargetFilter(object):
    """Constant-velocity Kalman filter of the target's xy (map, m) from its estimates.

    State (x, y, vx, vy); white acceleration of spectral density ``accel_psd``
    (m^2/s^3) drives the velocity; each estimate has a sigma of ``noise`` (m) per axis.
    An estimate farther than ``gate`` (m) from the prediction (a wrong blob, or the
    target found again elsewhere) restarts the filter there, with zero velocity.
    ``update(t, xy)`` feeds an estimate stamped ``t`` (s); ``predict(t)`` -> (xy (2,),
    v (2,)) at ``t``, without changing the state.
    """

    def __init__(self, noise=0.01, accel_psd=1.0, gate=0.5):
        self.r = positive('~target_noise', noise) ** 2
        self.q = positive('~target_accel_psd', accel_psd)
        self.gate = positive('~target_gate', gate)
        self.t = None
        self.x = np.zeros(4)
        self.P = np.eye(4)

    def _start(self, t, xy):
        self.t = t
        self.x = np.array([xy[0], xy[1], 0.0, 0.0])
        self.P = np.diag([self.r, self.r, 0.25, 0.25])   # velocity: +-0.5 m/s

    def _propagate(self, dt):
        F = np.eye(4)
        F[0, 2] = F[1, 3] = dt
        q = self.q
        Q1 = q * np.array([[dt ** 3 / 3, dt ** 2 / 2], [dt ** 2 / 2, dt]])
        Q = np.zeros((4, 4))
        Q[np.ix_([0, 2], [0, 2])] = Q1
        Q[np.ix_([1, 3], [1, 3])] = Q1
        return F @ self.x, F @ self.P @ F.T + Q

    def update(self, t, xy):
        xy = np.asarray(xy, dtype=float)[:2]
        if self.t is None or t < self.t - 1.0:
            self._start(t, xy)
            return
        x, P = self._propagate(max(0.0, t - self.t))
        if np.linalg.norm(xy - x[:2]) > self.gate:
            self._start(t, xy)
            return
        S = P[:2, :2] + self.r * np.eye(2)
        K = P[:, :2] @ np.linalg.inv(S)
        self.x = x + K @ (xy - x[:2])
        self.P = P - K @ P[:2, :]                      # (I - K H) P, H = [I 0]
        self.t = max(t, self.t)

    @property
    def velocity(self):
        return self.x[2:].copy()

    def predict(self, t):
        dt = max(0.0, t - self.t) if self.t is not None else 0.0
        return self.x[:2] + self.x[2:] * dt, self.x[2:].copy()


class LiveFollower(object):
    """Stay above the target: a reference velocity from the target's motion and the
    position error, and a command that makes up for the vehicle's velocity-loop lag.

    The target's position and velocity v_t come from a :class:`TargetFilter` of its
    estimates (``target_noise`` m, ``target_accel_psd`` m^2/s^3, ``target_gate`` m).
    Reference: v_ref = ff v_t + PID(e), e = the filter's prediction at t (plus ``lead`` s
    along v_t) - tracker (m, map); the PID part limited to sqrt(2 ``approach_accel`` |e|)
    so that the tracker brakes in time and does not overshoot a target it approaches
    (0: no limit); |v_ref| <= ``max_speed``, and v_ref changes by at most ``max_accel``
    (m/s^2, 0: off) per s, which bounds the tilt.
    Command: u = v_ref + ``lag`` dv_ref/dt (``lag``: the vehicle's velocity time constant,
    hector's 1/kp_vel), optionally + ``velocity_gain`` (v_ref - v) with v the tracker's
    velocity from its poses (``pose(t, xy)``, smoothed by ``pose_filter``);
    |u| <= 2 ``max_speed``.
    ``target(t, xy)`` feeds an estimate; ``update(pos, t, dt)`` -> (vx, vy) or None when
    the target is lost (no estimate for ``timeout`` s).
    """

    def __init__(self, kp=1.2, ki=0.0, kd=0.05, max_speed=1.5, feedforward=1.0,
                 target_noise=0.01, target_accel_psd=1.0, target_gate=0.5, timeout=0.5,
                 lead=0.0, velocity_gain=0.0, pose_filter=0.3, approach_accel=0.0,
                 max_accel=0.0, lag=0.0):
        self.pid = [PID(kp, ki, kd, max_speed), PID(kp, ki, kd, max_speed)]
        self.max_speed = positive('~max_speed', max_speed)
        self.ff = non_negative('~feedforward', feedforward)
        self.filter = TargetFilter(target_noise, target_accel_psd, target_gate)
        self.timeout = positive('~target_timeout', timeout)
        self.lead = non_negative('~lead', lead)
        self.kv = non_negative('~velocity_gain', velocity_gain)
        self.beta = in_range('~pose_filter', pose_filter, 0.0, 1.0)
        self.approach_accel = non_negative('~approach_accel', approach_accel)
        self.max_accel = non_negative('~max_accel', max_accel)
        self.v_ref = None         # the last reference velocity (m/s, map)
        self.lag = non_negative('~vehicle_lag', lag)
        self.last = None          # (t, xy) of the latest target estimate
        self.last_pose = None     # (t, xy) of the latest tracker pose
        self.own_velocity = None  # filtered tracker velocity (m/s, map)

    def target(self, t, xy):
        xy = np.asarray(xy, dtype=float)[:2]
        self.filter.update(t, xy)
        self.last = (t, xy)

    @property
    def velocity(self):
        """The target's filtered velocity (m/s, map)."""
        return self.filter.velocity

    def pose(self, t, xy):
        """The tracker's pose (map xy, m) at ``t`` (s): its velocity for the inner loop."""
        xy = np.asarray(xy, dtype=float)[:2]
        if self.last_pose is not None and t > self.last_pose[0]:
            v = (xy - self.last_pose[1]) / (t - self.last_pose[0])
            if np.linalg.norm(v) < 10.0:
                self.own_velocity = v if self.own_velocity is None else \
                    (1 - self.beta) * self.own_velocity + self.beta * v
        elif self.last_pose is not None and t < self.last_pose[0]:
            self.own_velocity = None                   # time went back (a bag looped)
        self.last_pose = (t, xy)

    def lost(self, t):
        return self.last is None or t - self.last[0] > self.timeout

    def reset(self):
        for p in self.pid:
            p.reset()
        self.v_ref = None

    def update(self, pos, t, dt):
        if self.lost(t):
            return None
        # where the target is now (the filter's state moved on to t), and ``lead`` s ahead
        xy, vt = self.filter.predict(t)
        goal = xy + vt * self.lead
        e = goal - np.asarray(pos, dtype=float)[:2]
        c = np.array([self.pid[0].update(e[0], dt), self.pid[1].update(e[1], dt)])
        if self.approach_accel > 0:
            cap = math.sqrt(2.0 * self.approach_accel * float(np.linalg.norm(e)))
            n = np.linalg.norm(c)
            if n > cap:
                c *= cap / n
        v = c + self.ff * vt
        n = np.linalg.norm(v)
        if n > self.max_speed:
            v *= self.max_speed / n
        if self.max_accel > 0 and dt > 0:
            # the reference changes at max_accel at most: a gentle tilt (the command
            # itself is not rate limited: that would fight the lag compensation)
            v0 = self.v_ref if self.v_ref is not None else self.own_velocity
            if v0 is not None:
                dv = v - v0
                n = np.linalg.norm(dv)
                if n > self.max_accel * dt:
                    v = v0 + dv * (self.max_accel * dt / n)
        a_ref = (v - self.v_ref) / dt if self.v_ref is not None and dt > 0 else np.zeros(2)
        self.v_ref = v.copy()
        if self.lag > 0:
            v = v + self.lag * a_ref
        if self.kv > 0 and self.own_velocity is not None:
            v = v + self.kv * (self.v_ref - self.own_velocity)
        n = np.linalg.norm(v)
        if n > 2.0 * self.max_speed:
            v *= 2.0 * self.max_speed / n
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
