"""An occupancy grid from the scan matcher's keyframes, as hector_mapping's ``map``.

Each keyframe's points (in ``map``) are cast from the lidar's position: the area the beams
sweep is seen free, the cells at their ends occupied (log-odds, clamped). ``values()`` is
nav_msgs/OccupancyGrid's data: -1 unknown, 0 free, 100 occupied, row-major from the
grid's origin (its lower left corner in ``map``), x along a row. Metres, cells.
"""
import math

# at import (the node's start), not at the first cast: cv2 takes 0.5-1.7 s to import and
# holds the interpreter meanwhile; imported at the first cast, the scan matcher froze that
# long at its grid's first period (2 s into every run), its IMU samples were lost, its
# scans not matched, and it relocalized
import cv2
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
        """A keyframe: beams from ``origin`` (x, y) m to ``points`` (N, 2) m in map, in beam
        order. The polygons they sweep (origin, then the points in turn, cut where the
        range jumps), a cell in from their edges, and the beams at the cuts are seen free,
        the points' cells occupied. cv2 draws it (about a millisecond for 1081 beams)."""
        pts = np.asarray(points, float).reshape(-1, 2)
        if len(pts) < 2 or not np.all(np.isfinite(pts)) or \
                not all(math.isfinite(v) for v in origin):
            return
        xy = np.vstack([np.asarray(origin, float)[None, :], pts])
        px = (xy - self.origin) / self.resolution              # cell units (col, row)
        lo = np.maximum(np.floor(px.min(axis=0)).astype(int) - 1, 0)
        hi = np.minimum(np.ceil(px.max(axis=0)).astype(int) + 2, self.n)
        if np.any(hi <= lo):
            return
        shape = (hi[1] - lo[1], hi[0] - lo[0])
        free = np.zeros(shape, np.uint8)
        q = px - lo                                               # cells, in the crop
        o, ends = q[0], q[1:]
        r = np.hypot(*(ends - o).T)
        # the sweep between two neighbouring beams is seen only where their ranges agree
        # (else the corner between a near and a far return, behind the near one's edge)
        jump = np.abs(np.diff(r)) > np.maximum(2.0, 0.05 * r[:-1])
        cuts = np.flatnonzero(jump) + 1
        polys = [np.round(np.vstack([o, run]) * 16).astype(np.int32)   # 4 bits of sub-cell
                 for run in np.split(ends, cuts) if len(run) >= 2]
        cv2.fillPoly(free, polys, 1, lineType=cv2.LINE_8, shift=4)
        # a cell in from its edge: the cells the walls' faces cut are not seen free
        free = cv2.erode(free, np.ones((3, 3), np.uint8))
        # the beams at the cuts: free along them up to 1.5 cells short of their ends
        for i in np.unique(np.concatenate([cuts - 1, cuts])):
            d = ends[i] - o
            k = max(0.0, 1.0 - 1.5 / max(r[i], 1e-9))
            a, b = np.round(o * 16).astype(int), np.round((o + k * d) * 16).astype(int)
            cv2.line(free, (int(a[0]), int(a[1])), (int(b[0]), int(b[1])), 1, 1,
                     cv2.LINE_8, 4)
        hit = np.zeros(shape, bool)
        c = np.floor(px[1:] - lo).astype(int)
        ok = (c[:, 0] >= 0) & (c[:, 0] < shape[1]) & (c[:, 1] >= 0) & (c[:, 1] < shape[0])
        hit[c[ok, 1], c[ok, 0]] = True
        view = self.logodds[lo[1]:hi[1], lo[0]:hi[0]]
        view[(free > 0) & ~hit] += MISS
        view[hit] += HIT
        np.clip(view, -LIMIT, LIMIT, out=view)
        self.inserts += 1

    def values(self):
        """(n * n,) int8: -1 unknown, 0 free, 100 occupied, row-major."""
        out = np.full(self.logodds.shape, -1, np.int8)
        out[self.logodds < FREE] = 0
        out[self.logodds > OCCUPIED] = 100
        return out.reshape(-1)


class GridMaker(object):
    """The scan matcher's keyframes into an :class:`OccupancyGrid`, lazily: a keyframe
    (``keyframe(pose, points, mount)``) is cast only when the grid is wanted
    (``update(subscribers)``), so that nobody listening costs nothing."""

    def __init__(self, resolution, size, center):
        self.grid = OccupancyGrid(resolution, size, center)
        self.pending = []                # (lidar xy, points (N, 2)) not cast yet
        self.subscribers = 0             # the subscribers when it was last published

    def reset(self):
        self.grid.reset()
        self.pending = []

    def keyframe(self, pose, points, mount=None):
        """A keyframe at ``pose`` (x, y, yaw) m, rad in map, ``points`` (N, 2) in map,
        seen from the lidar at ``mount`` (x, y) m in the base frame (None: the base)."""
        off = np.zeros(2) if mount is None else np.asarray(mount, float)[:2]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        lidar = (pose[0] + c * off[0] - s * off[1], pose[1] + s * off[0] + c * off[1])
        self.pending.append((lidar, points))

    def take(self):
        """The keyframes not cast yet (to be passed to ``update``), forgotten here."""
        pending, self.pending = self.pending, []
        return pending

    def update(self, subscribers, pending):
        """Cast ``pending`` (``take()``'s); True when the grid should be published to
        ``subscribers`` (it changed, or somebody new listens)."""
        for origin, pts in pending:
            self.grid.insert(origin, pts)
        fresh = bool(subscribers) and self.grid.inserts and \
            (pending or subscribers != self.subscribers)
        self.subscribers = subscribers
        return bool(fresh)
