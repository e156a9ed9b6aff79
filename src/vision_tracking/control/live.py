"""Live tracking: stay above a moving target (beyond the paper).

The setpoint is the target's filtered position, with its velocity as a feed-forward;
the vehicle's velocity-loop lag is fed forward too. Positions in map (m), velocities m/s,
world-frame axes, times s.
"""
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.control import pid
from vision_tracking.control.pid import PID, brake_step, limit_norm, limit_rate
from vision_tracking.estimation import target_filter
from vision_tracking.estimation.target_filter import TargetFilter
from vision_tracking.params import configure

SCHEMA = P.Schema('live', pid.gains(1.2, 0.0, 0.05, 1.5, 'the reference velocity') + [
    P.nonneg('feedforward', 1.0, "times the target's filtered velocity", '-'),
    P.pos('timeout', 0.5, 'no estimate for this long: the target is lost', 's'),
    P.nonneg('coast', 0.1, 'no estimate for this long: the target is no longer extrapolated; '
             'the tracker brakes to a stop at max_accel (a dead detector moves it little; 0: '
             'extrapolated until timeout)', 's'),
    P.flag('compensate', True, "delay compensation: coast and timeout count from an "
           "estimate's arrival, and the filter predicts it from its stamp (its image's "
           'capture) to now; false: they count from its stamp (an estimate older than coast '
           'when it arrives is never followed)'),
    P.nonneg('occlusion_coast', 0.0, 'while images keep coming without the target (the camera '
             'and detector alive, the target hidden under something), follow its prediction '
             'this long after its last estimate before braking and losing it; with no image '
             'at all (a dead camera) coast and timeout as before (0: off)', 's'),
    P.nonneg('lead', 0.0, "aim this far ahead along the target's velocity", 's'),
    P.nonneg('velocity_gain', 0.0, "inner loop on the tracker's own velocity from its poses, "
             'u = v_ref + gain (v_ref - v) (0: off)', '-'),
    P.nonneg('wind_observer', 0.0, "wind rejection: the bandwidth of an observer of the push "
             "on the tracker that its commands do not explain (the vehicle as a first-order "
             'velocity loop of time constant vehicle_lag, pushed by an unknown acceleration '
             'a: its velocity from its poses against its commands), taken out of the command, '
             'u -= vehicle_lag a (|vehicle_lag a| <= max_speed): a steady wind leaves no '
             'steady error, gusts slower than this are rejected (0: off)', 'rad/s'),
    P.num('pose_filter', 0.3, 'smoothing of that velocity, per pose', '-', 0.0, 1.0),
    P.num('pose_alpha', 0.5, "alpha-beta filter of the tracker's position the loop uses: the "
          "share of a pose's innovation taken, its velocity carrying it between poses (1: "
          'the pose as it is; less smooths a jittery SLAM pose, which the lag feed-forward '
          'would amplify)', '-', 0.05, 1.0),
    P.nonneg('approach_accel', 0.0, 'closing speed <= sqrt(2 a |e|): no overshoot (0: off)',
             'm/s²'),
    P.nonneg('max_accel', 1.5, 'rate limit of the reference velocity (0: off)', 'm/s²'),
    P.nonneg('vehicle_lag', 0.0, "the vehicle's velocity time constant (hector: 1/kp of its "
             'velocity loop), fed forward: u += lag dv_ref/dt', 's'),
    P.vector('offset', [0.0, 0.0], 2, 'hold this far from the target (x, y in map): a '
             'formation of several trackers (0, 0: above it)', 'm'),
] + target_filter.SCHEMA.prefixed('target/'),
    renamed=target_filter.SCHEMA.renames('target/', 'target_'))


class LiveController(object):
    """A reference velocity from the target's motion and the position error, and a
    command that makes up for the vehicle's velocity-loop lag.

    The target's position and velocity v_t come from a :class:`TargetFilter` of its
    estimates (params ``target/...``).
    Reference: v_ref = ff v_t + PID(e), e = the filter's prediction at t (plus ``lead`` s
    along v_t, plus ``offset``) - tracker (m, map); the PID part limited to
    sqrt(2 ``approach_accel`` |e|)
    so that the tracker brakes in time and does not overshoot a target it approaches
    (0: no limit); |v_ref| <= ``max_speed``, and v_ref changes by at most ``max_accel``
    (m/s^2, 0: off) per s, which bounds the tilt.
    The tracker's position in e: its pose, or with ``pose_alpha`` < 1 an alpha-beta filter
    of its poses (beta = alpha^2 / (2 - alpha)) predicted to t.
    Command: u = v_ref + ``vehicle_lag`` dv_ref/dt, optionally + ``velocity_gain``
    (v_ref - v), with v the tracker's velocity from its poses (``pose(t, xy)``, smoothed by
    ``pose_filter``), optionally - ``vehicle_lag`` a, with a the push (m/s^2, map) that a
    wind observer (``wind_observer`` rad/s; :meth:`_observe`) finds in v against the
    commands sent; |u| <= 2 ``max_speed``.
    ``target(t, xy)`` feeds an estimate; ``step(t, pos)`` -> (vx, vy) or None when the
    target is lost (no estimate for ``timeout`` s); after ``coast`` s without one the target
    is no longer extrapolated and the reference brakes to zero at ``max_accel`` (with the
    lag fed forward): the tracker stops where it is. Delay compensation (``compensate``):
    "without one" counts from the estimate's arrival, not its stamp, so that a camera whose
    images come late (its stamps their capture) is followed, its estimates predicted from
    their capture to now by the filter. Occlusion (``occlusion_coast``): while images
    without the target keep coming (:meth:`no_target`), the prediction is followed up to
    that long after the last estimate, so that a target hidden under a table is where the
    tracker is when it comes out; then it is lost, and the hold (and the search) starts
    where it was last predicted.
    Params: :data:`SCHEMA`.
    """

    def __init__(self, params=None, **overrides):
        self.p = p = configure(SCHEMA, params, overrides)
        self.pid = [PID(p.kp, p.ki, p.kd, p.max_speed), PID(p.kp, p.ki, p.kd, p.max_speed)]
        self.filter = TargetFilter(p.section('target/'))
        self.last = None          # (t, xy) of the latest target estimate
        self.heard = None         # when it came (s): its arrival, or its stamp (compensate)
        self.blind = None         # when the latest image without the target came (s)
        self.last_pose = None     # (t, xy) of the latest tracker pose
        self.own_velocity = None  # filtered tracker velocity (m/s, map)
        self.ab = None            # (t, xy, v) of the alpha-beta filter of the poses
        self.t = None             # time of the last step (s)
        self.reset()

    #: what may change while it runs (dynamic_reconfigure): the loop's gains and limits
    TUNABLE = ('kp', 'ki', 'kd', 'max_speed', 'feedforward', 'lead', 'approach_accel',
               'max_accel', 'vehicle_lag', 'velocity_gain', 'wind_observer')

    def tune(self, changes):
        """Take new values of :data:`TUNABLE` params (dict name -> value, already checked);
        the loop's state (integrators, the reference) is kept."""
        for k, v in changes.items():
            if k not in self.TUNABLE:
                raise KeyError('%s cannot be tuned while running' % k)
            self.p[k] = v
        for c in self.pid:
            c.kp, c.ki, c.kd, c.limit = (float(self.p.kp), float(self.p.ki), float(self.p.kd),
                                         float(self.p.max_speed))

    def target(self, t, xy, now=None):
        """Take a target estimate ``xy`` (m, map) stamped ``t`` (s), arrived at ``now``
        (s; None: at its stamp)."""
        xy = np.asarray(xy, dtype=float)[:2]
        self.filter.update(t, xy)
        self.last = (t, xy)
        self.heard = max(t, now) if self.p.compensate and now is not None else t

    def no_target(self, now):
        """An image without the target came at ``now`` (s): the camera is alive."""
        self.blind = now

    def occluded(self, t):
        """Hidden, not gone: ``occlusion_coast`` on, images without the target still coming
        (the latest at most ``timeout`` s old) since the latest estimate."""
        return self.p.occlusion_coast > 0 and self.blind is not None and \
            self.heard is not None and self.blind >= self.heard and \
            0.0 <= t - self.blind <= self.p.timeout

    def age(self, t):
        """s since the latest estimate (its arrival, or its stamp: ``compensate``)."""
        return t - self.heard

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
                b = self.p.pose_filter
                self.own_velocity = v if self.own_velocity is None else \
                    (1 - b) * self.own_velocity + b * v
        elif self.last_pose is not None and t < self.last_pose[0]:
            self.own_velocity = None                   # time went back (a bag looped)
        self.last_pose = (t, xy)
        a = self.p.pose_alpha
        if self.ab is None or t < self.ab[0] or t - self.ab[0] > 1.0:
            self.ab = (t, xy, np.zeros(2))             # a start, a loop or a gap: the pose
        elif t > self.ab[0]:
            t0, x0, v0 = self.ab
            dt = t - t0
            pred = x0 + v0 * dt
            r = xy - pred
            self.ab = (t, pred + a * r, v0 + (a * a / (2.0 - a)) / dt * r)

    def position(self, t, pos):
        """The tracker's position (2,) m the loop uses at ``t``: ``pos`` (its latest pose),
        or with ``pose_alpha`` < 1 the alpha-beta filter's, predicted to ``t``."""
        if self.p.pose_alpha >= 1.0 or self.ab is None or not 0.0 <= t - self.ab[0] < 0.5:
            return np.asarray(pos, dtype=float)[:2]
        return self.ab[1] + self.ab[2] * (t - self.ab[0])

    def _brake(self, dt):
        """Not seen for ``coast`` s: the target is no longer extrapolated and the reference
        is brought to zero at ``max_accel``, the vehicle's lag fed forward: the tracker stops
        where it is (no aim to overshoot, no PID to swing back)."""
        p = self.p
        self.v_ref, u = brake_step(self.v_ref, p.max_accel if p.max_accel > 0 else 2.5,
                                   p.vehicle_lag, dt)
        return self._sent(u, dt)

    def lost(self, t):
        if self.last is None:
            return True
        if self.occluded(t):
            return self.age(t) > max(self.p.timeout, self.p.occlusion_coast)
        return self.age(t) > self.p.timeout

    def reset(self):
        """Forget the loop's memory (PIDs, the last reference); the target's filter and
        estimates, and the time of the last step, are kept."""
        for c in self.pid:
            c.reset()
        self.v_ref = None         # the reference velocity (2,) m/s, map
        self.setpoint = None      # where it aims (2,) m, map: the target's prediction
        self.push = np.zeros(2)   # the wind observer's push a (m/s^2, map)
        self.v_hat = None         # its model of the tracker's velocity (m/s, map)
        self.u_prev = None        # the command sent at the last step (m/s, map)

    def step(self, t, pos):
        """Command (2,) m/s at ``t`` (s) for the tracker at ``pos`` (xy, m), or None."""
        dt = 0.0 if self.t is None else max(0.0, t - self.t)
        self.t = t
        if self.lost(t):
            self.u_prev = None           # the vehicle holds by itself: nothing to observe
            return None
        p = self.p
        # where the target is now (the filter's state moved on to t), and ``lead`` s ahead
        if p.coast > 0 and self.age(t) > p.coast and self.v_ref is not None and \
                not self.occluded(t):
            return self._brake(dt)
        xy, vt = self.filter.predict(t)
        self.setpoint = xy + vt * p.lead + np.asarray(p.offset, dtype=float)
        e = self.setpoint - self.position(t, pos)
        c = np.array([self.pid[0].update(e[0], dt), self.pid[1].update(e[1], dt)])
        if p.approach_accel > 0:
            c = limit_norm(c, math.sqrt(2.0 * p.approach_accel * float(np.linalg.norm(e))))
        v = limit_norm(c + p.feedforward * vt, p.max_speed)
        # the reference changes at max_accel at most: a gentle tilt (the command itself is
        # not rate limited: that would fight the lag compensation)
        v0 = self.v_ref if self.v_ref is not None else self.own_velocity
        v = limit_rate(v, v0, p.max_accel, dt)
        a_ref = (v - self.v_ref) / dt if self.v_ref is not None and dt > 0 else np.zeros(2)
        self.v_ref = v.copy()
        if p.vehicle_lag > 0:
            v = v + p.vehicle_lag * a_ref
        if p.velocity_gain > 0 and self.own_velocity is not None:
            v = v + p.velocity_gain * (self.v_ref - self.own_velocity)
        return self._sent(v, dt)

    def _observe(self, dt):
        """The wind observer's step over ``dt`` s: the vehicle modelled as v' = (u - v) /
        lag + a, with u the command sent at the last step and a the push (a Luenberger
        observer of (v, a) from the measured velocity, both poles at -``wind_observer``)."""
        w, v = self.p.wind_observer, self.own_velocity
        if dt <= 0:
            return                       # a second command at the same time: nothing new
        if v is None or dt > 0.5 or self.u_prev is None:
            self.v_hat = None if v is None else v.copy()     # a start, or after a gap
            return
        if self.v_hat is None:
            self.v_hat = v.copy()
        lag = max(self.p.vehicle_lag, 0.05)
        r = v - self.v_hat
        self.v_hat = self.v_hat + ((self.u_prev - self.v_hat) / lag + self.push +
                                   (2.0 * w - 1.0 / lag) * r) * dt
        self.push = limit_norm(self.push + w * w * r * dt, self.p.max_speed / lag)

    def _sent(self, u, dt):
        """The command ``u`` (2,) m/s with the wind observer's push taken out, limited to 2
        ``max_speed``: what is sent (and remembered for the observer)."""
        p = self.p
        if p.wind_observer > 0:
            self._observe(dt)
            u = u - max(p.vehicle_lag, 0.05) * self.push
        u = limit_norm(u, 2.0 * p.max_speed)
        self.u_prev = u.copy()
        return u
