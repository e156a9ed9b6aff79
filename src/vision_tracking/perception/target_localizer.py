"""Detections to target positions in map and the desired trajectory: what
``target_localizer`` runs (the transforms themselves are in :mod:`.transform`).

Pixel coordinates (u, v) px; positions in map (m); times in s.
"""
import math

# at import (the node's start): imported at a distorted camera's first detection, cv2's
# 0.5-1.7 s of loading would freeze the node there (estimation/grid.py)
import cv2
import numpy as np

from vision_tracking import constants
from vision_tracking import params as P
from vision_tracking.params import configure
from vision_tracking.perception.transform import (PinholeTransform, ScaleTransform,
                                                  intersect_plane_many, plane_centroid,
                                                  undistortion_valid)

#: the target's plane: the localizer's and the detector's (its expected size) ~target_height
TARGET_HEIGHT = P.num('target_height', constants.TARGET_TOP, 'height of the plane the '
                      "camera sees the target in (its top: the quadrotor's rotors)", 'm')

SCHEMA = P.Schema('target_localizer', [
    P.choice('transform', 'scale', ('scale', 'pinhole'), "scale: the paper's Eq. (1) | "
             'pinhole: camera_info + tf, right at any altitude and tilt'),
    P.pos('tf_scale', constants.TF_SCALE, "Eq. (1)'s TF_scale", '-'),
    P.pos('tf_resolution', constants.TF_RESOLUTION, "Eq. (1)'s TF_resolution", 'px/m'),
    P.vector('initial_position', constants.PAPER_START_POSITION, 3,
             "the tracker's initial position (Eq. (1)'s origin)", 'm'),
    TARGET_HEIGHT,
    P.choice('desired_path', 'relative', ('relative', 'above'), 'pinhole: relative (initial '
             "position + the target's displacement, the paper's sense) | above (over the "
             'target)'),
])


def scale_transform(params=None):
    """The paper's Eq. (1) (a :class:`ScaleTransform`) from :data:`SCHEMA`'s params
    (``params``: a dict or Params over its defaults; keys of other components ignored)."""
    given = {k: v for k, v in (params or {}).items() if k in SCHEMA}
    p = SCHEMA.resolve(given)
    return ScaleTransform(p.tf_scale, p.tf_resolution, p.initial_position, p.target_height)


class LocateError(ValueError):
    """A detection that gives no position (the reason is the message)."""


#: a camera's field of view is between these (deg): a K outside them cannot be true
MIN_FOV_DEG, MAX_FOV_DEG = 1.0, 179.0
#: camera_infos of this many image sizes are kept (one per size)
MAX_SIZES = 4


def check_camera_info(K, width, height, D, model):
    """check_intrinsics, and a distortion the localizer can undo (plumb_bob and
    rational_polynomial's first five; any model with all-zero D): LocateError if not."""
    check_intrinsics(K, width, height)
    if model not in ('plumb_bob', 'rational_polynomial', '') and any(D):
        raise LocateError('distortion model %r (plumb_bob only)' % model)


def check_intrinsics(K, width=None, height=None):
    """K (3, 3) of a camera_info's 9 numbers, or LocateError when it cannot be a camera's:
    not finite, not of the form [fx s cx; 0 fy cy; 0 0 1] with positive focal lengths, and
    with an image size (px) given: a principal point outside the image or a field of view
    outside [MIN_FOV_DEG, MAX_FOV_DEG]."""
    K = np.asarray(K, dtype=float)
    if K.size != 9:
        raise LocateError('camera_info K has %d numbers, not 9' % K.size)
    K = K.reshape(3, 3)
    if not np.all(np.isfinite(K)) or K[0, 0] <= 0 or K[1, 1] <= 0:
        raise LocateError('camera_info K is not finite with positive focal lengths')
    if K[1, 0] != 0 or K[2, 0] != 0 or K[2, 1] != 0 or K[2, 2] != 1:
        raise LocateError('camera_info K is not upper triangular with K[2][2] = 1')
    if width and height:
        if not (0 < K[0, 2] < width and 0 < K[1, 2] < height):
            raise LocateError('camera_info principal point (%.1f, %.1f) is outside its '
                              '%dx%d image' % (K[0, 2], K[1, 2], width, height))
        for f, n in ((K[0, 0], width), (K[1, 1], height)):
            fov = math.degrees(2.0 * math.atan(0.5 * n / f))
            if not MIN_FOV_DEG <= fov <= MAX_FOV_DEG:
                raise LocateError('camera_info K gives a %.3g deg field of view' % fov)
    return K


class TargetLocalizer(object):
    """Eq. (1) or the pinhole transform on detections. Params: :data:`SCHEMA`.

    ``intrinsics(K)`` takes camera_info's K; ``locate(t, u, v, camera)`` -> (target (3,),
    desired (3,)) with ``camera`` the Transform map -> optical frame at ``t`` (pinhole; in
    scale mode, any camera pose anchors Eq. (1) at the point under the image centre the
    first time it is given). Time going back resets the desired trajectory.
    """

    def __init__(self, params=None, on_reset=None, **overrides):
        self.p = p = configure(SCHEMA, params, overrides)
        self.on_reset = on_reset or (lambda: None)
        self.scale = ScaleTransform(p.tf_scale, p.tf_resolution, p.initial_position,
                                    p.target_height)
        self.pinhole = PinholeTransform(p.target_height, p.initial_position, p.desired_path)
        self.K = None
        self.D = None
        self.Ds = {}
        self.size = None
        self.cameras = {}                # (width, height) px -> K of that image size
        self.last_t = None

    @property
    def needs_camera(self):
        """True when ``locate`` needs the camera's pose: pinhole, or scale not anchored."""
        return self.p.transform == 'pinhole' or self.scale.center_xy is None

    def intrinsics(self, K, width=None, height=None, D=None):
        """camera_info's K (9 numbers), image size (px; None or 0: unknown) and plumb_bob D
        (k1, k2, p1, p2, k3; None or zeros: none). One camera is kept per image size: a
        detection uses the one of its own image's size, so that a camera_info of another
        size cannot move it. With D, a detection's pixel is undistorted first."""
        K = check_intrinsics(K, width, height)
        D = None if D is None or not np.any(np.asarray(D, dtype=float)) else \
            np.asarray(D, dtype=float).reshape(-1)
        if D is not None and (len(D) not in (4, 5, 8) or not np.all(np.isfinite(D))):
            raise LocateError('camera_info D is not 4, 5 or 8 finite numbers')
        self.D = D
        self.K = K
        self.size = (int(width), int(height)) if width and height else None
        if self.size is not None:
            self.cameras.pop(self.size, None)
            self.cameras[self.size] = K
            self.Ds[self.size] = D
            while len(self.cameras) > MAX_SIZES:
                del self.cameras[next(iter(self.cameras))]
        self.scale.center = (K[0, 2], K[1, 2])

    def _camera_for(self, size):
        """(K, size) for a detection in an image of ``size`` (None: the latest K)."""
        if not size or not all(size):
            return self.K, self.size
        size = (int(size[0]), int(size[1]))
        if size not in self.cameras:
            raise LocateError('no camera_info for a %dx%d image' % size)
        return self.cameras[size], size

    def undistort(self, u, v, K, size):
        """The ideal (pinhole) pixel of a detection at (u, v) px of a distorted image;
        LocateError outside the lens model's image circle (no ray lands there)."""
        D = self.Ds.get(size) if size is not None else self.D
        if D is None:
            return u, v
        p = self.undistort_many([[u, v]], K, size)[0]
        if not np.all(np.isfinite(p)):
            raise LocateError('detection at (%.1f, %.1f) px is outside the lens model\'s '
                              'image circle (camera_info D): no ray lands there' % (u, v))
        return float(p[0]), float(p[1])

    def undistort_many(self, uv, K, size):
        """The ideal pixels (N, 2) of pixels ``uv`` (N, 2) of a distorted image; NaN rows
        outside the lens model's image circle (see undistortion_valid)."""
        D = self.Ds.get(size) if size is not None else self.D
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        if D is None:
            return uv
        ideal = cv2.undistortPoints(uv.reshape(-1, 1, 2), K, D, P=K).reshape(-1, 2)
        ideal[~undistortion_valid(K, D, uv, ideal)] = np.nan
        return ideal

    def reset(self):
        self.scale.reset()
        self.pinhole.reset()
        self.last_t = None

    def locate(self, t, u, v, camera=None, size=None, spread=None):
        """(target, desired) for a detection at (u, v) px stamped ``t`` (s) in an image of
        ``size`` (width, height) px (None or zeros: the size is not known). ``spread``: the
        area's second central moments (uu, uv, vv) px² (None or zeros: not known); with it
        the pinhole transform takes the area's centroid on the target's plane
        (:func:`plane_centroid`) rather than the ray through its image centroid."""
        if not (math.isfinite(u) and math.isfinite(v) and math.isfinite(t)):
            raise LocateError('detection with a non-finite pixel or stamp')
        cov = self._spread(spread, size)
        K, known = self._camera_for(size) if self.K is not None else (None, None)
        if known is not None and not (-0.5 <= u <= known[0] - 0.5 and
                                      -0.5 <= v <= known[1] - 0.5):
            raise LocateError('detection at (%.1f, %.1f) px is outside the %dx%d image'
                              % (u, v, known[0], known[1]))
        u_img, v_img = u, v
        if K is not None:
            self.scale.center = (K[0, 2], K[1, 2])
            u, v = self.undistort(u, v, K, known)
        reset = self.last_t is not None and t < self.last_t
        if reset:
            self.reset()
            self.on_reset()
        self.last_t = t
        if self.p.transform == 'scale':
            if self.scale.center_xy is None and camera is not None:
                # Eq. (1) places the target relative to the point under the image centre
                # (the camera is not at the base); the tracker is static while it is used
                self.scale.center_xy = (float(camera.t[0]), float(camera.t[1]))
            return self.scale.target(u, v), self.scale.desired(u, v)
        if K is None:
            raise LocateError('no camera_info yet')
        if camera is None:
            raise LocateError('no camera pose at the detection\'s stamp')
        try:
            target = self.pinhole.target(K, camera.R, camera.t, u, v)
        except ValueError as e:
            raise LocateError(str(e))
        if cov is not None:
            h = self.pinhole.target_height
            on_plane = plane_centroid(
                lambda uv: intersect_plane_many(K, camera.R, camera.t,
                                                self.undistort_many(uv, K, known), h),
                u_img, v_img, cov)
            if on_plane is not None:
                target = on_plane
        return target, self.pinhole.desired(target)

    @staticmethod
    def _spread(spread, size):
        """The covariance (2, 2) px² of a detection's ``spread`` (uu, uv, vv), None when it
        is not given (None or zeros); LocateError when it cannot be one."""
        if spread is None:
            return None
        s = np.asarray(spread, dtype=float).reshape(-1)
        if len(s) != 3 or not np.all(np.isfinite(s)):
            raise LocateError('detection spread is not three finite numbers')
        if not np.any(s):
            return None
        # a covariance (positive semi-definite), no wider than the image (or 10^4 px)
        limit = (max(size) if size and all(size) else 1e4) ** 2
        if s[0] < 0 or s[2] < 0 or s[0] * s[2] - s[1] ** 2 < -1e-9 * max(s[0] * s[2], 1.0) \
                or max(s[0], s[2]) > limit:
            raise LocateError('detection spread (%.4g, %.4g, %.4g) px² is not the covariance '
                              'of an area in the image' % tuple(s))
        return np.array([[s[0], s[1]], [s[1], s[2]]])
