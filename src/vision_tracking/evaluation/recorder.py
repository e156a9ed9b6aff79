"""What the evaluator records while a run goes, ROS-free: per series (the tracker's and
the target's ground truth, the pose estimate, the target estimates) its samples, in order,
with a gate for what cannot be true. Metres in map (= world), seconds of sim time.

Flat arrays of doubles (t, x, y, z per sample; x, y, z, w per quaternion): 32 bytes a
sample, where lists of tuples took about 190 (30 minutes of 100 Hz ground truth are
360 000 samples).
"""
import math
import threading
import time
from array import array

import numpy as np

from vision_tracking import params as P

#: the series kept, and those with an orientation
SERIES = ('tracker', 'target', 'estimate', 'target_estimates')
ORIENTED = ('tracker', 'target', 'estimate')

#: the series that are the pipeline's outputs, and their names in the lag figures
LAGGED = {'estimate': 'pose', 'target_estimates': 'target_position'}

SCHEMA = P.Schema('recorder', [
    P.pos('max_abs_position', 1000.0, 'a position farther than this from the origin cannot be '
          'true: dropped', 'm'),
])


class Recorder(object):
    """``add(who, t, pos, quat)`` keeps a sample of series ``who`` (None when kept, else
    why not); ``arrays()`` -> ({who: (N, 4) t, x, y, z}, {who: (N, 4) quaternions});
    thread-safe. The stamps' order is the caller's gate (Health.fresh)."""

    def __init__(self, max_abs_position, extra=()):
        """``extra``: more series to keep (positions only: the look-alikes' ground truth)."""
        self.max_abs = float(max_abs_position)
        self.lock = threading.Lock()
        self.rows = {k: array('d') for k in SERIES + tuple(extra)}
        self.quats = {k: array('d') for k in ORIENTED}
        self.lags = Lags()

    def check(self, pos):
        """None, or why ``pos`` (3,) m cannot be true."""
        if float(np.max(np.abs(pos))) > self.max_abs:
            return 'farther than %g m from the origin' % self.max_abs
        return None

    def add(self, who, t, pos, quat=None, now=None):
        """``now``: the clock (s) at its arrival: how late the pipeline's outputs (pose,
        target_position) come is counted (:attr:`lags`)."""
        with self.lock:
            self.rows[who].extend((t, pos[0], pos[1], pos[2]))
            if quat is not None and who in self.quats:
                self.quats[who].extend(quat)
        if now is not None and who in LAGGED:
            self.lags.add(LAGGED[who], now - t)

    def run_metrics(self, m, wall0, sim_span, timed_out, pacing):
        """What the run's metrics ``m`` (:func:`evaluate`'s) gain at its end: the wall time
        from ``wall0`` (time.time() when the clock was first seen run; None: 0), the
        real-time factor over ``sim_span`` s, ``completed`` (not ``timed_out``), ``success``
        only if completed, and :func:`pacing_metrics` (``pacing``: the simulator's report)."""
        wall = float(time.time() - wall0) if wall0 is not None else 0.0
        out = {'wall_duration_s': wall, 'completed': not timed_out,
               'success': bool(m['success'] and not timed_out),
               'real_time_factor': sim_span / max(wall, 1e-9)}
        out.update(pacing_metrics(self.lags, pacing))
        return out

    def distance(self, who, to='target'):
        """xy distance (m) of the latest ``who`` sample to the latest ``to`` one (or None)."""
        with self.lock:
            a, b = self.rows[who], self.rows[to]
            if not a or not b:
                return None
            return float(np.hypot(a[-3] - b[-3], a[-2] - b[-2]))

    def last_stamp(self, who):
        """The latest stamp (s) of series ``who``, 0 when it has none."""
        with self.lock:
            rows = self.rows[who]
            return rows[-4] if rows else 0.0

    def counts(self):
        return {k: len(v) // 4 for k, v in self.rows.items()}

    def arrays(self):
        with self.lock:
            return ({k: np.frombuffer(v, dtype=float).reshape(-1, 4).copy()
                     for k, v in self.rows.items()},
                    {k: np.frombuffer(v, dtype=float).reshape(-1, 4).copy()
                     for k, v in self.quats.items()})


class Lags(object):
    """How late each stream's messages reach the evaluator: its clock at arrival minus the
    message's stamp (s of sim time; earlier than the clock counts as 0: /clock comes at
    50 Hz and may trail a fresh stamp). Kept as a histogram of 1 ms bins up to ``top`` s
    (later ones in the last bin, the true maximum kept beside it): the same memory on a
    run of any length. ``add(stream, lag)``; ``figures()`` -> {stream: (p50, p95, max)}."""

    BIN = 0.001

    def __init__(self, top=5.0):
        self.n = int(round(top / self.BIN))
        self.hist, self.max = {}, {}
        self.lock = threading.Lock()

    def add(self, stream, lag):
        lag = float(lag)
        if not math.isfinite(lag):                  # nothing to count
            return
        lag = max(0.0, lag)
        with self.lock:
            h = self.hist.get(stream)
            if h is None:
                h = self.hist[stream] = np.zeros(self.n + 1, dtype=np.int64)
            h[min(int(lag / self.BIN), self.n)] += 1
            self.max[stream] = max(self.max.get(stream, 0.0), lag)

    def figures(self):
        out = {}
        with self.lock:
            for stream, h in self.hist.items():
                c = np.cumsum(h)
                p50, p95 = ((np.searchsorted(c, q * c[-1]) + 0.5) * self.BIN
                            for q in (0.5, 0.95))
                out[stream] = (min(float(p50), self.max[stream]),
                               min(float(p95), self.max[stream]), self.max[stream])
        return out


def pacing_metrics(lags, pacing):
    """The run's pacing figures for metrics.json: per stream of ``lags`` (a :class:`Lags`)
    ``<stream>_lag_p50_s``, ``_p95_s``, ``_max_s``; and ``clock_held_share``, the share
    of the wall time the simulator held its clock for the pipeline (``pacing``: the
    simulator's {'wall_s', 'held_s'} report, or None off the testbed: NaN)."""
    m = {}
    for stream, (p50, p95, top) in lags.figures().items():
        m.update({stream + '_lag_p50_s': p50, stream + '_lag_p95_s': p95,
                  stream + '_lag_max_s': top})
    try:
        m['clock_held_share'] = float(pacing['held_s']) / float(pacing['wall_s'])
    except (TypeError, KeyError, ValueError, ZeroDivisionError):
        m['clock_held_share'] = float('nan')
    return m
