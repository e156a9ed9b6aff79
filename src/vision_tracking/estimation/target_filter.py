"""The target's constant-velocity Kalman filter, from its position estimates.

State (x, y, vx, vy) in map (m, m/s); times in s.
"""
import numpy as np

from vision_tracking import params as P
from vision_tracking.params import configure

SCHEMA = P.Schema('target_filter', [
    P.pos('noise', 0.01, 'sigma of one target estimate, per axis', 'm'),
    P.pos('accel_psd', 1.0, "spectral density of the target's white acceleration", 'm²/s³'),
    P.pos('gate', 0.5, 'an estimate this far from the prediction restarts the filter', 'm'),
])


class TargetFilter(object):
    """Constant-velocity Kalman filter of the target's xy (map, m) from its estimates.

    White acceleration of spectral density ``accel_psd`` (m^2/s^3) drives the velocity;
    each estimate has a sigma of ``noise`` (m) per axis. An estimate farther than ``gate``
    (m) from the prediction (a wrong blob, or the target found again elsewhere) restarts
    the filter there, with zero velocity. ``update(t, xy)`` feeds an estimate stamped
    ``t`` (s); ``predict(t)`` -> (xy (2,), v (2,)) at ``t``, without changing the state.
    """

    def __init__(self, params=None, **overrides):
        self.p = configure(SCHEMA, params, overrides)
        self.r = self.p.noise ** 2
        self.q = self.p.accel_psd
        self.gate = self.p.gate
        self.reset()

    def reset(self):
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
        return self.x[2:].copy()

    def predict(self, t):
        """(xy (2,), v (2,)) at ``t`` (s), the state unchanged."""
        dt = max(0.0, t - self.t) if self.t is not None else 0.0
        return self.x[:2] + self.x[2:] * dt, self.x[2:].copy()
