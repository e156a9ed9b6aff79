"""Altitude from the barometer (biased, drifting) fused with the sonar when it sees the
floor: a Kalman filter on (z, vz, baro_bias, surface), z at constant velocity driven by
white acceleration noise, the sonar measuring z above the surface under it (0: the floor).

Why the velocity: a vehicle that climbs and descends at up to 1 m/s (the follower's
``max_vz``) is a ramp to the filter. A random-walk z lags a ramp, and a sonar reading beyond
the gate of a lagging estimate is dropped, so the lag grows on the slow barometer alone;
then a range off the top of the target under the camera (0.4 m above the floor) falls within
the gate and the estimate locks onto it, 0.4 m low, for the rest of the run (2 of 4 runs of
``demo_live_search.test``). At constant velocity the prediction follows the ramp and the
floor stays within the gate.

Why the surface: the tracker flies over the target, and the sonar's ray hits the target's
top most of the time it tracks (400 of 413 ranges in that test). A jump between two ranges
0.1 s apart beyond what the vehicle can climb is an edge: the surface is set to what keeps
z continuous there (correlated with z, so the ranges on the top tell z's motion, not its
level, and the barometer corrects both), and it is 0 again when a range fits the floor.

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
    P.nonneg('altitude_accel_psd', 0.2, 'white vertical acceleration of the filter\'s '
             'altitude (spectral density); 0: no vertical velocity in the filter', 'm²/s³'),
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
                          q_z=p.altitude_q, q_a=p.altitude_accel_psd, baro_gate=p.baro_gate,
                          z_min=p.baro_min, z_max=p.baro_max,
                          reanchor_after=p.baro_reanchor_after, **fixed)


class AltitudeFilter(object):
    """z (m) in map, state (z, vz, bias, surface) in (m, m/s, m, m). ``z0`` initial
    altitude, at rest; noise sigmas in m; ``q_z`` (m^2/s) random walk of z, ``q_a``
    (m^2/s^3) its white acceleration (0: vz stays 0), ``q_bias`` (m^2/s) random walk of the
    bias; ``gate`` (m) sonar consistency gate about the predicted z above the surface;
    ``edge_dt`` (s) how soon after a fused range a jump is an edge (see :meth:`sonar`);
    ``vz_hold`` (s) how long after the last fused range vz is kept: the barometer alone
    (10 cm of noise) would make it wander, so then vz is 0 and z a random walk."""

    def __init__(self, z0, *, baro_noise, sonar_noise, q_z, q_a, baro_gate, z_min, z_max,
                 reanchor_after, q_bias=1e-5, gate=0.2, sonar_offset=0.07, init_samples=10,
                 edge_dt=0.3, vz_hold=1.0):
        self.z0 = float(z0)
        self.baro_gate, self.z_min, self.z_max = baro_gate, z_min, z_max
        self.reanchor_after = int(reanchor_after)
        self.rejected = 0          # barometer readings dropped as impossible
        self.init_samples = int(init_samples)
        self.rb, self.rs = baro_noise ** 2, sonar_noise ** 2
        self.q_z, self.q_a, self.q_b = q_z, q_a, q_bias
        self.gate = gate
        self.sonar_offset = sonar_offset
        self.edge_dt, self.vz_hold = float(edge_dt), float(vz_hold)
        self.edges = 0             # the surface's edges the sonar crossed
        self.reset()

    def reset(self):
        self.x = None               # (z, vz, bias, surface)
        self.P = None
        self.t = None
        self._init = []             # first readings, averaged into the start bias
        self._outliers = 0          # gated barometer readings in a row
        self._sonar_t = None        # the last fused (or edge) sonar range's time

    @property
    def z(self):
        return self.z0 if self.x is None else float(self.x[0])

    @property
    def variance(self):
        return 1.0 if self.P is None else float(self.P[0, 0])

    @property
    def surface(self):
        """Height (m) above the floor of what the sonar sees: 0 the floor."""
        return 0.0 if self.x is None else float(self.x[3])

    @property
    def vz(self):
        """Vertical velocity (m/s), 0 before the first barometer readings."""
        return 0.0 if self.x is None else float(self.x[1])

    def _predict(self, t):
        """Propagate to ``t`` (s); a reading older than the state is fused at the state's
        time (readings arrive within a few ms of one another)."""
        if self.t is not None and t > self.t:
            dt = t - self.t
            F = np.eye(4)
            F[0, 1] = dt
            q = self.q_a
            Q = np.zeros((4, 4))
            Q[:2, :2] = [[q * dt ** 3 / 3, q * dt ** 2 / 2], [q * dt ** 2 / 2, q * dt]]
            Q[0, 0] += self.q_z * dt
            Q[2, 2] = self.q_b * dt
            if self.q_a > 0 and (self._sonar_t is None or t - self._sonar_t > self.vz_hold):
                self._pin_vz()      # no sonar: the barometer alone cannot tell vz
                Q[:2, :2] = [[self.q_z * dt, 0.0], [0.0, 0.0]]
            self.x = F @ self.x
            self.P = F @ self.P @ F.T + Q
        self.t = t if self.t is None else max(self.t, t)

    def _update(self, H, y, R):
        S = H @ self.P @ H + R
        K = self.P @ H / S
        self.x = self.x + K * y
        self.P = (np.eye(4) - np.outer(K, H)) @ self.P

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
                self.x = np.array([self.z0, 0.0, float(np.mean(self._init)) - self.z0, 0.0])
                self.P = np.diag([1e-4, 0.0, self.rb / n, 0.0])
                self.t = t
            return True
        self._predict(t)
        H = np.array([1.0, 0.0, 1.0, 0.0])
        y = z_baro - (self.x[0] + self.x[2])
        if abs(y) > self.baro_gate + 5.0 * math.sqrt(H @ self.P @ H + self.rb):
            self._outliers += 1
            self.rejected += 1
            if self._outliers >= self.reanchor_after:
                self.x[2] = z_baro - self.x[0]        # the barometer jumped: new bias
                self._outliers = 0
            return False
        self._outliers = 0
        self._update(H, y, self.rb)
        return True

    def sonar(self, t, r, tilt_cos=1.0, r_min=0.03, r_max=3.0):
        """Take a sonar range (m) at ``t`` (s); True when fused. It measures z above the
        surface under it (:attr:`surface`, m above the floor), fused when in range and
        within the gate of the predicted z. Beyond the gate:

        - back on the floor: a range that fits the floor (surface 0) puts the surface
          back to 0 and is fused;
        - an edge: a jump beyond the gate within ``edge_dt`` s of a fused range cannot be
          the vehicle's own motion (1 m/s moves it 0.1 m between two ranges), so the range
          is off a top (the target's, a table's): the surface becomes what makes this range
          fit the predicted z (its error that of the prediction), and later ranges are
          fused above it;
        - anything else (an outlier, a range after a long gap that fits neither) is
          dropped."""
        if self.x is None or not math.isfinite(r) or not r_min < r < r_max:
            return False
        z_s = r * tilt_cos + self.sonar_offset
        self._predict(t)
        y = z_s + self.x[3] - self.x[0]
        if abs(y) > self.gate:
            if self.x[3] != 0.0 and abs(z_s - self.x[0]) <= self.gate:
                self._on_floor()                    # back on the floor
                y = z_s - self.x[0]
            else:
                if self._sonar_t is not None and t - self._sonar_t <= self.edge_dt:
                    self._on_top(z_s)               # an edge: onto a top, or off one
                    self._sonar_t = t
                return False
        self._sonar_t = t
        self._update(np.array([1.0, 0.0, 0.0, -1.0]), y, self.rs)
        return True

    def _pin_vz(self):
        self.x[1] = 0.0
        self.P[1, :] = 0.0
        self.P[:, 1] = 0.0

    def _on_floor(self):
        self.x[3] = 0.0
        self.P[3, :] = 0.0
        self.P[:, 3] = 0.0

    def _on_top(self, z_s):
        """The surface from a range ``z_s`` (m, above it) at the predicted z: its error is
        z's error plus the range's noise, correlated with z as z is with everything."""
        self.edges += 1
        self.x[3] = self.x[0] - z_s
        self.P[3, :] = self.P[0, :]
        self.P[:, 3] = self.P[:, 0]
        self.P[3, 3] = self.P[0, 0] + self.rs
