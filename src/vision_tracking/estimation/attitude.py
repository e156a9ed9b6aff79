"""Roll and pitch at a given time, from a short history of IMU orientations.

A scan (or image) is taken at its stamp, not when its message is handled: the IMU
messages that arrived meanwhile are newer. Levelling a scan with the attitude at its
own stamp, interpolated between the IMU samples around it, keeps a tilting vehicle's
scans (and the tf built from them) consistent.

Times in s; angles in rad (REP-103 roll about x, pitch about y of the base frame).
"""
import bisect
import collections
import math

from vision_tracking.geometry import matrix_to_rpy, quat_to_matrix


def roll_pitch_of_quat(quat):
    """(roll, pitch) rad of an IMU orientation ``quat`` (x, y, z, w); None when it is not
    finite or its norm is more than 0.1 from 1 (not a unit quaternion: never kept)."""
    if not all(math.isfinite(v) for v in quat) or \
            abs(math.sqrt(sum(v * v for v in quat)) - 1.0) > 0.1:
        return None
    roll, pitch, _ = matrix_to_rpy(quat_to_matrix(quat))
    return roll, pitch


class AttitudeHistory(object):
    """The last ``horizon`` s of (t, roll, pitch, var) samples; ``at(t)`` interpolates."""

    def __init__(self, horizon=1.0):
        self.horizon = float(horizon)
        self.t = collections.deque()
        self.rp = collections.deque()

    def __len__(self):
        return len(self.t)

    def covers(self, t):
        """True when a sample at or after ``t`` (s) is in: ``at(t)`` then interpolates."""
        return bool(self.t) and self.t[-1] >= t

    def clear(self):
        self.t.clear()
        self.rp.clear()

    def add(self, t, roll, pitch, var):
        """A sample at ``t`` (s). Time going back (a bag looped) starts a new history."""
        if self.t and t < self.t[-1]:
            self.clear()
        self.t.append(float(t))
        self.rp.append((float(roll), float(pitch), float(var)))
        while self.t and self.t[0] < t - self.horizon:
            self.t.popleft()
            self.rp.popleft()

    def age(self, t):
        """s from ``t`` to the nearest sample (how far ``at(t)`` reaches); inf while there
        is no sample."""
        if not self.t:
            return math.inf
        i = bisect.bisect_left(self.t, t)
        near = [abs(self.t[k] - t) for k in (i - 1, i) if 0 <= k < len(self.t)]
        return min(near)

    def at(self, t):
        """(roll, pitch, var) at ``t`` (s): linear between the samples around it, the
        nearest one outside them; None while there is no sample."""
        if not self.t:
            return None
        ts = self.t
        if t <= ts[0]:
            return self.rp[0]
        if t >= ts[-1]:
            return self.rp[-1]
        i = bisect.bisect_right(ts, t)
        t0, t1 = ts[i - 1], ts[i]
        a, b = self.rp[i - 1], self.rp[i]
        f = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
        return tuple(x + f * (y - x) for x, y in zip(a, b))
