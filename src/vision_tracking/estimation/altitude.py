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
z 0.5-0.8 m high and the tracker fell to 1.0 m (the search test, 2 runs of 3). Now the
jump at an edge is the top's height, and the top's ranges are fused with it added: z
follows the sonar over the target as over the floor. And the gate grows with the time since the last fused range: at 1 m/s one
missed range left the estimate 0.16 m behind and the next beyond a fixed 0.2 m gate, and
from there it fell behind on the barometer alone (0.6 m in another search run).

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
    ranges) a jump must be for the second to be off something else (a top's height is
    known to ``top_noise`` m, added to the sonar's); the gate grows by
    ``max_climb`` times the time since the last fused range beyond the sonar's ``period``
    (s), to ``max_gate`` (m): a descent at 1 m/s that missed a range is past a fixed gate
    for good."""

    def __init__(self, z0, *, baro_noise, sonar_noise, q_z, baro_gate, z_min, z_max,
                 reanchor_after, q_bias=1e-5, gate=0.2, sonar_offset=0.07, init_samples=10,
                 edge=0.05, edge_dt=0.3, max_climb=1.0, max_gate=0.5, period=0.1,
                 top_noise=0.02):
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
        self.top_noise = float(top_noise)
        self.edges = 0             # edges onto a top the sonar crossed
        self.reset()

    def reset(self):
        self.x = None               # (z, bias)
        self.P = None
        self.t = None
        self._init = []             # first readings, averaged into the start bias
        self._outliers = 0          # gated barometer readings in a row
        self._last = None           # (t, z) of the last valid sonar range
        self._fused_t = None        # the last range fused: not missed
        self.top = 0.0              # m: the height above the floor of what the ray hits
        self.rate = 0.0             # m/s: the vertical rate of the ranges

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
        """Take a sonar range (m): used when in range and within the gate of the estimate,
        as the height above the floor of what the ray hits plus that surface's height.
        Each range is compared with the last (within ``edge_dt`` s) moved on by the
        vehicle's vertical rate from the ranges before: off by more than ``edge`` m plus
        ``max_climb`` times the time between, the ray has crossed an edge, and the jump is
        the surface's change of height (onto the target's or a table's top: it rises by
        the jump; off it: back to the floor, within ``edge``). The ranges on a top are
        fused with its height added (:attr:`top`; :attr:`on_top`): z follows them, not
        the barometer alone, through a descent while the tracker is over the target. The
        gate grows with the time since the last range fused beyond one ``period`` while
        the ranges come without a gap (a range missed or dropped); after a gap the surface
        is taken for the floor and the fixed gate alone decides."""
        if self.x is None or not math.isfinite(r) or not r_min < r < r_max:
            return False
        z_s = r * tilt_cos + self.sonar_offset
        last = self._last
        if last is not None and t <= last[0]:
            return False                                 # not after the last: nothing new
        self._last = (t, z_s)
        chain = last is not None and t - last[0] <= self.edge_dt
        if chain:
            dt = t - last[0]
            d = z_s - (last[1] + self.rate * dt)         # off the vehicle's own motion
            if abs(d) > self.edge + self.max_climb * dt:
                self.top -= d                            # a short range: the surface rose
                if abs(self.top) <= self.edge:
                    self.top = 0.0                       # back on the floor
                self.edges += d < 0
            else:
                self.rate += 0.7 * ((z_s - last[1]) / dt - self.rate)
        else:
            self.top, self.rate = 0.0, 0.0
        self._predict(t)
        y = z_s + self.top - self.x[0]
        missed = t - self._fused_t - self.period if chain and self._fused_t is not None \
            else 0.0
        if abs(y) > min(self.gate + self.max_climb * max(missed, 0.0), self.max_gate):
            return False
        self._fused_t = t
        self._update(np.array([1.0, 0.0]), y, self.rs + (self.top_noise ** 2 if self.top
                                                           else 0.0))
        return True

    @property
    def on_top(self):
        """The sonar's ray is on a top (a surface :attr:`top` m above the floor)."""
        return self.top != 0.0
