"""The target's Kalman filter, from its position estimates: constant velocity, or constant
acceleration (which follows a turning target without the velocity lagging the turn).

State (x, y, vx, vy[, ax, ay]) in map (m, m/s, m/s²); times in s.
"""
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.params import configure

SCHEMA = P.Schema('target_filter', [
    P.pos('noise', 0.01, 'sigma of one target estimate, per axis', 'm'),
    P.choice('model', 'velocity', ('velocity', 'acceleration'), "the target's motion model: "
             'constant velocity (white acceleration, accel_psd) or constant acceleration '
             '(white jerk, jerk_psd: a turning target, and a prediction over a delay, without '
             'the velocity lagging the turn)'),
    P.pos('accel_psd', 1.0, "model velocity: spectral density of the target's white "
          'acceleration', 'm²/s³'),
    P.pos('jerk_psd', 1.0, "model acceleration: spectral density of the target's white jerk",
          'm²/s⁵'),
    P.pos('gate', 0.5, 'an estimate this far from the prediction restarts the filter', 'm'),
])


class TargetFilter(object):
    """Kalman filter of the target's xy (map, m) from its estimates: constant velocity
    (``model`` velocity: white acceleration of spectral density ``accel_psd`` m^2/s^3) or
    constant acceleration (``acceleration``: white jerk, ``jerk_psd`` m^2/s^5); each
    estimate has a sigma of ``noise`` (m) per axis. An estimate farther than ``gate`` (m)
    from the prediction (a wrong blob, or the target found again elsewhere) restarts the
    filter there, at rest. ``update(t, xy)`` feeds an estimate stamped ``t`` (s);
    ``predict(t)`` -> (xy (2,), v (2,)) at ``t``, without changing the state.
    """

    def __init__(self, params=None, **overrides):
        self.p = configure(SCHEMA, params, overrides)
        self.r = self.p.noise ** 2
        self.order = 3 if self.p.model == 'acceleration' else 2
        self.q = self.p.jerk_psd if self.order == 3 else self.p.accel_psd
        self.gate = self.p.gate
        self.reset()

    def reset(self):
        self.t = None
        self.x = np.zeros(2 * self.order)
        self.P = np.eye(2 * self.order)

    def _start(self, t, xy):
        self.t = t
        self.x = np.zeros(2 * self.order)
        self.x[:2] = xy
        # velocity +-0.5 m/s, acceleration +-1 m/s^2
        self.P = np.diag([self.r, self.r, 0.25, 0.25, 1.0, 1.0][:2 * self.order])

    def _F(self, dt):
        n = self.order
        F1 = np.array([[dt ** (j - i) / math.factorial(j - i) if j >= i else 0.0
                        for j in range(n)] for i in range(n)])
        return np.kron(F1, np.eye(2))             # state order: (x, y, vx, vy, ax, ay)

    def _Q(self, dt):
        n, q = self.order, self.q
        # white noise on the highest derivative: Q1[i][j] = q dt^(k) / (k f_i f_j) with
        # k = 2n - 1 - i - j and f the factorials of (n - 1 - i), (n - 1 - j)
        Q1 = np.array([[q * dt ** (2 * n - 1 - i - j) / (
            (2 * n - 1 - i - j) * math.factorial(n - 1 - i) * math.factorial(n - 1 - j))
            for j in range(n)] for i in range(n)])
        return np.kron(Q1, np.eye(2))

    def _propagate(self, dt):
        F = self._F(dt)
        return F @ self.x, F @ self.P @ F.T + self._Q(dt)

    def update(self, t, xy):
        """Take the estimate ``xy`` (m, map) stamped ``t`` (s)."""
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
        return self.x[2:4].copy()

    def predict(self, t):
        """(xy (2,), v (2,)) at ``t`` (s), the state unchanged."""
        dt = max(0.0, t - self.t) if self.t is not None else 0.0
        x = self._F(dt) @ self.x
        return x[:2], x[2:4].copy()
