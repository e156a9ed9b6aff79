"""A 2D lidar scan matcher: point-to-line Gauss-Newton against a point map.

Each scan is levelled with the IMU's roll and pitch (so a tilted vehicle still sees
the walls where they are), turned into 2D points in the yaw-only body frame, and matched
against a map of points with normals built from earlier scans (scan-to-map, like
hector_mapping, so there is no scan-to-scan drift): point-to-line residuals, Huber
weights, a few Gauss-Newton iterations from a constant-velocity prediction. New map
points are added at keyframes.

It knows when it fails:
  - too few valid returns (above the walls, the paper's SLAM failure),
  - degenerate geometry: the information matrix has a direction the scan cannot fix
    (a corridor); the pose is then updated only along the directions it can fix,
  - a poor match (few inliers or a large residual).
Failed scans do not touch the map. The covariance is sigma^2 (J^T W J)^-1 from the
residuals: a real covariance, not hector's Hessian.

Frames: ``map`` (REP-105) for poses; points in m; yaw in rad.
"""
import collections
import math

import numpy as np
from scipy.spatial import cKDTree

from vision_tracking import params as P
from vision_tracking.geometry import wrap_angle

SCHEMA = P.Schema('scan_matcher', [
    P.integer('min_points', 80, lo=1, unit='-',
              doc='valid returns needed to match (fewer: localization lost)'),
    P.integer('max_iterations', 4, lo=1, unit='-', doc='correspondence look-ups per scan'),
    P.integer('inner_iterations', 3, lo=1, unit='-', doc='Gauss-Newton steps per look-up'),
    P.pos('max_correspondence', 0.30, 'nearest-neighbour gate at the first look-up', 'm'),
    P.pos('min_correspondence', 0.08, 'nearest-neighbour gate afterwards', 'm'),
    P.pos('huber', 0.02, 'Huber kernel width on point-to-line residuals', 'm'),
    P.num('min_inlier_ratio', 0.35, 'share of valid points with a correspondence below '
          'which the match fails', '-', 0.0, 1.0),
    P.pos('max_rms', 0.05, 'residual RMS above which the match fails', 'm'),
    P.pos('degeneracy_threshold', 0.01, 'min eigenvalue of the translation information per '
          'point (below: degenerate, e.g. a corridor)', '-'),
    P.pos('map_resolution', 0.03, 'new map points closer than this are not added', 'm'),
    P.pos('keyframe_distance', 0.25, 'map update after moving this far', 'm'),
    P.pos('keyframe_angle', 0.25, 'or turning this much', 'rad'),
    P.integer('normal_window', 5, lo=1, unit='-', doc='points each side for normals'),
    P.pos('normal_max_spread', 0.6, 'window extent above which no normal is computed', 'm'),
    P.pos('normal_max_thickness', 0.015, 'rms distance from the fitted line, at most', 'm'),
    P.pos('max_jump', 0.3, 'a recovery moving the pose more than this is reported', 'm'),
    P.integer('beam_step', 1, lo=1, unit='-', doc='use every n-th beam'),
    P.nonneg('recovery_radius', 1.0, 'lost (or after a gap) and a scan does not match from '
             'the prediction: the match starts again from the best of a search around the '
             'prediction and the held pose out to this far (rings of 8 every 0.25 m; 0: '
             'off)', 'm'),
    P.nonneg('max_gap', 1.0, 'a gap without a matched scan (a lidar blackout, failed scans) '
             'up to this long is bridged by the constant-velocity prediction from the last '
             'match, and the first scan after a gap is matched with the wide gate first '
             '(0: two scan periods at most, and a failed scan holds the pose)', 's'),
])

Result = collections.namedtuple(
    'Result', 'ok pose cov reason n_valid n_matched rms degeneracy keyframe jump')
"""ok (bool); pose (x, y, yaw); cov (3, 3) of (x, y, yaw); reason (str, '' if ok);
n_valid points; n_matched inliers; rms residual (m); degeneracy (min eigenvalue per
point); keyframe (bool, map updated); jump (m, pose change on recovery)."""


def rot2(yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s], [s, c]])


def level_points(angles, ranges, range_min, range_max, R_base_laser, t_base_laser,
                 roll=0.0, pitch=0.0, z_min=-1.0, z_max=1.0):
    """Valid returns as (N, 2) points in the levelled body frame (yaw only), in beam order.

    ``angles``, ``ranges`` (M,); returns outside (range_min, range_max) or not finite
    are dropped. ``R_base_laser`` (3, 3), ``t_base_laser`` (3,): the laser in base_link.
    ``roll``, ``pitch`` (rad): the body's attitude, removed so the points are level.
    Returns outside (``z_min``, ``z_max``) m above the base once levelled (the floor, hit
    by a steeply tilted scan) are dropped, like hector's laser_z_min/max_value.
    """
    r = np.asarray(ranges, dtype=float)
    a = np.asarray(angles, dtype=float)
    ok = np.isfinite(r) & (r > range_min) & (r < range_max)
    r, a = r[ok], a[ok]
    p = np.stack([r * np.cos(a), r * np.sin(a), np.zeros_like(r)], axis=1)
    p = p @ np.asarray(R_base_laser).T + t_base_laser
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    R_rp = np.array([[cp, sp * sr, sp * cr], [0, cr, -sr], [-sp, cp * sr, cp * cr]])
    p = p @ R_rp.T
    return p[(p[:, 2] > z_min) & (p[:, 2] < z_max), :2]


def normals(points, window=5, max_spread=0.6, max_thickness=0.015):
    """Unit normals (N, 2) of ordered 2D points by PCA over +-``window`` neighbours, and a
    mask (N,) of points whose neighbourhood is a line: compact (end to end below
    ``max_spread`` m), thin (rms off the line below ``max_thickness`` m) and elongated."""
    n = len(points)
    out = np.zeros((n, 2))
    good = np.zeros(n, bool)
    if n < 2 * window + 1:
        return out, good
    x, y = points[:, 0], points[:, 1]
    w = 2 * window + 1

    def wsum(v):
        c = np.concatenate([[0.0], np.cumsum(v)])
        return c[w:] - c[:-w]
    sx, sy = wsum(x), wsum(y)
    sxx, syy, sxy = wsum(x * x), wsum(y * y), wsum(x * y)
    mx, my = sx / w, sy / w
    cxx, cyy, cxy = sxx / w - mx * mx, syy / w - my * my, sxy / w - mx * my
    tr, det = cxx + cyy, cxx * cyy - cxy * cxy
    disc = np.sqrt(np.maximum(tr * tr / 4 - det, 0))
    lmin, lmax = tr / 2 - disc, tr / 2 + disc
    # eigenvector of lmin: (cxy, lmin - cxx) or (lmin - cyy, cxy)
    v1 = np.stack([cxy, lmin - cxx], 1)
    v2 = np.stack([lmin - cyy, cxy], 1)
    v = np.where((np.abs(v1).sum(1) > np.abs(v2).sum(1))[:, None], v1, v2)
    nv = np.linalg.norm(v, axis=1)
    v = v / np.maximum(nv, 1e-12)[:, None]
    spread = np.hypot(points[w - 1:, 0] - points[:n - w + 1, 0],
                      points[w - 1:, 1] - points[:n - w + 1, 1])
    lmin = np.maximum(lmin, 0.0)
    flat = (lmin < max_thickness ** 2) & (lmax > 9.0 * lmin) & (spread < max_spread) & \
        (nv > 1e-12)
    out[window:n - window] = v
    good[window:n - window] = flat
    # orient normals towards the sensor (origin of the scan frame)
    s = np.sum(out * points, axis=1) > 0
    out[s] *= -1
    return out, good


class PointMap(object):
    """2D map points with unit normals, in the map frame, and a KD-tree over them."""

    def __init__(self):
        self.points = np.zeros((0, 2))
        self.normals = np.zeros((0, 2))
        self.tree = None

    def __len__(self):
        return len(self.points)

    def add(self, pts, nrm, resolution):
        """Add the points (N, 2) farther than ``resolution`` from the map; returns how many."""
        if len(pts) == 0:
            return 0
        if self.tree is not None:
            d, _ = self.tree.query(pts, k=1, distance_upper_bound=resolution)
            new = ~np.isfinite(d)
            pts, nrm = pts[new], nrm[new]
        if len(pts) > 1:
            # thin the new points themselves to the resolution (grid cells)
            cells = np.floor(pts / resolution).astype(np.int64)
            _, first = np.unique(cells, axis=0, return_index=True)
            first.sort()
            pts, nrm = pts[first], nrm[first]
        if len(pts) == 0:
            return 0
        self.points = np.vstack([self.points, pts])
        self.normals = np.vstack([self.normals, nrm])
        self.tree = cKDTree(self.points)
        return len(pts)

    def record(self):
        """The map as a flat list [x, y, nx, ny, ...] (m, unit normals; 1 mm / 1e-4), for the
        parameter server (see :meth:`ScanMatcher.seed`)."""
        a = np.hstack([np.round(self.points, 3), np.round(self.normals, 4)])
        return a.reshape(-1).tolist()

    @staticmethod
    def from_record(record):
        """(points (N, 2), normals (N, 2)) of a :meth:`record`; ValueError when it is not
        one (not a multiple of 4 numbers, not finite, normals not of unit length)."""
        a = np.asarray(record, dtype=float)
        if a.ndim != 1 or len(a) % 4:
            raise ValueError('a map record is x, y, nx, ny per point: %d numbers' % a.size)
        a = a.reshape(-1, 4)
        if not np.isfinite(a).all() or \
                (len(a) and np.abs(np.hypot(a[:, 2], a[:, 3]) - 1.0).max() > 1e-2):
            raise ValueError('a map record with non-finite numbers or non-unit normals')
        return a[:, :2].copy(), a[:, 2:] / np.hypot(a[:, 2], a[:, 3])[:, None]


class ScanMatcher(object):
    """Scan-to-map matching; ``initial_pose`` (x, y, yaw) places the first scan.

    ``process(t, points)`` takes the time (s) and the levelled points (N, 2) of a scan
    and returns a :class:`Result`.
    """

    def __init__(self, params=None, initial_pose=(0.0, 0.0, 0.0)):
        self.p = SCHEMA.resolve(params, getattr(params, 'prefix', ''))
        self.initial_pose = tuple(float(v) for v in initial_pose)
        self.reset()

    def reset(self, pose=None):
        """Forget the map; start again at ``pose`` (default: the initial pose)."""
        self.map = PointMap()
        self.pose = np.array(pose if pose is not None else self.initial_pose, dtype=float)
        self.key_pose = None
        self.last_insert = None
        self.ok = True
        self.seeded = 0             # scans a seeded map may still fail before it is dropped
        self.velocity = None        # (3,) m/s, m/s, rad/s between the last two matches
        self.good_t = None          # time (s) of the last match
        self.period = None          # s between the last two matches

    def seed(self, points, normals, give_up=40):
        """Start from a map kept by an earlier instance (points, normals (N, 2) in map) at
        the current pose: the first scan is matched against it with the wide gate, so a
        pose that moved since it was kept is found again. If ``give_up`` scans in a row
        fail to match it, it is dropped and a new map starts where the pose is."""
        self.reset(self.pose)
        self.map.points = np.asarray(points, dtype=float).reshape(-1, 2)
        self.map.normals = np.asarray(normals, dtype=float).reshape(-1, 2)
        self.map.tree = cKDTree(self.map.points) if len(self.map.points) else None
        self.seeded = give_up if len(self.map.points) else 0

    def predict(self, t):
        """Constant-velocity prediction of the pose at time ``t`` (s) from the last match:
        over two scan periods at most, or over a gap of up to ``max_gap`` s (a blackout,
        scans that failed) since it."""
        if self.velocity is None or self.good_t is None:
            return self.pose.copy()
        h = min(max(t - self.good_t, 0.0), max(2.0 * self.period, self.p.max_gap))
        return self.pose + h * self.velocity

    def _after_gap(self, t):
        """The scan at ``t`` comes after a gap: more than 2.5 scan periods since the last
        match (``max_gap`` > 0)."""
        return self.p.max_gap > 0 and self.good_t is not None and self.period is not None \
            and t - self.good_t > 2.5 * self.period

    def _insert(self, pts_body, pose, normals_body, good):
        R = rot2(pose[2])
        w = pts_body[good] @ R.T + pose[:2]
        n = normals_body[good] @ R.T
        added = self.map.add(w, n, self.p.map_resolution)
        self.key_pose = pose.copy()
        self.last_insert = (pose.copy(), w)   # the keyframe's pose and its points in map
        return added

    def process(self, t, points):
        """Match one scan (levelled points (N, 2) in beam order) taken at time ``t`` (s)."""
        p = self.p
        pts = np.asarray(points, dtype=float)[::p.beam_step]
        n_valid = len(pts)
        nb, good = normals(pts, p.normal_window, p.normal_max_spread, p.normal_max_thickness)
        if len(self.map) == 0:
            if n_valid < p.min_points or good.sum() < p.min_points // 2:
                return self._fail(t, 'too few valid returns (%d)' % n_valid, n_valid)
            self._insert(pts, self.pose, nb, good)
            self.good_t = t
            return Result(True, tuple(self.pose), np.diag([1e-6, 1e-6, 1e-8]), '', n_valid,
                          n_valid, 0.0, 1.0, True, 0.0)
        if n_valid < p.min_points:
            return self._fail(t, 'too few valid returns (%d < %d)' % (n_valid, p.min_points),
                              n_valid)
        x0 = self.predict(t)
        # tracking (the scan before matched, the prediction has its velocity): the narrow
        # gate from the first look-up, which may then be the last; else (a start, a
        # recovery) the wide one first
        tracking = self.ok and self.velocity is not None and not self._after_gap(t)
        x, H, rms, n_in = self._match(pts, x0, tracking)
        if not tracking and p.recovery_radius > 0 and \
                not self._passes(n_in, n_valid, rms, H):
            # lost (or after a gap) and this start does not match (or only along a
            # direction: a start off by more than the gate finds walls of one side):
            # search around it and around the held pose, match again from the start most
            # points agree with
            start = self._search(pts, [x0, self.pose])
            if start is not None:
                x2, H2, rms2, n2 = self._match(pts, start, False)
                # taken only if it stays within the search's reach (the match from a start
                # may slide on to a wrong pose far away)
                reach = p.recovery_radius + p.max_correspondence
                near = min(np.hypot(*(x2[:2] - x0[:2])), np.hypot(*(x2[:2] - self.pose[:2])))
                if self._passes(n2, n_valid, rms2, H2) and near <= reach:
                    x, H, rms, n_in = x2, H2, rms2, n2
        x[2] = wrap_angle(x[2])
        degeneracy = self._degeneracy(H, n_in)
        if n_in < p.min_inlier_ratio * n_valid or n_in < 6:
            return self._fail(t, 'poor match (%d of %d points matched)' % (n_in, n_valid),
                              n_valid, n_in, rms, degeneracy)
        if rms > p.max_rms:
            return self._fail(t, 'poor match (residual %.3f m)' % rms, n_valid, n_in, rms,
                              degeneracy)
        sigma2 = max(rms, 0.003) ** 2
        try:
            cov = sigma2 * np.linalg.inv(H)
        except np.linalg.LinAlgError:
            cov = np.diag([1e3, 1e3, 1e3])
        if degeneracy < p.degeneracy_threshold:
            # keep the observable part of the update, the rest follows the prediction
            self._advance(t, x)
            self.ok = False
            return Result(False, tuple(self.pose), cov, 'degenerate geometry (%.3f)'
                          % degeneracy, n_valid, n_in, rms, degeneracy, False, 0.0)
        # on recovery, how far the match moved the pose from where it was held
        jump = float(np.hypot(*(x[:2] - self.predict(t)[:2]))) if not self.ok else 0.0
        self._advance(t, x)
        self.ok = True
        self.seeded = 0
        key = self.key_pose is None or \
            np.hypot(*(x[:2] - self.key_pose[:2])) > p.keyframe_distance or \
            abs(wrap_angle(x[2] - self.key_pose[2])) > p.keyframe_angle
        if key:
            self._insert(pts, self.pose, nb, good)
        return Result(True, tuple(self.pose), cov, '', n_valid, n_in, rms, degeneracy, key,
                      jump)

    def _match(self, pts, x0, tracking):
        """Gauss-Newton point-to-line matching of ``pts`` (N, 2, body) from the start
        ``x0`` (x, y, yaw): the narrow gate from the first look-up when ``tracking``, else
        the wide one first. -> (pose (3,), H (3, 3), rms (m), inliers)."""
        p = self.p
        x = np.array(x0, dtype=float)
        H = np.zeros((3, 3))
        rms, n_in = float('inf'), 0
        gate = p.min_correspondence if tracking else p.max_correspondence
        # Correspondences are looked up (the costly part) p.max_iterations times at most;
        # between look-ups a few Gauss-Newton steps run on fixed correspondences, which
        # point-to-line residuals tolerate (sliding along a wall changes nothing).
        for it in range(p.max_iterations):
            R = rot2(x[2])
            q = pts @ R.T + x[:2]
            d, j = self.map.tree.query(q, k=1, distance_upper_bound=gate)
            m = np.isfinite(d)
            n_in = int(m.sum())
            if n_in < 6:
                break
            jm, pm = j[m], pts[m]
            nrm = self.map.normals[jm]
            nx, ny = nrm[:, 0].copy(), nrm[:, 1].copy()
            # with the correspondences fixed, r_i = n_i . (R(yaw) p_i + t - m_i)
            #   = cos(yaw) A_i + sin(yaw) B_i + nx_i tx + ny_i ty - C_i:
            # A, B, C once per look-up, each Gauss-Newton step is then a few dot products
            A = nx * pm[:, 0] + ny * pm[:, 1]
            B = ny * pm[:, 0] - nx * pm[:, 1]
            C = np.einsum('ij,ij->i', nrm, self.map.points[jm])
            J = np.empty((3, n_in))
            J[0], J[1] = nx, ny
            step = np.zeros(3)
            for _ in range(p.inner_iterations):
                c, s = math.cos(x[2]), math.sin(x[2])
                r = c * A + s * B + nx * x[0] + ny * x[1] - C
                # d r / d yaw
                J[2] = c * B - s * A
                a = np.abs(r)
                w = np.where(a <= p.huber, 1.0, p.huber / np.maximum(a, 1e-12))
                Jw = J * w
                H = Jw @ J.T
                g = Jw @ r
                try:
                    dx = -np.linalg.solve(H + 1e-9 * np.eye(3), g)
                except np.linalg.LinAlgError:
                    break
                dx = self._observable(H, n_in, dx)
                x = x + dx
                step += np.abs(dx)
                rms = float(np.sqrt(np.dot(w, r * r) / max(float(w.sum()), 1e-12)))
                if abs(dx[0]) < 1e-5 and abs(dx[1]) < 1e-5 and abs(dx[2]) < 1e-6:
                    break
            gate = p.min_correspondence
            if (it >= 1 or tracking) and step[0] < 1e-4 and step[1] < 1e-4 and step[2] < 1e-5:
                break
        return x, H, rms, n_in

    def _passes(self, n_in, n_valid, rms, H):
        """A match good enough to be taken: enough inliers, residual within max_rms, not
        degenerate."""
        return n_in >= 6 and n_in >= self.p.min_inlier_ratio * n_valid and \
            rms <= self.p.max_rms and self._degeneracy(H, n_in) >= self.p.degeneracy_threshold

    def _search(self, pts, centres):
        """The start most points agree with (a correspondence within the wide gate), of
        ``centres`` (poses) and of each ring of 8 around them every 0.25 m out to
        ``recovery_radius``, the yaw theirs; on every 4th point. None if none has 6."""
        p = self.p
        sub = pts[::4]
        a = np.arange(8) * math.pi / 4
        rings = np.arange(0.25, p.recovery_radius + 1e-9, 0.25)
        offsets = np.vstack([np.zeros((1, 2))] +
                            [r * np.stack([np.cos(a), np.sin(a)], 1) for r in rings])
        best, best_n = None, 5
        for c in centres:
            c = np.asarray(c, dtype=float)
            starts = c[:2] + offsets                              # (S, 2)
            q = (sub @ rot2(c[2]).T)[None, :, :] + starts[:, None, :]
            d, _ = self.map.tree.query(q.reshape(-1, 2), k=1,
                                       distance_upper_bound=p.max_correspondence)
            n = np.isfinite(d).reshape(len(starts), -1).sum(axis=1)
            k = int(np.argmax(n))
            if n[k] > best_n:
                best, best_n = np.array([starts[k, 0], starts[k, 1], c[2]]), int(n[k])
        return best

    def _observable(self, H, n, dx):
        """The update restricted to the well-determined directions of translation."""
        if n <= 0:
            return dx
        w, V = np.linalg.eigh(H[:2, :2] / n)
        keep = w >= self.p.degeneracy_threshold
        if keep.all():
            return dx
        P = V[:, keep] @ V[:, keep].T
        out = dx.copy()
        out[:2] = P @ dx[:2]
        return out

    @staticmethod
    def _degeneracy(H, n):
        if n <= 0:
            return 0.0
        return float(np.linalg.eigvalsh(H[:2, :2] / n)[0])

    def _advance(self, t, x):
        x = np.asarray(x, dtype=float)
        if self.good_t is not None and t > self.good_t:
            d = x - self.pose
            d[2] = wrap_angle(d[2])
            self.velocity, self.period = d / (t - self.good_t), t - self.good_t
        self.pose = x
        self.good_t = t

    def hold(self, t, reason):
        """A scan at ``t`` (s) that cannot be matched (``reason``): failed, the pose held,
        the map untouched (as :meth:`process` on a failing scan)."""
        return self._fail(t, reason, 0)

    def _fail(self, t, reason, n_valid, n_in=0, rms=float('nan'), degeneracy=0.0):
        """A failed scan: the pose is held (no silent jump) and the map is not touched (a
        seeded map that never matched is dropped after its ``give_up`` scans)."""
        if self.seeded > 0:
            self.seeded -= 1
            if self.seeded == 0:
                self.reset(self.pose)
                reason += '; the kept map does not match: a new map starts here'
        self.ok = False
        if self.p.max_gap <= 0:
            self.velocity = None           # held, not predicted, until a match
        return Result(False, tuple(self.pose), np.diag([1e3, 1e3, 1e2]), reason, n_valid,
                      n_in, rms, degeneracy, False, 0.0)
