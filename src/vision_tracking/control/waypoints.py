"""The paper's trajectory following (Section 5): point to point over N desired frames.

Per axis a PID on e = dp - cp (desired minus current position); on to the next desired
point when |e| < the tolerant radius; constant altitude (held by the tracker).
Beyond the paper: saturation and anti-windup. Positions in map (m), velocities m/s.
"""
import numpy as np

from vision_tracking import params as P
from vision_tracking.params import configure
from vision_tracking.control import pid
from vision_tracking.control.pid import PID, limit_norm

SCHEMA = P.Schema('point_to_point', pid.gains(0.5, 0.002, 0.0005, 1.0, 'the horizontal '
                                              "command (the paper's gains)") + [
    P.pos('tolerant_radius', 0.1, 'move on to the next point when |e| is below this', 'm'),
])


class PointToPoint(object):
    """The paper's following law over ``waypoints`` (N, 2) in map, per-axis PIDs.

    ``step(t, pos_xy)`` -> (vx, vy) world m/s; ``index`` the current waypoint (0-based),
    ``done`` once the last one is reached; ``on_reached(i, n)`` is called per waypoint.
    Params: :data:`SCHEMA` (a dict, a Params, or keywords).
    """

    def __init__(self, waypoints, params=None, on_reached=None, **overrides):
        self.p = configure(SCHEMA, params, overrides)
        self.waypoints = np.asarray(waypoints, dtype=float).reshape(-1, 2)
        p = self.p
        self.pid = [PID(p.kp, p.ki, p.kd, p.max_speed), PID(p.kp, p.ki, p.kd, p.max_speed)]
        self.on_reached = on_reached or (lambda i, n: None)
        self.reset()

    def reset(self):
        """Back to the first waypoint."""
        self.index = 0
        self.t = None
        for c in self.pid:
            c.reset()

    @property
    def done(self):
        return self.index >= len(self.waypoints)

    @property
    def reached(self):
        return min(self.index, len(self.waypoints))

    def step(self, t, pos):
        """Velocity (2,) m/s at time ``t`` (s) for the tracker at ``pos`` (xy, m)."""
        dt = 0.0 if self.t is None else max(0.0, t - self.t)
        self.t = t
        if self.done:
            return np.zeros(2)
        pos = np.asarray(pos, dtype=float)[:2]
        e = self.waypoints[self.index] - pos
        while np.linalg.norm(e) < self.p.tolerant_radius:
            self.index += 1
            self.on_reached(self.index, len(self.waypoints))
            for c in self.pid:
                c.reset()
            if self.done:
                return np.zeros(2)
            e = self.waypoints[self.index] - pos
        v = np.array([self.pid[0].update(e[0], dt), self.pid[1].update(e[1], dt)])
        return limit_norm(v, self.p.max_speed)


def pick_frames(points, n):
    """``n`` of ``points`` (M, k) evenly spaced, first and last included (the paper's N
    frames over the target's lap)."""
    points = np.asarray(points, dtype=float)
    if len(points) <= n:
        return points
    idx = np.round(np.linspace(0, len(points) - 1, n)).astype(int)
    return points[idx]


def rebase(frames, start_xy):
    """The desired trajectory from ``frames`` (N, 2): the displacements counted from the
    first frame, added to the tracker's position ``start_xy`` (the paper's Eq. (1) sense:
    the target may have flown to its path's start before the first frame)."""
    frames = np.asarray(frames, dtype=float)
    return frames - frames[0] + np.asarray(start_xy, dtype=float)[:2]
