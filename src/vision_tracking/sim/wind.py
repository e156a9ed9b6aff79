"""Wind for the testbed: a mean wind plus gusts, the air's velocity (world frame, m/s)
that the vehicles' drag acts on (quadrotor.apply_controls: quadratic drag on the velocity
relative to the air). Off by default: with no wind the air is still and every figure is
what it was.

Gusts are a seeded Ornstein-Uhlenbeck process per horizontal axis (a first-order
Gauss-Markov process, the simplest turbulence model with a correlation time; Dryden's
horizontal spectrum is first-order too): stationary standard deviation ``gust_std``,
correlation time ``gust_tau``, advanced exactly over each step:
``g(t + dt) = g(t) exp(-dt / tau) + gust_std sqrt(1 - exp(-2 dt / tau)) N(0, 1)``.
"""
import math

import numpy as np

from vision_tracking import params as P

SCHEMA = P.Schema('wind', [
    P.nonneg('wind/speed', 0.0, 'mean wind speed, horizontal (0 and no gusts: still air)',
             'm/s'),
    P.num('wind/direction_deg', 0.0, 'where the mean wind blows to, counterclockwise from the '
          "world's +x (0: along +x)", 'deg', -360.0, 360.0),
    P.nonneg('wind/gust_std', 0.0, 'gusts: standard deviation of each horizontal component '
             '(Ornstein-Uhlenbeck)', 'm/s'),
    P.pos('wind/gust_tau', 2.0, 'gusts: correlation time', 's'),
    P.items('wind/vehicles', ['tracker'], 'the vehicles the wind acts on (tracker, target or '
            "a ~vehicles namespace; the target is a ground robot's stand-in: not by default)"),
])

#: a mean wind set from the topic beyond this is refused (m/s): no testbed flies in it
MAX_WIND = 40.0


class Wind(object):
    """The air's velocity over time, one process for the whole world.

    ``speed`` (m/s) and ``direction`` (rad) the mean wind; ``gust_std`` (m/s) and
    ``gust_tau`` (s) the gusts; ``rng`` a numpy Generator (seeded by the simulator).
    ``step(dt)`` advances the gusts and returns the air velocity (vx, vy, vz) m/s, world.
    """

    def __init__(self, speed, direction, gust_std, gust_tau, rng=None):
        self.gust_std, self.gust_tau = float(gust_std), float(gust_tau)
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.set_mean(speed * math.cos(direction), speed * math.sin(direction), 0.0)
        self.gust = [0.0, 0.0]
        self.air = self.mean
        #: what the air did so far, horizontal: samples, sums and squares of vx, vy, top speed
        self._met = [0, 0.0, 0.0, 0.0, 0.0, 0.0]

    @classmethod
    def of(cls, params, rng):
        """A Wind from resolved simulator params (``wind/...``)."""
        return cls(params['wind/speed'], math.radians(params['wind/direction_deg']),
                   params['wind/gust_std'], params['wind/gust_tau'], rng)

    @property
    def active(self):
        """False in still air with no gusts: the simulator then skips the model."""
        return self.gust_std > 0.0 or any(v != 0.0 for v in self.mean)

    def set_mean(self, vx, vy, vz=0.0):
        """Set the mean wind (m/s, world), e.g. a gust scripted from a topic. A value that
        is not finite or beyond MAX_WIND raises ValueError (the wind stays as it was)."""
        v = (float(vx), float(vy), float(vz))
        if not all(math.isfinite(x) for x in v):
            raise ValueError('a wind of %r is not finite' % (v,))
        if math.sqrt(sum(x * x for x in v)) > MAX_WIND:
            raise ValueError('a wind of %.1f m/s is beyond %.0f m/s'
                             % (math.sqrt(sum(x * x for x in v)), MAX_WIND))
        self.mean = v

    def step(self, dt):
        """Advance ``dt`` s: the air velocity (vx, vy, vz) m/s, world."""
        if self.gust_std > 0.0:
            a = math.exp(-dt / self.gust_tau)
            s = self.gust_std * math.sqrt(1.0 - a * a)
            n = self.rng.standard_normal(2)
            self.gust = [self.gust[0] * a + s * float(n[0]), self.gust[1] * a + s * float(n[1])]
        mx, my, mz = self.mean
        self.air = (mx + self.gust[0], my + self.gust[1], mz)
        m, (vx, vy) = self._met, self.air[:2]
        m[0] += 1
        m[1] += vx
        m[2] += vy
        m[3] += vx * vx
        m[4] += vy * vy
        m[5] = max(m[5], math.hypot(vx, vy))
        return self.air

    def report(self):
        """The wind met so far (every step), horizontal, m/s: {'mean': [vx, vy], 'std':
        [of vx, of vy], 'max_speed', 'steps'}; zeros in still air (the model not
        stepped)."""
        n, sx, sy, qx, qy, top = self._met
        if not n:
            return {'mean': [0.0, 0.0], 'std': [0.0, 0.0], 'max_speed': 0.0, 'steps': 0}
        mean = [sx / n, sy / n]
        std = [math.sqrt(max(0.0, q / n - mu * mu)) for q, mu in ((qx, mean[0]), (qy, mean[1]))]
        return {'mean': mean, 'std': std, 'max_speed': top, 'steps': n}
