"""Image coordinates to world positions: the paper's Eq. (1) and a pinhole model.

Scale (the paper): with the image axes aligned to the world's (image right = +x, image
down = -y), a pixel displacement maps to a world displacement by a constant factor

    d_rx = d_px * TF_scale / TF_resolution,   d_ry = -d_py * TF_scale / TF_resolution

(32 / 3780 m per pixel), and the desired tracker trajectory is the tracker's initial
position plus the cumulative displacements of the target. This is only right at one
altitude (and with no tilt).

Pinhole: the pixel's ray from the camera intrinsics K (camera_info), rotated into the
map frame by the camera's pose (tf map -> <ns>/downward_cam_optical_frame, so roll and
pitch are included), intersected with the horizontal plane z = ``target_height``.
Right at any altitude and tilt.

Positions are in the ``map`` frame (REP-105), metres.
"""
import numpy as np

from vision_tracking.config import ConfigError, finite, positive, vector


class ScaleTransform(object):
    """The paper's Eq. (1).

    ``scale`` (TF_scale, 32), ``resolution`` (TF_resolution, 3780 px/m), ``origin`` the
    tracker's initial position (3,) m in map, ``center`` the image centre (cx, cy) px
    (for the target position relative to the tracker).
    """

    def __init__(self, scale, resolution, origin, target_height, center=(319.5, 239.5)):
        self.k = positive('~tf_scale', scale) / positive('~tf_resolution', resolution)
        self.origin = np.array(vector('~initial_position', origin, 3))
        self.center = tuple(center)
        self.target_height = finite('~target_height', target_height)
        self.center_xy = None       # map xy under the image centre; None: the origin's
        self.reset()

    def reset(self):
        """Forget the previous frame: the next detection starts the trajectory again."""
        self.prev = None
        self.cumulative = np.zeros(2)

    def displacement(self, du, dv):
        """Eq. (1): world displacement (d_rx, d_ry) m of a pixel displacement (du, dv)."""
        return np.array([du * self.k, -dv * self.k])

    def desired(self, u, v):
        """Next point of the desired tracker trajectory (3,) m for a detection at (u, v):
        the initial position plus the cumulative displacements since the first frame."""
        if self.prev is not None:
            self.cumulative += self.displacement(u - self.prev[0], v - self.prev[1])
        self.prev = (u, v)
        return np.array([self.origin[0] + self.cumulative[0],
                         self.origin[1] + self.cumulative[1], self.origin[2]])

    def target(self, u, v):
        """The target's position (3,) m as Eq. (1) puts it: the point under the image
        centre (``center_xy``, default the tracker's initial position) plus the scaled
        offset of (u, v) from the image centre, at target_height. Like Eq. (1) it assumes
        the tracker has not moved."""
        d = self.displacement(u - self.center[0], v - self.center[1])
        base = self.center_xy if self.center_xy is not None else self.origin[:2]
        return np.array([base[0] + d[0], base[1] + d[1], self.target_height])


def pixel_ray(K, u, v):
    """Unit ray (3,) in the optical frame through pixel (u, v) of intrinsics K (3, 3)."""
    r = np.linalg.solve(np.asarray(K, dtype=float), np.array([u, v, 1.0]))
    return r / np.linalg.norm(r)


def intersect_plane(K, R_map_opt, t_map_opt, u, v, height):
    """Point (3,) in map where pixel (u, v)'s ray meets the plane z = ``height`` (m).

    ``R_map_opt`` (3, 3), ``t_map_opt`` (3,): the optical frame's pose in map.
    Raises ValueError when the ray does not reach the plane (looks up, or is parallel).
    """
    d = np.asarray(R_map_opt) @ pixel_ray(K, u, v)
    t = np.asarray(t_map_opt, dtype=float)
    if abs(d[2]) < 1e-9:
        raise ValueError('ray parallel to the target plane')
    s = (height - t[2]) / d[2]
    if s <= 0:
        raise ValueError('target plane is behind the camera')
    return t + s * d


def distort(K, D, uv):
    """The distorted pixels (N, 2) of ideal (pinhole) pixels ``uv`` (N, 2) for plumb_bob
    ``D`` (k1, k2, p1, p2[, k3]) and intrinsics K (3, 3)."""
    import cv2
    K = np.asarray(K, dtype=float)
    uv = np.asarray(uv, dtype=float).reshape(-1, 2)
    xy = (uv - K[:2, 2]) / np.diag(K)[:2]
    pts = np.hstack([xy, np.ones((len(xy), 1))]).reshape(-1, 1, 3)
    out, _ = cv2.projectPoints(pts, np.zeros(3), np.zeros(3), K, np.asarray(D, dtype=float))
    return out.reshape(-1, 2)


def undistortion_valid(K, D, distorted, ideal, tol=0.5):
    """(N,) bool: the ideal pixels ``ideal`` (cv2.undistortPoints of ``distorted``) are
    where a ray of the lens model lands on ``distorted`` again (within ``tol`` px). False
    outside the model's image circle: a strong barrel distortion (k1 = -0.25 with this
    100 deg camera) folds back beyond some radius, and no ray reaches the distorted image
    there (undistortPoints then returns a point that is no answer)."""
    back = distort(K, D, ideal)
    return np.linalg.norm(back - np.asarray(distorted, dtype=float).reshape(-1, 2), axis=1) \
        <= tol


def intersect_plane_many(K, R_map_opt, t_map_opt, uv, height):
    """Points (N, 3) in map where the rays of pixels ``uv`` (N, 2) meet the plane
    z = ``height`` (m); NaN rows where a ray does not reach it (see intersect_plane)."""
    uv = np.asarray(uv, dtype=float).reshape(-1, 2)
    h = np.hstack([uv, np.ones((len(uv), 1))])
    d = np.linalg.solve(np.asarray(K, dtype=float), h.T).T @ np.asarray(R_map_opt).T
    t = np.asarray(t_map_opt, dtype=float)
    with np.errstate(divide='ignore', invalid='ignore'):
        s = (height - t[2]) / d[:, 2]
    s[~(s > 0) | ~np.isfinite(s)] = np.nan
    return t + s[:, None] * d


def plane_centroid(to_plane, u, v, cov, step=0.5):
    """The centroid on the target's plane (3,) of an image area of centroid (u, v) px and
    pixel covariance ``cov`` (2, 2) px², or None when a ray misses the plane.

    The centroid of an area in the image is not the image of its centroid on the plane
    (a tilted camera's perspective weighs the near side more: 1.2 cm at 1.6 m altitude and
    7 deg of tilt for the testbed's target). This takes the plane's centroid, the mean of
    the plane point weighted by its area per pixel, E[G J] / E[J], by the unscented
    transform of the area's mean and covariance (exact to the second order).
    ``to_plane`` maps pixels (N, 2) to plane points (N, 3) (undistortion included); J is
    its area per pixel, from central differences of ``step`` px.
    """
    cov = np.asarray(cov, dtype=float)
    w, V = np.linalg.eigh(0.5 * (cov + cov.T))
    S = V * np.sqrt(2.0 * np.maximum(w, 0.0))          # sqrt(n) * cov^(1/2), n = 2
    c = np.array([u, v], dtype=float)
    sig = np.array([c + S[:, 0], c - S[:, 0], c + S[:, 1], c - S[:, 1]])   # weights 1/4
    off = np.array([[0, 0], [step, 0], [-step, 0], [0, step], [0, -step]])
    G = to_plane((sig[:, None, :] + off[None]).reshape(-1, 2)).reshape(4, 5, 3)
    if not np.all(np.isfinite(G)):
        return None
    gu, gv = G[:, 1] - G[:, 2], G[:, 3] - G[:, 4]
    J = np.abs(gu[:, 0] * gv[:, 1] - gu[:, 1] * gv[:, 0])
    if not J.sum() > 0:
        return None
    return (G[:, 0] * J[:, None]).sum(axis=0) / J.sum()


class PinholeTransform(object):
    """Pinhole transform; ``target_height`` (m) the plane the target flies in.

    ``desired(p)`` turns a target position into the desired trajectory point: the
    tracker's initial position plus the target's displacement since the first detection
    (``desired_path = relative``, the paper's sense), or the point above the target at the
    initial altitude (``above``).
    """

    def __init__(self, target_height, origin, desired_path):
        self.target_height = finite('~target_height', target_height)
        self.origin = np.array(vector('~initial_position', origin, 3))
        if desired_path not in ('relative', 'above'):
            raise ConfigError('~desired_path must be relative or above, got %r'
                              % (desired_path,))
        self.mode = desired_path
        self.reset()

    def reset(self):
        self.first = None

    def target(self, K, R_map_opt, t_map_opt, u, v):
        """Target position (3,) m in map for a detection at (u, v)."""
        return intersect_plane(K, R_map_opt, t_map_opt, u, v, self.target_height)

    def desired(self, p):
        """Desired tracker position (3,) m for the target at ``p`` (3,)."""
        p = np.asarray(p, dtype=float)
        if self.mode == 'above':
            return np.array([p[0], p[1], self.origin[2]])
        if self.first is None:
            self.first = p.copy()
        d = p - self.first
        return np.array([self.origin[0] + d[0], self.origin[1] + d[1], self.origin[2]])
