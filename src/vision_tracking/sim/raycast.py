"""Rays against the world's own geometry, in numpy: the worlds are boxes (a yaw each) on a
ground plane, the vehicles' collision shapes are boxes too, so a lidar's beams need no
physics engine. One scan of 1081 beams against the indoor world's 22 boxes is one
vectorised slab test, several times cheaper than PyBullet's ``rayTestBatch`` of the same
beams (``make bench``); the ranges agree with it to well under the lidar's noise
(``test/unit/test_raycast.py``).

Frames: world (REP-103), m. Rays start at ``origin`` (3,) along unit ``dirs`` (M, 3).
"""
import numpy as np


def _slab(o, d, half):
    """Entry distance (B, M) of rays into boxes, in each box's frame: ``o`` (B, 3) the
    origin, ``d`` (B, M, 3) the directions, ``half`` (B, 3) the half extents; inf where a
    ray misses a box (or starts inside it, as Bullet, which reports no hit there)."""
    with np.errstate(divide='ignore', invalid='ignore'):
        inv = 1.0 / d
        t1 = (-half[:, None, :] - o[:, None, :]) * inv
        t2 = (half[:, None, :] - o[:, None, :]) * inv
    # a direction parallel to a slab: inside it the slab does not bound the ray (-inf, inf),
    # outside it misses (nan -> no hit)
    par = d == 0.0
    if par.any():
        inside = np.abs(o[:, None, :]) <= half[:, None, :]
        inside = np.broadcast_to(inside, d.shape)
        t1 = np.where(par, np.where(inside, -np.inf, np.nan), t1)
        t2 = np.where(par, np.where(inside, np.inf, np.nan), t2)
    lo, hi = np.minimum(t1, t2), np.maximum(t1, t2)
    t_in, t_out = lo.max(axis=2), hi.min(axis=2)
    hit = (t_in <= t_out) & (t_in >= 0.0)
    return np.where(hit, t_in, np.inf)


def _unyaw(c, s, x, y):
    """(x, y) turned by -yaw (``c``, ``s`` its cosine and sine): world into a box's frame."""
    return c * x + s * y, -s * x + c * y


class BoxScene(object):
    """Static boxes (``centers`` (B, 3), ``halves`` (B, 3) half extents, ``yaws`` (B,) rad)
    and, with ``ground``, the plane z = 0 (an infinite plane, as PyBullet's).

    A beam can only hit a box whose footprint its own 2D track crosses, so only the beams
    whose azimuth lies within a box's angular extent (seen from the origin) are tested
    against it: about three boxes per beam in the indoor world, not 22."""

    def __init__(self, centers, halves, yaws, ground=True):
        self.centers = np.asarray(centers, dtype=float).reshape(-1, 3)
        self.halves = np.asarray(halves, dtype=float).reshape(-1, 3)
        yaws = np.asarray(yaws, dtype=float).reshape(-1)
        self.cos, self.sin = np.cos(yaws), np.sin(yaws)
        self.ground = bool(ground)
        # the footprints' corners (B, 4, 2) in world
        u = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], dtype=float)
        local = u[None, :, :] * self.halves[:, None, :2]
        self.corners = np.stack(_unyaw(self.cos[:, None], -self.sin[:, None], local[..., 0],
                                       local[..., 1]), axis=2) + self.centers[:, None, :2]

    @classmethod
    def of_world(cls, world):
        """The scene of a :class:`vision_tracking.sim.world.World`."""
        b = world.boxes
        return cls([x.center for x in b], [x.size / 2.0 for x in b], [x.yaw for x in b])

    def _candidates(self, o, D):
        """(box index, beam index) of the pairs whose 2D track and footprint may meet."""
        rel_c = self.centers[:, :2] - o[:2]
        ref = np.arctan2(rel_c[:, 1], rel_c[:, 0])                        # (B,)
        rc = self.corners - o[:2]
        az = np.arctan2(rc[..., 1], rc[..., 0]) - ref[:, None]
        az = (az + np.pi) % (2 * np.pi) - np.pi
        lo, hi = az.min(axis=1) - 1e-9, az.max(axis=1) + 1e-9
        # the origin over a footprint: every beam
        rel = o[:2] - self.centers[:, :2]
        lx, ly = _unyaw(self.cos, self.sin, rel[:, 0], rel[:, 1])
        over = (np.abs(lx) <= self.halves[:, 0]) & (np.abs(ly) <= self.halves[:, 1])
        lo[over], hi[over] = -np.inf, np.inf
        beam = np.arctan2(D[:, 1], D[:, 0])
        d = (beam[None, :] - ref[:, None] + np.pi) % (2 * np.pi) - np.pi     # (B, M)
        return np.nonzero((d >= lo[:, None]) & (d <= hi[:, None]))

    def distances(self, origin, dirs, movers=()):
        """Distance (M,) m along each unit ray to the nearest hit, inf for none.
        ``movers``: more boxes, each (R (3, 3) box -> world, center (3,), half (3,)) (the
        other vehicles' collision boxes)."""
        o = np.asarray(origin, dtype=float)
        D = np.asarray(dirs, dtype=float)
        best = np.full(len(D), np.inf)
        if len(self.centers):
            bi, mi = self._candidates(o, D)
            if len(bi):
                rel = o - self.centers[bi]                                 # (P, 3)
                c, s = self.cos[bi], self.sin[bi]
                Dm = D[mi]
                ob = np.stack(_unyaw(c, s, rel[:, 0], rel[:, 1]) + (rel[:, 2],), axis=1)
                db = np.stack(_unyaw(c, s, Dm[:, 0], Dm[:, 1]) + (Dm[:, 2],), axis=1)
                t = _slab(ob, db[:, None, :], self.halves[bi])[:, 0]
                np.minimum.at(best, mi, t)
        if self.ground and o[2] > 0.0:
            with np.errstate(divide='ignore', invalid='ignore'):
                tg = np.where(D[:, 2] < 0.0, -o[2] / D[:, 2], np.inf)
            best = np.minimum(best, tg)
        for R, center, half in movers:
            R = np.asarray(R, dtype=float)
            ob = (R.T @ (o - np.asarray(center, dtype=float)))[None, :]
            db = (D @ R)[None, :, :]
            best = np.minimum(best, _slab(ob, db, np.asarray(half, dtype=float)[None, :])[0])
        return best
