"""Synthetic 2D lidar scans of polygonal worlds, for the scan matcher tests."""

import numpy as np

ANGLES = np.radians(-135) + np.radians(270) / 1080 * np.arange(1081)


def box_segments(cx, cy, w, h):
    x0, x1, y0, y1 = cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2
    return [((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)),
            ((x0, y1), (x0, y0))]


def room():
    """A 10 x 8 m room with pillars and a partition (like the testbed's map)."""
    segs = box_segments(0, 0, 10, 8)
    for c in [(-2.5, 1.5), (2.0, -1.8), (3.2, 2.5), (-3.5, -2.6)]:
        segs += box_segments(c[0], c[1], 0.4, 0.4)
    segs += box_segments(1.0, 3.0, 3.0, 0.15)
    return segs


def corridor(length=40.0, width=2.0):
    """Two parallel walls along x: position along x cannot be fixed."""
    return [((-length / 2, -width / 2), (length / 2, -width / 2)),
            ((-length / 2, width / 2), (length / 2, width / 2))]


def cast(pose, segments, angles=ANGLES, r_max=30.0, noise=0.0, rng=None):
    """Ranges (N,) from ``pose`` (x, y, yaw) to the nearest segment; +inf for none."""
    x, y, yaw = pose
    d = np.stack([np.cos(angles + yaw), np.sin(angles + yaw)], 1)
    best = np.full(len(angles), np.inf)
    for (ax, ay), (bx, by) in segments:
        e = np.array([bx - ax, by - ay])
        w = np.array([ax - x, ay - y])
        den = d[:, 0] * e[1] - d[:, 1] * e[0]
        with np.errstate(divide='ignore', invalid='ignore'):
            t = (w[0] * e[1] - w[1] * e[0]) / den
            u = (w[0] * d[:, 1] - w[1] * d[:, 0]) / den
        hit = (np.abs(den) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
        best = np.where(hit & (t < best), t, best)
    best[best > r_max] = np.inf
    if noise > 0:
        rng = rng or np.random.default_rng(0)
        best = best + rng.normal(0, noise, len(best))
    return best


def points(ranges, angles=ANGLES):
    ok = np.isfinite(ranges)
    return np.stack([ranges[ok] * np.cos(angles[ok]), ranges[ok] * np.sin(angles[ok])], 1)
