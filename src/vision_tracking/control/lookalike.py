"""A look-alike that crosses the target's path at a chosen distance, again and again: the
``crossing`` path of the target driver (a vehicle of the target's look, #36).

In the target's frame (x along its heading, y to its left; m) the look-alike's reference
runs along y from -``span`` to +``span`` and back at ``speed`` relative to the target, at
x = side * ``distance``: each pass crosses the target's path ``distance`` m ahead of it
(side +1) or behind it (-1), so that the closest approach of a pass is ``distance`` while
the target drives straight; it changes sides at the end of a pass, ``span`` m out (at
least ``distance``). The first pass's phase and each pass's side are drawn from
``seed``; several look-alikes with seeds of their own cross at different moments. The
heading follows the target's velocity at most ``turn_rate`` rad/s (a corner does not swing
the look-alike round at once).

The look-alike is a vehicle like the target, whose velocity follows its command about
``lag`` s late (hector's: 1/3 s): its command feeds forward the reference's velocity (the
frame's rotation included) and that lag; and it never comes nearer to the target than
``distance``, whatever the target does (a keep-out: its speed towards the target is at most
``keep_out_gain`` times its distance beyond ``distance``, so that a corner or the target's
own lag does not bring the two together). World frame (m, m/s), times in s.
"""
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.config import ConfigError

SCHEMA = P.Schema('crossing', [
    P.nonneg('crossing/distance', 0.5, 'path = crossing: how far ahead of (or behind) the '
             "target each pass crosses its path: the pass's closest approach", 'm'),
    P.pos('crossing/span', 1.2, 'path = crossing: how far to each side of the target a pass '
          'runs', 'm'),
    P.pos('crossing/speed', 0.5, 'path = crossing: the speed of a pass relative to the target',
          'm/s'),
    P.integer('crossing/seed', 0, unit='-', doc='path = crossing: the seed of the first '
              "pass's phase and of each pass's side (ahead or behind)"),
    P.nonneg('crossing/keep_out_gain', 3.0, 'path = crossing: its speed towards the target '
             'is at most this times its distance beyond crossing/distance, so that it never '
             'comes nearer (a corner, the target swinging round, its own lag; 0: off)', '1/s'),
])


class Crossing(object):
    """``step(t, pos, target_pos, target_vel)`` -> world velocity (vx, vy, vz) m/s of the
    look-alike at ``pos`` (3,) for the target at ``target_pos`` (3,) moving at
    ``target_vel`` (3,); it holds the target's height. ``kp`` (1/s): the position gain
    around its reference (the target driver's ``~kp``); ``lag`` (s): its vehicle's velocity
    time constant, fed forward (the target driver's ``~vehicle_lag``); ``keep_out_gain``
    (1/s): of the keep-out (module doc; None: ``~crossing/keep_out_gain``'s default).
    ``reference(t, target_pos)`` -> (point (2,), velocity relative to the target (2,), the
    frame's rotation included), after a ``step``."""

    def __init__(self, distance, span, speed, seed, kp, kp_z=1.5, max_speed=4.0,
                 turn_rate=1.5, lag=0.0, keep_out_gain=None):
        self.distance, self.span, self.speed = float(distance), float(span), float(speed)
        if self.span < self.distance:
            raise ConfigError('~crossing/span %g must be at least ~crossing/distance %g (a '
                              'pass changes sides that far out)' % (span, distance))
        self.kp, self.kp_z, self.max_speed = float(kp), float(kp_z), float(max_speed)
        self.turn_rate = float(turn_rate)
        self.lag = float(lag)
        self.keep_out_gain = float(SCHEMA.defaults()['crossing/keep_out_gain']
                                   if keep_out_gain is None else keep_out_gain)
        self.v_prev = None                      # (t, the last velocity reference (2,))
        self.rate = 0.0                         # the heading's rate at the last step (rad/s)
        self.rng = np.random.default_rng([int(seed), 777])
        self.u0 = float(self.rng.uniform(0.0, 4.0 * self.span))   # m along the passes
        self.sides = []
        self.legs = self.segments()
        self.leg, self.leg_u = next(self.legs), 0.0     # the current leg, u at its start
        self.t0 = self.heading = self.t_prev = None

    def side(self, k):
        """+1 (ahead) or -1 (behind) for pass ``k``, drawn in order from the seed."""
        while len(self.sides) <= k:
            self.sides.append(1.0 if self.rng.random() < 0.5 else -1.0)
        return self.sides[k]

    def segments(self):
        """The reference's legs in the target's frame, in order, without end: pass k along
        y at x = side(k) * distance (up for even k, down for odd), then, when the next
        pass is on the other side, a shift along x at the pass's end (|y| = span: no
        nearer to the target than ``span``). Each leg: (start (2,), end (2,))."""
        k, d, w = 0, self.distance, self.span
        while True:
            y0, y1 = (-w, w) if k % 2 == 0 else (w, -w)
            x, nx = self.side(k) * d, self.side(k + 1) * d
            yield np.array([x, y0]), np.array([x, y1])
            if nx != x:
                yield np.array([x, y1]), np.array([nx, y1])
            k += 1

    def offset(self, t):
        """(x, y) in the target's frame at ``t`` (s; the legs from the first step), and its
        rate (2,) m/s."""
        u = self.u0 + self.speed * (t - self.t0)
        while True:
            a, b = self.leg
            n = float(np.linalg.norm(b - a))
            if u - self.leg_u < n:
                f = (u - self.leg_u) / n
                return a + f * (b - a), (b - a) / n * self.speed
            self.leg_u += n
            self.leg = next(self.legs)

    def _turn(self, t, target_vel):
        v = np.asarray(target_vel, dtype=float)[:2]
        want = math.atan2(v[1], v[0]) if np.linalg.norm(v) > 0.05 else self.heading
        if self.heading is None:
            self.heading = want if want is not None else 0.0
        elif want is not None:
            dt = max(0.0, t - self.t_prev)
            d = math.atan2(math.sin(want - self.heading), math.cos(want - self.heading))
            turn = max(-self.turn_rate * dt, min(self.turn_rate * dt, d))
            self.heading += turn
            self.rate = turn / dt if dt > 0 else self.rate
        self.t_prev = t

    def reference(self, t, target_pos):
        (x, y), (dx, dy) = self.offset(t)
        c, s = math.cos(self.heading), math.sin(self.heading)
        off = np.array([c * x - s * y, s * x + c * y])
        # the offset's rate in the frame, and the frame's turning (rate x offset)
        v = np.array([c * dx - s * dy, s * dx + c * dy]) + self.rate * np.array([-off[1], off[0]])
        return np.asarray(target_pos, dtype=float)[:2] + off, v

    def _keep_out(self, v, pos, target_pos, target_vel):
        """``v`` (2,) with its speed towards the target (relative to the target's motion)
        at most ``keep_out_gain`` (r - ``distance``): inside ``distance``, outwards."""
        r_vec = pos[:2] - np.asarray(target_pos, dtype=float)[:2]
        r = float(np.linalg.norm(r_vec))
        if r < 1e-6 or self.keep_out_gain <= 0:
            return v
        n = r_vec / r
        inward = -float((v - target_vel[:2]) @ n)
        allowed = self.keep_out_gain * (r - self.distance)
        return v + (inward - allowed) * n if inward > allowed else v

    def step(self, t, pos, target_pos, target_vel):
        if self.t0 is None:
            self.t0 = t
        self._turn(t, target_vel)
        ref, v_rel = self.reference(t, target_pos)
        pos = np.asarray(pos, dtype=float)
        target_vel = np.asarray(target_vel, dtype=float)
        v = target_vel[:2] + v_rel + self.kp * (ref - pos[:2])
        v = self._keep_out(v, pos, target_pos, target_vel)
        n = float(np.linalg.norm(v))
        if n > self.max_speed:
            v *= self.max_speed / n
        u = v
        if self.lag > 0 and self.v_prev is not None and t > self.v_prev[0]:
            # the vehicle's lag fed forward: u = v + lag dv/dt, so that it moves as v does
            u = v + self.lag * (v - self.v_prev[1]) / (t - self.v_prev[0])
            n = float(np.linalg.norm(u))
            if n > self.max_speed:
                u = u * (self.max_speed / n)
        self.v_prev = (t, v.copy())
        return np.array([u[0], u[1], self.kp_z * (float(target_pos[2]) - pos[2])])
