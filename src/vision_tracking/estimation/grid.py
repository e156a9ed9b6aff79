"""An occupancy grid from the scan matcher's keyframes, as hector_mapping's ``map``.

Each keyframe's points (in ``map``) are cast from the lidar's position: the cells along a
beam are seen free, the cell at its end occupied (log-odds, clamped). ``values()`` is
nav_msgs/OccupancyGrid's data: -1 unknown, 0 free, 100 occupied, row-major from the
grid's origin (its lower left corner in ``map``), x along a row. Metres, cells.
"""
import math

import numpy as np

from vision_tracking import params as P

SCHEMA = P.Schema('grid', [
    P.pos('grid_resolution', 0.05, "the occupancy grid's cell size (hector_mapping's "
          'map_resolution)', 'm'),
    P.pos('grid_size', 40.0, "the grid's side, centred on the initial pose", 'm'),
    P.nonneg('grid_period', 2.0, 'period of map and map_metadata (latched; 0: never)', 's'),
])

HIT, MISS, LIMIT = 0.85, -0.4, 5.0      # log-odds of a hit, a pass-through, the clamp
OCCUPIED, FREE = 0.0, 0.0               # log-odds above / below which a cell is said so


class OccupancyGrid(object):
    """``resolution`` m cells, ``size`` m square, centred on ``center`` (x, y) m."""

    def __init__(self, resolution, size, center=(0.0, 0.0)):
        self.resolution = float(resolution)
        self.n = int(math.ceil(size / self.resolution))
        self.origin = (float(center[0]) - self.n * self.resolution / 2,
                       float(center[1]) - self.n * self.resolution / 2)
        self.reset()

    def reset(self):
        self.logodds = np.zeros((self.n, self.n), np.float32)   # [row = y, column = x]
        self.inserts = 0

    def cells(self, xy):
        """(N, 2) int column, row of points ``xy`` (N, 2) m; -1 rows for those outside."""
        c = np.floor((np.asarray(xy, float) - self.origin) / self.resolution).astype(np.int64)
        c[~np.all((c >= 0) & (c < self.n), axis=1)] = -1
        return c

    def insert(self, origin, points):
        """A keyframe: beams from ``origin`` (x, y) m to ``points`` (N, 2) m in map."""
        pts = np.asarray(points, float).reshape(-1, 2)
        if not len(pts) or not np.all(np.isfinite(pts)) or \
                not all(math.isfinite(v) for v in origin):
            return
        o = np.asarray(origin, float)
        d = pts - o
        length = np.hypot(d[:, 0], d[:, 1])
        step = self.resolution / 2
        n = np.maximum((length / step).astype(np.int64), 1)
        # samples along each beam, short of its end cell by one cell
        ray = np.repeat(np.arange(len(pts)), n)
        k = np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
        f = k / np.repeat(n, n)
        free_xy = o + d[ray] * f[:, None]
        keep = np.repeat(length, n) * (1 - f) > self.resolution
        free = self._unique(self.cells(free_xy[keep]))
        hit = self._unique(self.cells(pts))
        if len(free):
            self.logodds[free[:, 1], free[:, 0]] += MISS
        if len(hit):
            self.logodds[hit[:, 1], hit[:, 0]] += HIT - (MISS if len(free) else 0.0) * \
                self._in(hit, free)
        np.clip(self.logodds, -LIMIT, LIMIT, out=self.logodds)
        self.inserts += 1

    @staticmethod
    def _unique(c):
        c = c[c[:, 0] >= 0]
        return np.unique(c, axis=0) if len(c) else c

    @staticmethod
    def _in(a, b):
        """1.0 for each row of ``a`` that is also in ``b`` (the free pass undone), else 0."""
        if not len(b):
            return np.zeros(len(a), np.float32)
        key = lambda c: c[:, 0] * 1000003 + c[:, 1]   # noqa: E731
        return np.isin(key(a), key(b)).astype(np.float32)

    def values(self):
        """(n * n,) int8: -1 unknown, 0 free, 100 occupied, row-major."""
        out = np.full(self.logodds.shape, -1, np.int8)
        out[self.logodds < FREE] = 0
        out[self.logodds > OCCUPIED] = 100
        return out.reshape(-1)
