"""Target paths: closed or open 2D curves walked at constant speed.

Every path is a dense polyline re-parameterized by arc length, so ``at(s)`` gives the
point and unit tangent at distance ``s`` (m) along it. Coordinates are in the world/map
frame (m).
"""
import math

import numpy as np
import yaml

from vision_tracking.config import ConfigError, existing_file, positive, vector

SHAPES = ('rectangle', 'circle', 'figure8', 'star', 'random', 'waypoints')


class Path2D(object):
    """A polyline ``points`` (N, 2) walked by arc length; ``closed`` joins its ends."""

    def __init__(self, points, closed=True, name='path'):
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2:
            raise ConfigError('%s needs at least 2 points (x, y)' % name)
        if closed and np.linalg.norm(pts[0] - pts[-1]) > 1e-9:
            pts = np.vstack([pts, pts[:1]])
        seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        keep = np.concatenate([[True], seg > 1e-12])
        pts = pts[keep]
        seg = seg[seg > 1e-12]
        self.points = pts
        self.closed = closed
        self.name = name
        self.s = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(self.s[-1])

    def at(self, s):
        """(point (2,), unit tangent (2,)) at arc length ``s``, clamped to [0, length]."""
        s = min(max(s, 0.0), self.length)
        i = int(np.searchsorted(self.s, s, side='right')) - 1
        i = min(max(i, 0), len(self.points) - 2)
        a, b = self.points[i], self.points[i + 1]
        L = self.s[i + 1] - self.s[i]
        f = (s - self.s[i]) / L
        return a + f * (b - a), (b - a) / L

    @property
    def start(self):
        return self.points[0].copy()


def rectangle(center, size):
    """Counter-clockwise rectangle from its (min x, min y) corner (the paper's path)."""
    cx, cy = center
    w, h = size
    x0, x1, y0, y1 = cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2
    return Path2D([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], closed=True, name='rectangle')


def circle(center, radius, n=720):
    """Counter-clockwise circle starting at its lowest point (min y)."""
    a = -math.pi / 2 + np.arange(n) * 2 * math.pi / n
    return Path2D(np.stack([center[0] + radius * np.cos(a),
                            center[1] + radius * np.sin(a)], 1), True, 'circle')


def figure8(center, size, n=1440):
    """A figure eight (lemniscate of Gerono) of extents ``size`` (w, h), from its centre."""
    t = np.arange(n) * 2 * math.pi / n
    return Path2D(np.stack([center[0] + size[0] / 2 * np.sin(t),
                            center[1] + size[1] / 2 * np.sin(2 * t)], 1), True, 'figure8')


def star(center, size, points=5):
    """A closed star polygon {points/2} inscribed in the ellipse of extents ``size`` (w, h)
    around ``center``, from its top vertex: a sharp turn at each vertex (144 degrees for
    five points on a circle); its edges cross near the centre."""
    k = np.arange(points) * 2 * (2 * math.pi / points) + math.pi / 2
    return Path2D(np.stack([center[0] + size[0] / 2 * np.cos(k),
                            center[1] + size[1] / 2 * np.sin(k)], 1), True, 'star')


def random_path(center, size, length, min_radius, seed, step=0.02, wander=1.0):
    """An open path of ``length`` m that wanders inside the box ``size`` (w, h) around
    ``center`` from its centre, seeded by ``seed``: its curvature a Gauss-Markov process
    (correlation length ``wander`` m, standard deviation 0.35/``min_radius``) within
    +-1/``min_radius`` (its sharpest turn), and
    at the curvature limit towards the centre wherever the next ``min_radius`` m would
    leave the box. Points every ``step`` m."""
    rng = np.random.default_rng([int(seed), 4242])
    kmax = 1.0 / min_radius
    half = np.array(size, dtype=float) / 2.0
    c = np.array(center, dtype=float)
    pos, heading, kappa = c.copy(), float(rng.uniform(-math.pi, math.pi)), 0.0
    a = math.exp(-step / wander)
    pts = [pos.copy()]
    for _ in range(int(math.ceil(length / step))):
        kappa = a * kappa + math.sqrt(1.0 - a * a) * 0.35 * kmax * float(rng.standard_normal())
        kappa = min(max(kappa, -kmax), kmax)
        ahead = pos + min_radius * np.array([math.cos(heading), math.sin(heading)])
        if np.any(np.abs(ahead - c) > half - min_radius):
            # turn towards the centre, as sharply as allowed
            to_c = math.atan2(c[1] - pos[1], c[0] - pos[0])
            kappa = kmax if math.sin(to_c - heading) >= 0 else -kmax
        heading += kappa * step
        pos = pos + step * np.array([math.cos(heading), math.sin(heading)])
        pts.append(pos.copy())
    return Path2D(np.array(pts), False, 'random')


def load_waypoints(path):
    """(points (N, 2), closed) from a YAML file ``{waypoints: [[x, y], ...], closed: bool}``."""
    existing_file('~waypoints_file', path)
    with open(path) as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or 'waypoints' not in data:
        raise ConfigError('~waypoints_file %s must hold a mapping with a waypoints list'
                          % path)
    pts = [vector('~waypoints_file: waypoints[%d]' % i, p, 2)
           for i, p in enumerate(data['waypoints'])]
    return pts, bool(data.get('closed', False))


def make_path(shape, center, size, radius, waypoints_file=None, random=None):
    """The named path (``center`` (2,) m, ``size`` (2,) m, ``radius`` m: the target
    driver's params; :func:`vision_tracking.control.driver.target_path` takes its
    defaults; ``random``: (length m, min_radius m, seed) of the random path); a bad shape
    or size raises ConfigError naming the param."""
    center = vector('~center', center, 2)
    if shape == 'rectangle':
        return rectangle(center, [positive('~size', s) for s in vector('~size', size, 2)])
    if shape == 'circle':
        return circle(center, positive('~radius', radius))
    if shape == 'figure8':
        return figure8(center, [positive('~size', s) for s in vector('~size', size, 2)])
    if shape == 'star':
        return star(center, [positive('~size', s) for s in vector('~size', size, 2)])
    if shape == 'random':
        length, min_radius, seed = random
        size = [positive('~size', s) for s in vector('~size', size, 2)]
        if 2.5 * positive('~random/min_radius', min_radius) > min(size):
            raise ConfigError('~random/min_radius %g is too large for ~size %s (at most '
                              'min(size) / 2.5)' % (min_radius, size))
        return random_path(center, size, positive('~random/length', length), min_radius, seed)
    if shape == 'waypoints':
        pts, closed = load_waypoints(waypoints_file)
        return Path2D(pts, closed, 'waypoints')
    raise ConfigError('~path must be one of %s or teleop, got %r' % (', '.join(SHAPES), shape))
