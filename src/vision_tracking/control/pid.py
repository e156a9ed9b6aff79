"""The paper's per-axis PID velocity law, and the rate limiter of a velocity command.

Positions in m, velocities in m/s, times in s.
"""
import numpy as np

from vision_tracking import params as P


def gains(kp, ki, kd, max_speed, what):
    """The schema entries of a per-axis PID with these defaults; ``what`` says what
    ``max_speed`` saturates."""
    return [P.nonneg('kp', kp, 'proportional gain, per axis', '1/s'),
            P.nonneg('ki', ki, 'integral gain', '1/s²'),
            P.nonneg('kd', kd, 'derivative gain', '-'),
            P.pos('max_speed', max_speed, 'saturation of ' + what, 'm/s')]


class PID(object):
    """One axis: vel = kp e + ki int(e) dt + kd de/dt, |vel| <= ``limit``.

    Anti-windup: while the output is saturated in the direction of the error the
    integral is frozen, and |ki * integral| never exceeds ``limit``. Gains are checked by
    the schema of the component that owns the PID.
    """

    def __init__(self, kp, ki, kd, limit):
        self.kp, self.ki, self.kd, self.limit = float(kp), float(ki), float(kd), float(limit)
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


def limit_rate(v, v_prev, max_accel, dt):
    """``v`` (2,) moved toward ``v_prev`` so that it changes by at most ``max_accel`` dt
    (m/s^2 x s); unchanged when ``v_prev`` is None, ``dt`` <= 0 or ``max_accel`` <= 0."""
    v = np.asarray(v, dtype=float)
    if v_prev is None or dt <= 0 or max_accel <= 0:
        return v
    dv = v - v_prev
    n = np.linalg.norm(dv)
    if n > max_accel * dt:
        return v_prev + dv * (max_accel * dt / n)
    return v


def brake_step(v0, accel, lag, dt):
    """One step of a brake: the velocity ``v0`` (2,) m/s ramped toward zero at ``accel``
    (m/s^2) over ``dt`` s; returns (the new velocity, the command: with the vehicle's
    velocity lag ``lag`` s fed forward, as the live loop does)."""
    v = limit_rate(np.zeros(2), v0, accel, dt)
    return v, (v + lag * (v - v0) / dt if lag > 0 and dt > 0 else v)


def limit_norm(v, limit):
    """``v`` scaled down so that |v| <= ``limit``."""
    v = np.asarray(v, dtype=float)
    n = np.linalg.norm(v)
    return v * (limit / n) if n > limit else v
