"""Algorithm 1 of the paper: find the target as the R-th largest dark area.

grey image -> binary K at ``level`` (K = grey > level * 255, as MATLAB's im2bw) ->
F = not K -> connected areas of F labelled with ``connectivity`` (4 or 8) -> sizes of
the areas no smaller than ``min_area`` -> the R-th largest -> its centroid (u, v).

Pixel coordinates: u is the column, v the row, 0-based, integer = pixel centre (the
paper's MATLAB is 1-based: subtract 1 to compare).

Beyond the paper: R is only constant while the tracker is static (the paper's
assumption). ``selection = 'nearest'`` picks, among the areas whose size lies in
[area_min, area_max], the one nearest the previous detection (within ``max_jump`` px),
and falls back to rank R when there is no previous detection. After ``reacquire_after``
images in a row without the target the ``max_jump`` gate is lifted: the area nearest to
where the target was last seen is taken, wherever it is (the target moved on while it
was not seen, or the tracker did).

``selection = 'expected'`` (live mode) acquires the target wherever it is in view, with or
without other dark areas: with the camera's focal lengths fx, fy (px) and the camera's
height above the target's plane d (m) it expects the target's area to be
``target_area`` * fx * fy / d^2 px and takes, among the candidates whose size is within a
factor ``size_tolerance`` of that and whose bounding box is no longer than ``max_aspect``
times its width (a wall's edge is long and thin) and that fill at most ``max_fill`` of
it (a solid rug or box fills all of it), and (to acquire) that do not touch the image
border, the one whose size is nearest (in log ratio); once acquired it keeps the ``nearest``
gate (within the same size band). With ``border_completion`` a candidate cut by one border
(on one axis) is completed to the square box of the target: the side along the border must
be within sqrt(size_tolerance) of the expected width ``target_width`` * sqrt(fx fy) / d, more
than half of it in view, its area is compared with the expected area times the share in
view, and its centre on the cut axis is the far edge minus half the width (the centroid of
what is in view would be pulled inward); cut on two axes it is not acquired, and while
tracking its centroid is taken as it is.
Without the camera or the height (no camera_info or pose yet) it finds nothing: rank R
there picked a dark corner of the hall in the first images, and the live follower flew to
it.
"""
import math
import collections

import cv2
import numpy as np

from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.params import configure
from vision_tracking.perception.transform import intersect_plane

Detection = collections.namedtuple('Detection', 'found u v area num_areas spread',
                                   defaults=((0.0, 0.0, 0.0),))
"""found (bool); u, v (px) centroid; area (px); num_areas qualifying areas; spread: the
area's second central moments (uu, uv, vv) px² (zeros: not known), with which the pinhole
transform takes the centroid on the target's plane rather than in the image."""

NOT_FOUND = Detection(False, 0.0, 0.0, 0, 0)

SCHEMA = P.Schema('target_detector', [
    P.num('level', 0.5, 'binary threshold, fraction of full scale', '-', 0.0, 1.0),
    P.integer('connectivity', 8, choices=(4, 8), unit='-', doc='4 or 8'),
    P.integer('rank', 2, lo=1, unit='-', doc='R: the target is the R-th largest dark area'),
    P.integer('min_area', 1, lo=1, unit='px', doc="smallest area that counts (the paper's "
              'text also calls this "connectivity")'),
    P.choice('selection', 'rank', ('rank', 'nearest', 'expected'), "rank (the paper) | "
             'nearest: among areas of area_min..area_max px, the one nearest the previous '
             'detection within max_jump px (survives a moving tracker, for which R is not '
             'constant) | expected: acquire by the expected size and shape, then nearest'),
    P.nonneg('area_min', 200, 'smallest area of a candidate (nearest)', 'px'),
    P.pos('area_max', 20000, 'largest area of a candidate (nearest)', 'px'),
    P.pos('max_jump', 80.0, 'how far the target may move between images (nearest)', 'px'),
    P.integer('reacquire_after', 10, lo=1, unit='-', doc='nearest: images without the target '
              'after which the max_jump gate is lifted (the area nearest the last sighting)'),
    P.pos('target_area', 0.254, "the target's dark area seen from above (expected; the "
          "testbed's quadrotor: 3200 px at 2.4 m above it with fx 268.5)", 'm²'),
    P.num('size_tolerance', 2.0, "expected: a candidate's area within this factor of the "
          'expected one', '-', lo=1.0),
    P.num('track_tolerance', 0.0, "expected, while tracking: a candidate's area within this "
          'factor of the expected one (tighter than size_tolerance: two look-alikes touching '
          'make one area of about twice the size, not to be taken for the target; 0: '
          'size_tolerance)', '-', lo=0.0),
    P.num('track_split', 0.0, "expected, while tracking: a candidate of this factor of the "
          'expected area up to twice size_tolerance (the target and a look-alike merged into '
          'one area) is split in two by its second moments, two of the target\'s look side '
          "by side (their centres at its centroid +- d along its long axis, d^2 its variance "
          'along it beyond its variance across it), and the part nearest the last detection '
          "taken, not the whole area's centroid, which lies between the two; an area whose d "
          "is under a quarter of the target's width is one target seen obliquely (a tilted "
          'camera stretches it), a candidate as any other; 0: off', '-', lo=0.0),
    P.flag('track_motion', False, "expected, while tracking: the last detection is carried "
           "into the new image by the camera's motion between the two (its pose in tf at "
           "each image's stamp, for which an image waits when tf's latest pose is at most 30 "
           "ms older; the point on the target's plane at target_height): the areas "
           'are gated (max_jump), chosen and split around where it is now, not around its '
           "pixel in the last image (a camera that rolls 0.12 rad between two images moves "
           'the whole scene 32 px: the look-alike beside the target was nearer the old '
           'pixel); without a camera pose of that time, its pixel (off: its pixel)'),
    P.num('max_aspect', 3.0, "expected: a candidate's bounding box at most this long for its "
          'width', '-', lo=1.0),
    P.num('max_fill', 0.7, "expected: a candidate fills at most this share of its bounding box "
          "(the quadrotor's rotors and arms fill about 0.4; a rug or a box fills it all)", '-',
          0.0, 1.0),
    P.pos('target_width', 0.79, "expected: the target's width seen from above (the testbed's "
          'quadrotor: 0.79 m tip to tip, 0.63 m turned by 45 deg)', 'm'),
    P.integer('frozen_images', 0, lo=0, unit='-', doc='this many images in a row the same as '
              'the one before, pixel for pixel, and the camera is frozen: no target until an '
              "image differs (a real camera's noise never repeats; 0: off, as the testbed's "
              'noiseless camera repeats a still scene)'),
    P.flag('border_completion', True, 'expected: a candidate cut by one image border is '
           "completed: the target's bounding box is square whatever its yaw (a '+' turned by "
           '90 deg is itself), so the side along the border gives its size and the far edge '
           'its centre; such a candidate may be acquired when its size fits and more than '
           'half of it is in view'),
])


def detector_params(params=None, **overrides):
    """Checked detector params (:data:`SCHEMA`); area_max < area_min is a ConfigError."""
    p = configure(SCHEMA, params, overrides)
    if p.area_max < p.area_min:
        raise ConfigError('%s must be >= %s' % (p.label('area_max'), p.label('area_min')))
    return p


def to_gray(img, encoding):
    """Grey (H, W) uint8 of an rgb8 / bgr8 (H, W, 3) or mono8 (H, W) image."""
    if encoding == 'mono8':
        return img
    if encoding == 'rgb8':
        return cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
    if encoding == 'bgr8':
        return cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    raise ValueError('unsupported encoding %r' % encoding)


def to_rgb(img, encoding):
    """A new RGB (H, W, 3) uint8 copy of an rgb8 / bgr8 / mono8 image."""
    if encoding == 'rgb8':
        return img.copy()
    if encoding == 'bgr8':
        return np.ascontiguousarray(img[..., ::-1])
    if encoding == 'mono8':
        return np.dstack([img, img, img])
    raise ValueError('unsupported encoding %r' % encoding)


def dark_areas(gray, level, connectivity, boxes=False, labels=False):
    """Steps 2-5: (areas (M,), centroids (M, 2) as (u, v)) of the dark areas of F, and with
    ``boxes`` their bounding boxes (left, top, width, height) (M, 4) px too, and with
    ``labels`` the label image (H, W) int32 (area k is label k + 1) last.

    ``gray`` (H, W) uint8; ``level`` in [0, 1]. F = grey <= level * 255.
    """
    # BBDT (Grana) is the fastest 8-connected labelling here (0.4 ms at 640x480, 1 core);
    # OpenCV uses SAUF for 4-connectivity. CCL_GRANA is BBDT's name since OpenCV 3.3 (4.2,
    # Noetic's, has no CCL_BBDT; newer ones have both, the same algorithm).
    # THRESH_BINARY_INV: 1 where grey <= thresh; on uint8 thresh is floored, so this is
    # exactly not (grey > level * 255).
    _, F = cv2.threshold(gray, level * 255.0, 1, cv2.THRESH_BINARY_INV)
    n, lab, stats, cents = cv2.connectedComponentsWithStatsWithAlgorithm(
        F, connectivity, cv2.CV_32S, cv2.CCL_GRANA)
    out = (stats[1:, cv2.CC_STAT_AREA], cents[1:])
    if boxes:
        out += (stats[1:, [cv2.CC_STAT_LEFT, cv2.CC_STAT_TOP, cv2.CC_STAT_WIDTH,
                           cv2.CC_STAT_HEIGHT]],)
    if labels:
        out += (lab,)
    return out


def spread(labels, box, k):
    """Second central moments (uu, uv, vv) px² of area ``k`` (label k + 1) whose bounding
    box is ``box`` (left, top, width, height)."""
    x, y, w, h = (int(b) for b in box)
    m = cv2.moments((labels[y:y + h, x:x + w] == k + 1).astype(np.uint8), binaryImage=True)
    if m['m00'] <= 0:
        return (0.0, 0.0, 0.0)
    return (m['mu20'] / m['m00'], m['mu11'] / m['m00'], m['mu02'] / m['m00'])


def expected_area(target_area, fx, fy, distance):
    """The area (px) of a flat ``target_area`` (m²) seen straight down from ``distance`` m
    by a camera of focal lengths fx, fy (px); None when the distance is not positive."""
    if not (distance > 0 and fx > 0 and fy > 0):
        return None
    return target_area * fx * fy / (distance * distance)


def algorithm1(gray, level, connectivity, rank, min_area):
    """The paper's Algorithm 1 on one grey image (H, W) uint8: a Detection. ``level``
    (fraction of full scale), ``connectivity`` (4 or 8), ``rank`` (R), ``min_area`` (px):
    :data:`SCHEMA`'s, whose defaults are the paper's."""
    areas, cents = dark_areas(gray, level, connectivity)
    keep = np.nonzero(areas >= min_area)[0]
    if len(keep) < rank:
        return Detection(False, 0.0, 0.0, 0, len(keep))
    # stable sort, largest first: ties go to the lower label (first in raster order)
    order = keep[np.argsort(-areas[keep], kind='stable')]
    i = order[rank - 1]
    return Detection(True, float(cents[i, 0]), float(cents[i, 1]), int(areas[i]), len(keep))


class TargetDetector(object):
    """Algorithm 1 with an optional selection that survives a moving tracker.

    Params: :data:`SCHEMA` (dict, Params or keywords). ``detect(gray)`` -> Detection;
    keeps the previous detection for ``selection = 'nearest'``; ``reset()`` forgets it.
    ``misses``: images in a row without the target.
    """

    def __init__(self, params=None, **overrides):
        self.p = detector_params(params, **overrides)
        self.reset()

    def reset(self):
        self.previous = None
        self.view = None          # the View of the image of the previous detection
        self.misses = 0
        self.t = None
        self.last_gray = None     # the image before (frozen_images)
        self.repeats = 0          # images in a row the same as the one before
        self.frozen = False

    #: what may change while it runs (dynamic_reconfigure): the threshold and the windows
    TUNABLE = ('level', 'min_area', 'area_min', 'area_max', 'max_jump', 'target_area',
               'size_tolerance', 'max_aspect', 'max_fill', 'target_width')

    def tune(self, changes):
        """Take new values of :data:`TUNABLE` params (dict, each already checked); a
        combination that cannot hold (area_max < area_min) is a ConfigError and changes
        nothing."""
        bad = [k for k in changes if k not in self.TUNABLE]
        if bad:
            raise KeyError('%s cannot be tuned while running' % ', '.join(bad))
        p = detector_params(dict(self.p, **changes))
        self.p.update(p)

    def step(self, t, gray, expected=None, view=None):
        """``detect`` of an image stamped ``t`` (s); time going back (a bag looped) resets
        the detector first; with ``frozen_images``, a frozen camera gives no target
        (:attr:`frozen`). Returns (Detection, True if it was reset)."""
        back = self.t is not None and t < self.t
        if back:
            self.reset()
        self.t = t
        if self.p.frozen_images > 0:
            same = self.last_gray is not None and self.last_gray.shape == gray.shape and \
                np.array_equal(self.last_gray, gray)
            self.repeats = self.repeats + 1 if same else 0
            self.last_gray = gray.copy()
            self.frozen = self.repeats >= self.p.frozen_images
            if self.frozen:
                self.misses += 1
                return Detection(False, 0.0, 0.0, 0, 0), back
        return self.detect(gray, expected, view), back

    def detect(self, gray, expected=None, view=None):
        """The Detection in ``gray`` (H, W) uint8; ``expected``: the target's expected area
        (px, see :func:`expected_area`; selection 'expected'); ``view``: the camera of this
        image, a :class:`View` (``track_motion``; None: not known)."""
        p = self.p
        if p.selection == 'expected':
            if not expected:
                return Detection(False, 0.0, 0.0, 0, 0)      # no size to expect yet
            det = self._expected(gray, expected, self._carried(view))
        elif p.selection == 'rank' or self.previous is None:
            det = algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)
            if det.found and p.selection == 'nearest' and \
                    not p.area_min <= det.area <= p.area_max:
                det = Detection(False, 0.0, 0.0, 0, det.num_areas)
        else:
            areas, cents = dark_areas(gray, p.level, p.connectivity)
            keep = np.nonzero(areas >= p.min_area)[0]
            cand = keep[(areas[keep] >= p.area_min) & (areas[keep] <= p.area_max)]
            det = Detection(False, 0.0, 0.0, 0, len(keep))
            if len(cand):
                d = np.hypot(cents[cand, 0] - self.previous[0],
                             cents[cand, 1] - self.previous[1])
                j = int(np.argmin(d))
                if d[j] <= p.max_jump or self.misses >= p.reacquire_after:
                    i = cand[j]
                    det = Detection(True, float(cents[i, 0]), float(cents[i, 1]),
                                    int(areas[i]), len(keep))
        if det.found:
            self.previous = (det.u, det.v)
            self.view = view
            self.misses = 0
        else:
            self.misses += 1
        return det

    def _carried(self, view):
        """(u, v) px: the previous detection where it is in an image seen from ``view``
        (``track_motion``, both views known), else its pixel in its own image; None before
        the first."""
        if self.previous is None:
            return None
        if not self.p.track_motion or view is None or self.view is None:
            return self.previous
        try:
            return carried(self.view, view, *self.previous)
        except ValueError:
            return self.previous

    def _expected(self, gray, expected, ref):
        """The detection by expected size and shape; ``ref`` (u, v) px: where the last
        detection is in this image (tracking: the areas around it), or None."""
        p = self.p
        areas, cents, box, labels = dark_areas(gray, p.level, p.connectivity, boxes=True,
                                               labels=True)
        keep = np.nonzero(areas >= p.min_area)[0]
        b = box[keep]
        cents = cents[keep].copy()
        h, w = gray.shape[:2]
        # which candidates touch the border, on which axis
        lo = np.stack([b[:, 0] <= 0, b[:, 1] <= 0], axis=1)
        hi = np.stack([b[:, 0] + b[:, 2] >= w, b[:, 1] + b[:, 3] >= h], axis=1)
        cut = lo | hi
        whole = ~cut.any(axis=1)
        share = np.ones(len(keep))          # share of the (completed) box in view
        completed = np.zeros(len(keep), bool)
        if p.border_completion:
            width = math.sqrt(expected * p.target_width ** 2 / p.target_area)   # px
            for k in np.nonzero(cut[:, 0] ^ cut[:, 1])[0]:
                a = 0 if cut[k, 0] else 1              # the cut axis (0: u, 1: v)
                if lo[k, a] and hi[k, a]:
                    continue                           # cut at both ends: no far edge
                side = float(b[k, 3 - a])              # the extent along the border
                seen = float(b[k, 2 + a])
                if abs(math.log(side / width)) > 0.5 * math.log(p.size_tolerance) or \
                        seen <= 0.5 * side:
                    continue
                if lo[k, a]:                           # far edge at the high end
                    cents[k, a] = b[k, a] + seen - 0.5 - 0.5 * side
                else:
                    cents[k, a] = b[k, a] - 0.5 + 0.5 * side
                share[k] = seen / side
                completed[k] = True
        signed = np.log(np.maximum(areas[keep], 1) / (float(expected) * share))
        ratio = np.abs(signed)
        wh = b[:, 2:]
        aspect = wh.max(axis=1) / np.maximum(wh.min(axis=1), 1)
        fill = areas[keep] / np.maximum(wh[:, 0] * wh[:, 1], 1)
        shaped = (aspect <= p.max_aspect) & (fill <= p.max_fill)
        ok = (ratio <= math.log(p.size_tolerance)) & shaped
        single = ok.copy()
        tracking = ref is not None and self.misses < p.reacquire_after
        merged = np.zeros(len(keep), bool)
        if not tracking:
            # to acquire, the area must be whole or completed: a wall's corner cut by the
            # image border can look like anything
            ok &= whole | completed
        else:
            if p.track_split > 0:
                # two of the target's look side by side: up to twice the largest single area
                merged = shaped & (signed >= math.log(p.track_split)) & \
                    (signed <= math.log(2.0 * p.size_tolerance))
            if p.track_tolerance > 0:
                ok &= ratio <= math.log(max(p.track_tolerance, 1.0))
                single &= ok
            ok |= merged
        cand, score = np.nonzero(ok)[0], ratio[ok]
        if not len(cand):
            return Detection(False, 0.0, 0.0, 0, len(keep))
        centre = cents[cand].copy()
        parts = {}
        if tracking:
            d = np.zeros(len(cand))
            for j in np.nonzero(merged[cand])[0]:
                parts[j] = self._split(labels, b[cand[j]], keep[cand[j]], expected, ref)
                if parts[j] is not None:
                    centre[j] = parts[j]
                elif not single[cand[j]]:
                    d[j] = np.inf            # not two side by side, and too large for one
            d += np.hypot(centre[:, 0] - ref[0], centre[:, 1] - ref[1])
            j = int(np.argmin(d))
            if d[j] > p.max_jump:
                return Detection(False, 0.0, 0.0, 0, len(keep))
        else:
            j = int(np.argmin(score))
        i = cand[j]
        if parts.get(j) is not None:
            return Detection(True, float(centre[j, 0]), float(centre[j, 1]),
                             int(areas[keep[i]]), len(keep))
        # a completed area's moments would be those of its part in view: none then
        sp = (0.0, 0.0, 0.0) if completed[i] else spread(labels, b[i], keep[i])
        return Detection(True, float(cents[i, 0]), float(cents[i, 1]), int(areas[keep[i]]),
                         len(keep), sp)

    def _split(self, labels, box, k, expected, ref):
        """(u, v) px of the part of the merged area ``k`` (label k + 1, bounding box ``box``)
        nearest ``ref`` (the last detection, px): two of the target's look side by side,
        their centres at the area's centroid +- d along its long axis, d^2 the area's
        variance along that axis beyond its variance across it (one target's, if its look
        is the same turned any way: the testbed's quadrotor, 414 against 426 px^2 at 2.4
        m). None when d is under :data:`SPLIT_MIN` of the target's width: not two side by
        side, but one target seen obliquely (a camera tilted 0.5 rad stretches it to 1.5
        times its area, d 0.16-0.19 of its width), taken whole."""
        x, y, w, h = (int(c) for c in box)
        m = cv2.moments((labels[y:y + h, x:x + w] == k + 1).astype(np.uint8), binaryImage=True)
        width = math.sqrt(expected * self.p.target_width ** 2 / self.p.target_area)   # px
        if m['m00'] > 0:
            c = np.array([x + m['m10'] / m['m00'], y + m['m01'] / m['m00']])
            cov = np.array([[m['mu20'], m['mu11']], [m['mu11'], m['mu02']]]) / m['m00']
            lam, vec = np.linalg.eigh(cov)                 # ascending
            d2 = lam[1] - lam[0]
            if d2 >= (SPLIT_MIN * width) ** 2:
                e = vec[:, 1] * math.sqrt(d2)
                a, b = c + e, c - e
                prev = np.asarray(ref, dtype=float)
                return a if np.linalg.norm(a - prev) <= np.linalg.norm(b - prev) else b
        return None


#: a merged area is split only when d, half the distance between its halves' centres, is
#: at least this share of the target's width (a look-alike 0.45 m from the target: 0.28;
#: one target stretched by a camera tilted 0.5 rad: 0.16-0.19)
SPLIT_MIN = 0.25

View = collections.namedtuple('View', 'K R t height')
"""A camera's view of the target's plane: intrinsics ``K`` (3, 3), the optical frame's
rotation ``R`` (3, 3) and position ``t`` (3,) in map (m), the plane's ``height`` z (m)."""


class ViewWait(object):
    """One image held until the camera's pose at its stamp is known (``track_motion``): a
    localization that matches the scan taken with the image (the testbed's scan matcher)
    puts that instant's pose in tf only after the image has come; carried by the latest
    pose instead, the last detection would move by the wrong motion (a tracker braking hard
    rolls its camera so fast that the scene moves about 60 px between two images).

    ``offer(stamp, item, reached, latest)`` -> the items to detect in now, in order: the one
    held before (its pose never came: with what is known), then ``item`` (an image stamped
    ``stamp`` s) unless it is held: not ``reached`` (no pose at its stamp yet) while the
    ``latest`` pose's stamp (s, or None) is within ``slack`` s before it (its pose is due; a
    pose stream further behind, or none, is not waited for). ``pose(t)`` -> the held item
    once a pose stamped t >= its stamp has come, else nothing. At most one is held."""

    def __init__(self, slack):
        self.slack = float(slack)
        self.held = None                 # (stamp s, item)

    def offer(self, stamp, item, reached, latest):
        out = [] if self.held is None else [self.held[1]]
        self.held = None
        if not reached and latest is not None and stamp - self.slack <= latest < stamp:
            self.held = (stamp, item)
        else:
            out.append(item)
        return out

    def pose(self, t):
        if self.held is None or t < self.held[0] - 1e-9:
            return []
        item, self.held = self.held[1], None
        return [item]


def carried(before, now, u, v):
    """(u, v) px: the point of the target's plane at pixel (u, v) of an image seen from
    ``before`` (a :class:`View`), in an image seen from ``now``: its ray meets the plane,
    and that point is projected (pinhole, no distortion). ValueError when the ray misses
    the plane or the point is behind the camera now."""
    P = intersect_plane(before.K, before.R, before.t, u, v, before.height)
    q = np.asarray(now.R, dtype=float).T @ (P - np.asarray(now.t, dtype=float))
    if q[2] <= 1e-6:
        raise ValueError('the point is behind the camera')
    h = np.asarray(now.K, dtype=float) @ (q / q[2])
    return float(h[0]), float(h[1])


def draw_cross(img, u, v, size=12, color=(255, 0, 0), thickness=2):
    """Draw the paper's red cross (Fig. 4) at (u, v) on an RGB (H, W, 3) image, in place."""
    c = (int(round(u)), int(round(v)))
    cv2.line(img, (c[0] - size, c[1] - size), (c[0] + size, c[1] + size), color, thickness)
    cv2.line(img, (c[0] - size, c[1] + size), (c[0] + size, c[1] - size), color, thickness)
    return img
