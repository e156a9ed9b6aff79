"""What the evaluator records while a run goes, ROS-free: per series (the tracker's and
the target's ground truth, the pose estimate, the target estimates) its samples, in order,
with a gate for what cannot be true. Metres in map (= world), seconds of sim time.

Flat arrays of doubles (t, x, y, z per sample; x, y, z, w per quaternion): 32 bytes a
sample, where lists of tuples took about 190 (30 minutes of 100 Hz ground truth are
360 000 samples).
"""
import threading
from array import array

import numpy as np

from vision_tracking import params as P

#: the series kept, and those with an orientation
SERIES = ('tracker', 'target', 'estimate', 'target_estimates')
ORIENTED = ('tracker', 'target', 'estimate')

SCHEMA = P.Schema('recorder', [
    P.pos('max_abs_position', 1000.0, 'a position farther than this from the origin cannot be '
          'true: dropped', 'm'),
])


class Recorder(object):
    """``add(who, t, pos, quat)`` keeps a sample of series ``who`` (None when kept, else
    why not); ``arrays()`` -> ({who: (N, 4) t, x, y, z}, {who: (N, 4) quaternions});
    thread-safe. The stamps' order is the caller's gate (Health.fresh)."""

    def __init__(self, max_abs_position):
        self.max_abs = float(max_abs_position)
        self.lock = threading.Lock()
        self.rows = {k: array('d') for k in SERIES}
        self.quats = {k: array('d') for k in ORIENTED}

    def check(self, pos):
        """None, or why ``pos`` (3,) m cannot be true."""
        if float(np.max(np.abs(pos))) > self.max_abs:
            return 'farther than %g m from the origin' % self.max_abs
        return None

    def add(self, who, t, pos, quat=None):
        with self.lock:
            self.rows[who].extend((t, pos[0], pos[1], pos[2]))
            if quat is not None:
                self.quats[who].extend(quat)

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
