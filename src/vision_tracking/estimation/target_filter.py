"""The target's Kalman filter, from its position estimates: constant velocity, or constant
acceleration (which follows a turning target without the velocity lagging the turn).

State (x, y, vx, vy[, ax, ay]) in map (m, m/s, m/s²); times in s.
"""
import collections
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
    P.nonneg('accel_decay', 0.0, 'model acceleration: a prediction carries the acceleration '
             'decaying with this time constant, a(h) = a exp(-h / accel_decay) (a prediction '
             'over a camera delay amplifies the noise of the acceleration estimate least; the '
             "filter's own steps keep the model; 0: the acceleration held)", 's'),
    P.pos('gate', 0.5, 'an estimate this far from the prediction restarts the filter', 'm'),
    P.nonneg('turn_after', 0.0, 'model acceleration: a prediction further than this past the '
             'latest estimate goes on as a turn at constant speed (fitted to the latest estimates: '
             'turn_window): a target coasted through an occlusion keeps turning '
             'as it turned, where a constant acceleration carried over seconds runs away (0: '
             'the model at every horizon)', 's'),
    P.pos('turn_window', 0.75, "turn_after: the turn's velocity and rate are fitted to the "
          'estimates of this long before the latest (a quadratic in time: the velocity at its '
          'end, the rate at its middle; with less than half of it a line, and the rate of the '
          'last quadratic)', 's'),
    P.num('turn_share', 0.5, 'turn_after: the share of the fitted turn rate carried on (1: a '
          "circle is followed round, 0: straight on; 0.5: over the rectangle's, the circle's "
          "and the figure 8's turns, 1 s ahead the nearest on the whole, CHANGELOG.rst)",
          '-', 0.0, 1.0),
    P.pos('max_turn_rate', 1.5, "turn_after: the turn's rate at most this", 'rad/s'),
])


class TargetFilter(object):
    """Kalman filter of the target's xy (map, m) from its estimates: constant velocity
    (``model`` velocity: white acceleration of spectral density ``accel_psd`` m^2/s^3) or
    constant acceleration (``acceleration``: white jerk, ``jerk_psd`` m^2/s^5); each
    estimate has a sigma of ``noise`` (m) per axis. An estimate farther than ``gate`` (m)
    from the prediction (a wrong blob, or the target found again elsewhere) restarts the
    filter there, at rest. ``update(t, xy)`` feeds an estimate stamped ``t`` (s);
    ``predict(t)`` -> (xy (2,), v (2,)) at ``t``, without changing the state (with
    ``accel_decay`` > 0 the acceleration decays over the prediction's horizon). With
    ``turn_after`` > 0 (model acceleration) a prediction beyond that horizon goes on from the
    model's state there as a coordinated turn: the speed |v| held, the heading turning at
    ``turn_share`` omega, omega = (v x a) / |v|^2 (|omega| <= ``max_turn_rate``), no
    tangential acceleration; v at the latest estimate and omega at the middle of a quadratic
    fitted to the estimates of the last ``turn_window`` s (steadier than the filter's: white
    jerk lets its acceleration follow the noise), the turn carried on from the model's
    position at the horizon. An estimate after such a gap updates that prediction (its
    velocity turned, the acceleration the turn's).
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
        self.history = collections.deque()     # (t, x, y) of the last turn_window s
        self.rate = 0.0                        # the turn rate of the last quadratic fit

    def _start(self, t, xy):
        self.history.clear()
        self.rate = 0.0
        self.history.append((t, xy[0], xy[1]))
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
        if not self._turns(dt):
            F = self._F(dt)
            return F @ self.x, F @ self.P @ F.T + self._Q(dt)
        # across a coast: the turn's state, the model's covariance at the horizon with the
        # position's grown over the whole gap (the estimate resets the position, the turn's
        # velocity stays)
        h0 = self.p.turn_after
        F = self._F(h0)
        P = F @ self.P @ F.T + self._Q(h0)
        P[:2, :2] += self._Q(dt)[:2, :2]
        xy, v, w = self._turn(self.t + dt)
        return np.concatenate([xy, v, w * np.array([-v[1], v[0]])]), P

    def _turns(self, dt):
        return self.order == 3 and self.p.turn_after > 0 and dt > self.p.turn_after

    def _fit(self):
        """(xy, v, omega) at the latest estimate, fitted to the history: a quadratic when
        it spans half of ``turn_window`` (v at its end, omega ``turn_share`` of the rate
        at its middle, where the fit is steadiest; kept), a line when it spans less (back
        after a coast: omega the one kept), None with under 0.2 s of it."""
        h = np.array(self.history)
        span = h[-1, 0] - h[0, 0] if len(h) else 0.0
        if len(h) < 3 or span < 0.2:
            return None
        tc = float(np.mean(h[:, 0]))
        d = h[:, 0] - tc
        quadratic = len(h) >= 5 and span >= 0.5 * self.p.turn_window
        cols = [np.ones_like(d), d] + ([0.5 * d * d] if quadratic else [])
        c = np.linalg.lstsq(np.stack(cols, axis=1), h[:, 1:], rcond=None)[0]
        e = self.t - tc
        if not quadratic:
            return c[0] + c[1] * e, c[1], self.rate
        self.rate = self.p.turn_share * turn_rate(c[1], c[2], self.p.max_turn_rate)
        return c[0] + c[1] * e + 0.5 * c[2] * e * e, c[1] + c[2] * e, self.rate

    def _turn(self, t):
        """(xy, v, omega) at ``t``, more than ``turn_after`` past the latest estimate: the
        model to that horizon, a coordinated turn beyond (class doc)."""
        h0 = self.p.turn_after
        x0 = self._F(h0) @ self.x
        fit = self._fit()
        if fit is None:
            w = self.p.turn_share * turn_rate(x0[2:4], x0[4:6], self.p.max_turn_rate)
            xy, v = turn(x0[:2], x0[2:4], w, t - self.t - h0)
            return xy, v, w
        pf, vf, w = fit
        base = turn(pf, vf, w, h0)[0]
        xy, v = turn(pf, vf, w, t - self.t)
        return x0[:2] + xy - base, v, w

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
        if self.p.turn_after > 0:
            self.history.append((t, xy[0], xy[1]))
            while self.history and self.history[0][0] < self.t - self.p.turn_window:
                self.history.popleft()

    def covariance(self, t):
        """(2, 2) m^2: the xy covariance of the prediction at ``t`` (s): the model's, grown
        from the latest estimate's (over a coast too, where the turn is an estimate no
        surer than the model)."""
        dt = max(0.0, t - self.t) if self.t is not None else 0.0
        F = self._F(dt)
        return (F @ self.P @ F.T + self._Q(dt))[:2, :2]

    @property
    def velocity(self):
        return self.x[2:4].copy()

    def predict(self, t):
        """(xy (2,), v (2,)) at ``t`` (s), the state unchanged."""
        dt = max(0.0, t - self.t) if self.t is not None else 0.0
        if self._turns(dt):
            xy, v, _ = self._turn(t)
            return xy, v
        if self.order == 3 and self.p.accel_decay > 0:
            return decayed(self.x, dt, self.p.accel_decay)
        x = self._F(dt) @ self.x
        return x[:2], x[2:4].copy()


def decayed(x, h, tau):
    """(xy (2,), v (2,)) ``h`` s after the state ``x`` (x, y, vx, vy, ax, ay) with its
    acceleration decaying at time constant ``tau`` (s): a(s) = a exp(-s / tau)."""
    e = math.exp(-h / tau)
    return (x[:2] + x[2:4] * h + x[4:6] * tau * (h - tau * (1.0 - e)),
            x[2:4] + x[4:6] * tau * (1.0 - e))


def turn_rate(v, a, max_rate):
    """The rate (rad/s) at which the acceleration ``a`` (m/s^2) turns the velocity ``v``
    (m/s), omega = (v x a) / |v|^2, within +-``max_rate`` (0 at rest)."""
    s2 = float(v @ v)
    return 0.0 if s2 < 1e-6 else float(np.clip((v[0] * a[1] - v[1] * a[0]) / s2,
                                                -max_rate, max_rate))


def turn(xy, v, w, h):
    """(xy (2,), v (2,)) after ``h`` s of a coordinated turn from ``xy`` (m) at velocity
    ``v`` (m/s), turning at ``w`` rad/s: the speed held."""
    if abs(w) * h < 1e-9:
        return xy + v * h, v.copy()
    c, s = math.cos(w * h), math.sin(w * h)
    rot = np.array([[c, -s], [s, c]])
    # the integral of rot(w tau) v over [0, h]
    integral = np.array([[s, c - 1.0], [1.0 - c, s]]) / w
    return xy + integral @ v, rot @ v
