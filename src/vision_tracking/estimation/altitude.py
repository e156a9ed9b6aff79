"""Altitude from the barometer (biased, drifting) fused with the sonar when it sees the
floor: a two-state Kalman filter on (z, baro_bias).

The sonar's ray hits the target's top (0.4 m above the floor) in 400 of its 413 ranges
once the tracker flies over it (``demo_live_search.test``). A range within the gate of the
estimate used to be fused as the floor, whatever it was off: when a descent had left the
estimate lagging, the top's ranges came within the gate and z locked onto them, 0.4 m low,
for the rest of the run (2 of 4 runs). Then a range shorter than the last one by more than
the vehicle can descend in between was an edge onto a top, and the ranges that followed
it were not fused until one jumped back: on the barometer alone (its filter a random walk,
no vertical rate), a descent from 2.7 m to the 1.6 m of following, over the target, left
z 0.5-0.8 m high and the tracker fell to 1.0 m (the search test, 2 runs of 3). Now z
moves on between ranges at the vehicle's vertical rate from the ranges (on the floor or
on a top: their changes, not their values), and an edge is judged off that motion. (The
top's ranges fused with its height, the jump at its edge, followed the descent too, but in
live tracking the ray crosses the target's parts, each edge's height a little off: z
0.03-0.09 m off in hover, against 0.02-0.03 on the barometer.) And the gate grows with
the time since the last fused range: at 1 m/s one missed range left the estimate 0.16 m
behind and the next beyond a fixed 0.2 m gate, and from there it fell behind on the
barometer alone (0.6 m in another search run). It grows by what the estimate may have
missed, not with the time alone: in the occluders world the sonar's cone saw a shelf's edge
(1 m up) and then the target's top (0.4 m) from a tracker holding 2.7 m, and the gate grown
over those 0.2-0.6 s took the top for the floor: z 0.35-0.5 m low for 3-8 s, in 4 of 4
figure 8 runs.

The barometer reads z + bias + noise with a bias of metres possible (hector's Gauss-Markov
drift); the filter starts with bias = the mean of the first ``init_samples`` readings
minus the initial z, i.e. it uses the barometer relative to its start value, and the
sonar (when within its range and consistent with the estimate) pins z and lets the bias
be estimated.

Gates: a barometer reading outside [``z_min``, ``z_max``] cannot be true, and one whose
innovation exceeds ``baro_gate`` + 5 sigma (a vehicle cannot climb that fast between two
readings) is dropped; ``reanchor_after`` such readings in a row mean the barometer itself
jumped (weather, a door): the bias is re-anchored there, z is kept.
"""
import collections
import math

import numpy as np

from vision_tracking import params as P

#: the altitude filter's ~params (the scan matcher's and pose_fusion's)
ALTITUDE = [
    P.pos('baro_noise', 0.1, 'barometer white noise sigma', 'm'),
    P.pos('sonar_noise', 0.01, 'sonar sigma (fused when within range and gate)', 'm'),
    P.pos('altitude_q', 0.001, 'random walk of the altitude in the filter', 'm²/s'),
    P.pos('baro_gate', 1.0, 'a barometer innovation beyond this + 5 sigma is dropped', 'm'),
    P.num('baro_min', -100.0, 'a barometer reading below this cannot be true', 'm'),
    P.num('baro_max', 1000.0, 'nor above this', 'm'),
    P.integer('baro_reanchor_after', 20, lo=1, unit='-', doc='gated barometer readings in a '
              'row after which its bias is re-anchored (the barometer jumped)'),
]


def take_baro(alt, t, z, warn):
    """``alt.baro(t, z)``, with the warning a user should see when the reading is dropped
    (``warn(text)``); False then."""
    if not alt.baro(t, z):
        warn('pressure_height %r dropped: not finite, implausible or beyond the gate '
             '(%d so far)' % (z, alt.rejected))
        return False
    return True


def take_sonar(alt, t, r, rp, r_min, r_max):
    """``alt.sonar`` of a range ``r`` (m; valid in (r_min, r_max)) at ``t``, tilted by the
    latest attitude ``rp`` ((roll, pitch, ...) rad, or None: level); True when fused."""
    tilt = math.cos(rp[0]) * math.cos(rp[1]) if rp else 1.0
    return alt.sonar(t, r, tilt, r_min, r_max)


def altitude_filter(p, z0, **fixed):
    """An :class:`AltitudeFilter` at ``z0`` (m) from checked params ``p`` (:data:`ALTITUDE`,
    or None: its defaults); ``fixed``: its keywords that are not params."""
    p = p if p is not None else P.Schema('altitude', ALTITUDE).resolve()
    return AltitudeFilter(z0, baro_noise=p.baro_noise, sonar_noise=p.sonar_noise,
                          q_z=p.altitude_q, baro_gate=p.baro_gate, z_min=p.baro_min,
                          z_max=p.baro_max, reanchor_after=p.baro_reanchor_after, **fixed)


class AltitudeFilter(object):
    """z (m) in map. ``z0`` initial altitude; noise sigmas in m; ``q_z`` (m^2/s) random
    walk of z, ``q_bias`` (m^2/s) of the bias; ``gate`` (m) sonar consistency gate;
    ``edge`` (m) how much more than the vehicle can move between two ranges at most
    ``edge_dt`` s apart (``max_climb`` m/s: the vertical speed the filter allows between
    ranges) a jump must be for the second to be off something else, judged off the
    vertical rate of the ranges (``rate_deadband`` m/s: :meth:`_rate`); the gate grows by
    ``max_climb`` times the time no range came beyond the sonar's ``period`` (s), to
    ``max_gate`` (m) (:meth:`_fuse`): a descent at 1 m/s that missed a range is past a
    fixed gate for good."""

    def __init__(self, z0, *, baro_noise, sonar_noise, q_z, baro_gate, z_min, z_max,
                 reanchor_after, q_bias=1e-5, gate=0.2, sonar_offset=0.07, init_samples=10,
                 edge=0.05, edge_dt=0.3, max_climb=1.0, max_gate=0.5, period=0.1,
                 rate_deadband=0.1, step_rate=0.5):
        self.z0 = float(z0)
        self.baro_gate, self.z_min, self.z_max = baro_gate, z_min, z_max
        self.reanchor_after = int(reanchor_after)
        self.rejected = 0          # barometer readings dropped as impossible
        self.init_samples = int(init_samples)
        self.rb, self.rs = baro_noise ** 2, sonar_noise ** 2
        self.q_z, self.q_b = q_z, q_bias
        self.gate = gate
        self.sonar_offset = sonar_offset
        self.edge, self.edge_dt = float(edge), float(edge_dt)
        self.max_climb, self.max_gate = float(max_climb), float(max_gate)
        self.period = float(period)
        self.rate_deadband = float(rate_deadband)
        self.step_rate = float(step_rate)
        self.edges = 0             # edges onto a top the sonar crossed
        self.reset()

    def reset(self):
        self.x = None               # (z, bias)
        self.P = None
        self.t = None
        self._init = []             # first readings, averaged into the start bias
        self._outliers = 0          # gated barometer readings in a row
        self._last = None           # (t, z) of the last valid sonar range
        self._heard = None          # the stamp of the last range, valid or not
        self._unseen = 0.0          # s without one since the last range fused or on a top
        self.on_top = False         # the sonar's ray is on a top, not the floor
        self.rate = 0.0             # m/s: the vehicle's vertical rate from the ranges
        self._changes = collections.deque(maxlen=3)   # m/s: the last changes on a surface
        self._advanced = 0.0        # m: z moved on at the rate since the last range

    @property
    def z(self):
        return self.z0 if self.x is None else float(self.x[0])

    @property
    def variance(self):
        return 1.0 if self.P is None else float(self.P[0, 0])

    def _predict(self, t):
        """The state at ``t``: z moved on by the sonar's vertical rate while its ranges
        come (the last within ``edge_dt``; a random walk alone lags a 1 m/s descent by
        0.15 m, past the gate), its variance grown."""
        if self.t is not None and t > self.t:
            dt = t - self.t
            if self._last is not None and t - self._last[0] <= self.edge_dt:
                self.x[0] += self.rate * dt
                self._advanced += self.rate * dt
            self.P = self.P + np.diag([self.q_z * dt, self.q_b * dt])
        self.t = t if self.t is None else max(self.t, t)

    def _update(self, H, y, R):
        S = H @ self.P @ H + R
        K = self.P @ H / S
        self.x = self.x + K * y
        self.P = (np.eye(2) - np.outer(K, H)) @ self.P

    def baro(self, t, z_baro):
        """Take a barometer reading (m) at time ``t`` (s); False when it was dropped (not
        finite, out of the plausible range, or beyond the innovation gate)."""
        if not math.isfinite(z_baro) or not self.z_min <= z_baro <= self.z_max:
            self.rejected += 1
            return False
        if self.x is None:
            # the vehicle is at z0 when it starts: the bias is the mean start reading - z0
            self._init.append(z_baro)
            if len(self._init) >= self.init_samples:
                n = len(self._init)
                self.x = np.array([self.z0, float(np.mean(self._init)) - self.z0])
                self.P = np.diag([1e-4, self.rb / n])
                self.t = t
            return True
        self._predict(t)
        H = np.array([1.0, 1.0])
        y = z_baro - (self.x[0] + self.x[1])
        if abs(y) > self.baro_gate + 5.0 * math.sqrt(H @ self.P @ H + self.rb):
            self._outliers += 1
            self.rejected += 1
            if self._outliers >= self.reanchor_after:
                self.x[1] = z_baro - self.x[0]        # the barometer jumped: new bias
                self._outliers = 0
            return False
        self._outliers = 0
        self._update(H, y, self.rb)
        return True

    def sonar(self, t, r, tilt_cos=1.0, r_min=0.03, r_max=3.0):
        """Take a sonar range (m): used when in range, off the floor and within the gate of
        the estimate. Each range is compared with the last (within ``edge_dt`` s) moved on
        by the vehicle's vertical rate (:attr:`rate`): shorter by more than ``edge`` m plus
        ``max_climb`` times the time between (and off the last range alone by as much) is
        an edge onto a top (the target's, a table's), and until one longer by as much (off
        it) or a gap of ``edge_dt`` the ranges are the top's (:attr:`on_top`), not fused.
        The rate comes from the changes between ranges on one surface (no edge between
        them), robust to a step between two parts of a top (:meth:`_rate`); between ranges
        z moves on at it, and on a top each range's change that is within ``step_rate``
        m/s of it (not a step) takes the place of what the rate moved z by. The gate grows
        with what the estimate may have missed since the last range fused or on a top (a
        range missed or dropped: :meth:`_fuse`) while the ranges come without a gap of
        ``edge_dt``; after such a gap the fixed gate alone decides. A floor's range beyond
        the gate zeroes the rate (the floor and the motion disagree: a stop the rate has
        not seen yet must not carry z on)."""
        heard, self._heard = self._heard, t if self._heard is None else max(self._heard, t)
        if heard is not None:            # time no range came at all (missed, dropped)
            self._unseen += max(0.0, t - heard - self.period)
        if self.x is None or not math.isfinite(r) or not r_min < r < r_max:
            return False                 # out of range: the barometer has z
        z_s = r * tilt_cos + self.sonar_offset
        last = self._last
        if last is not None and t <= last[0]:
            return False                                 # not after the last: nothing new
        self._last = (t, z_s)
        chain = last is not None and t - last[0] <= self.edge_dt
        if not chain:
            self.on_top = False
            self._changes.clear()
            self.rate, self._advanced = 0.0, 0.0
            return self._fuse(t, z_s, chain)
        dt = t - last[0]
        jump = self.edge + self.max_climb * dt
        # an edge: a jump both off the last range and off the vehicle's own motion since
        d = z_s - (last[1] + self.rate * dt)
        if abs(z_s - last[1]) <= jump or abs(d) <= jump:     # one surface: a change of z
            d, change = 0.0, (z_s - last[1]) / dt
            if self.on_top and abs(change - self.rate) <= self.step_rate:
                # the ranges' change, not the rate's, carries z across the top: their
                # noise telescopes, and the rate's lag is not integrated
                self._predict(t)
                self.x[0] += (z_s - last[1]) - self._advanced
            self._changes.append(change)
            self.rate = self._rate()
        self._advanced = 0.0
        if self.on_top:
            if d <= jump:
                self._seen()                      # still on the top: z carried across it
                return False
            self.on_top = False                   # off it
        elif d < -jump:
            self.on_top = True                    # onto a top
            self.edges += 1
            self._seen()
            return False
        return self._fuse(t, z_s, chain)

    def _seen(self):
        """A range fused, or on a top (z moved on by it): nothing unseen since."""
        self._unseen = 0.0

    def _rate(self):
        """m/s: the vertical rate from the last changes between ranges on one surface: the
        mean of the last two when they agree within ``rate_deadband`` (a step between two
        parts of a top is one change off the others), else the median of the last three;
        zero below ``rate_deadband``."""
        c = list(self._changes)
        if len(c) >= 2 and abs(c[-1] - c[-2]) <= self.rate_deadband:
            rate = 0.5 * (c[-1] + c[-2])
        elif len(c) == 3:
            rate = float(np.median(c))
        else:
            rate = 0.0
        return rate if abs(rate) >= self.rate_deadband else 0.0

    def _fuse(self, t, z_s, chain):
        """Fuse the floor's range ``z_s`` (m) at ``t`` when within the gate, grown (with
        ``chain``: no gap before it) by what the estimate may have missed since the last
        range fused or on a top: ``max_climb`` times the time no range came at all (missed,
        dropped; not out of range: the barometer carries z there), to ``max_gate``. Not
        with the time alone: ranges that came and sat off the estimate are a surface, not
        a motion (the target's top between ranges off a shelf's edge, taken after 0.2 s by
        a gate grown with the time since the last fused range: z 0.35 m low for seconds)."""
        self._predict(t)
        y = z_s - self.x[0]
        grown = self.max_climb * self._unseen if chain else 0.0
        if abs(y) > min(self.gate + grown, self.max_gate):
            self._changes.clear()         # the floor and the motion disagree: no rate
            self.rate = 0.0
            return False
        self._seen()
        self._update(np.array([1.0, 0.0]), y, self.rs)
        return True
