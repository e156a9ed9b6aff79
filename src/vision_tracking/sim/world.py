"""The indoor world: loaded from a YAML data file, built into PyBullet and into meshes.

World file format (see ``config/worlds/indoor.yaml``)::

    ground: {size: [sx, sy], color: [r, g, b]}        # metres, colours in [0, 1]
    boxes:
      - {name: wall_s, center: [x, y, z], size: [sx, sy, sz], yaw: 0.0,
         color: [r, g, b]}

All coordinates are in the ``world`` frame (REP-103: x east, y north, z up, metres).
Box ``center`` is the centre of the box, ``size`` its full extents, ``yaw`` in rad.
"""
import math

import cv2
import numpy as np
import yaml

from vision_tracking import environment
from vision_tracking.config import ConfigError, existing_file, positive, vector, finite
from vision_tracking.geometry import rpy_to_matrix
from vision_tracking.sim.raster import Mesh, box_mesh

# Collision groups: the static world is group 1; each quadrotor gets a bit of its own
# so that its lidar can ignore its own body.
WORLD_GROUP = 1


class Box(object):
    """An axis-aligned (up to a yaw) static box of the world."""

    __slots__ = ('name', 'center', 'size', 'yaw', 'color')

    def __init__(self, name, center, size, yaw, color):
        self.name = name
        self.center = np.asarray(center, dtype=float)
        self.size = np.asarray(size, dtype=float)
        self.yaw = float(yaw)
        self.color = tuple(color)


class World(object):
    """The world's data: a ground plane and a list of boxes.

    ``ground_size`` (2,) m, ``ground_color`` (3,) in [0, 1], ``boxes`` a list of :class:`Box`.
    """

    def __init__(self, ground_size, ground_color, boxes, name='world'):
        self.ground_size = tuple(ground_size)
        self.ground_color = tuple(ground_color)
        self.boxes = list(boxes)
        self.name = name

    def footprints(self):
        """(N, 4) x_min, y_min, x_max, y_max (m) of each box seen from above (yaw included)."""
        out = []
        for b in self.boxes:
            c, s = abs(math.cos(b.yaw)), abs(math.sin(b.yaw))
            hx = (c * b.size[0] + s * b.size[1]) / 2
            hy = (s * b.size[0] + c * b.size[1]) / 2
            out.append((b.center[0] - hx, b.center[1] - hy, b.center[0] + hx, b.center[1] + hy))
        return np.array(out, dtype=float).reshape(-1, 4)

    def overhead(self, clearance):
        """[(cx, cy, half_x, half_y, yaw)] (m, rad) of the boxes whose underside is at least
        ``clearance`` m above the ground: what a target that tall passes under, hidden from
        a camera above (a shelf, a canopy; their posts and walls reach the ground)."""
        return [(float(b.center[0]), float(b.center[1]), float(b.size[0]) / 2,
                 float(b.size[1]) / 2, float(b.yaw)) for b in self.boxes
                if b.center[2] - b.size[2] / 2 >= clearance]

    def interior(self, margin=0.0, seed=None, resolution=0.05):
        """x_min, y_min, x_max, y_max (m) of the room around ``seed`` (x, y; default: the
        middle of the boxes' extent), ``margin`` m in from its walls: the boxes' footprints
        drawn on a ``resolution`` m grid over the ground, the free cells flood-filled from
        the seed, their extent's sides snapped to the box faces within two cells. A world
        without walls around the seed: the ground's extent."""
        sx, sy = self.ground_size
        x0, y0 = -sx / 2.0, -sy / 2.0
        n = (int(math.ceil(sy / resolution)), int(math.ceil(sx / resolution)))
        grid = np.zeros(n, np.uint8)
        for b in self.boxes:
            c, s_ = math.cos(b.yaw), math.sin(b.yaw)
            hx, hy = b.size[0] / 2, b.size[1] / 2
            corners = [(b.center[0] + c * u - s_ * v, b.center[1] + s_ * u + c * v)
                       for u, v in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
            px = np.round((np.array(corners) - (x0, y0)) / resolution * 16).astype(np.int32)
            cv2.fillPoly(grid, [px], 1, lineType=cv2.LINE_8, shift=4)
        f = self.footprints()
        if seed is None:
            seed = ((f[:, 0].min() + f[:, 2].max()) / 2, (f[:, 1].min() + f[:, 3].max()) / 2) \
                if len(f) else (0.0, 0.0)
        col, row = (int((seed[0] - x0) / resolution), int((seed[1] - y0) / resolution))
        if not (0 <= row < n[0] and 0 <= col < n[1]) or grid[row, col]:
            raise ConfigError('world %s: the point (%.2f, %.2f) is not free ground inside it'
                              % (self.name, seed[0], seed[1]))
        mask = np.zeros((n[0] + 2, n[1] + 2), np.uint8)
        cv2.floodFill(grid, mask, (col, row), 2, flags=4)
        rows, cols = np.nonzero(grid == 2)
        box = [x0 + cols.min() * resolution, y0 + rows.min() * resolution,
               x0 + (cols.max() + 1) * resolution, y0 + (rows.max() + 1) * resolution]
        # snap each side to the nearest box face (the walls' inner faces) within two cells
        faces = ([f[:, 2]], [f[:, 3]], [f[:, 0]], [f[:, 1]])
        for i, (vals,) in enumerate(faces):
            near = vals[np.abs(vals - box[i]) <= 2 * resolution] if len(vals) else vals
            if len(near):
                box[i] = float(near[np.argmin(np.abs(near - box[i]))])
        box = [box[0] + margin, box[1] + margin, box[2] - margin, box[3] - margin]
        if box[0] >= box[2] or box[1] >= box[3]:
            raise ConfigError('world %s: nothing is left inside its walls %g m in'
                              % (self.name, margin))
        return tuple(float(v) for v in box)

    def meshes(self):
        """Render meshes in the world frame: the ground first, then every box."""
        sx, sy = self.ground_size
        ground = Mesh(
            np.array([[-sx / 2, -sy / 2, 0], [sx / 2, -sy / 2, 0],
                      [sx / 2, sy / 2, 0], [-sx / 2, sy / 2, 0]], dtype=float),
            [np.array([0, 1, 2, 3])], np.array([[0, 0, 1.0]]), [self.ground_color])
        out = [ground]
        for b in self.boxes:
            R = rpy_to_matrix(0, 0, b.yaw)
            out.append(box_mesh(b.size, b.color).transformed(R, b.center))
        return out

    def build(self, client):
        """Create the ground and the boxes as static bodies in PyBullet ``client``.

        Returns the list of body ids.
        """
        p = environment.pybullet()
        ids = []
        plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=[self.ground_size[0] / 2,
                                                             self.ground_size[1] / 2, 0.001],
                                  rgbaColor=list(self.ground_color) + [1],
                                  physicsClientId=client)
        ids.append(p.createMultiBody(0, plane, vis, [0, 0, 0], physicsClientId=client))
        for b in self.boxes:
            half = (b.size / 2).tolist()
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half,
                                      rgbaColor=list(b.color) + [1], physicsClientId=client)
            quat = p.getQuaternionFromEuler([0, 0, b.yaw])
            ids.append(p.createMultiBody(0, col, vis, b.center.tolist(), quat,
                                         physicsClientId=client))
        for i in ids:
            p.setCollisionFilterGroupMask(i, -1, WORLD_GROUP, 0xFFFF, physicsClientId=client)
        return ids


def _color(name, value):
    c = vector(name, value, 3)
    for x in c:
        if not 0.0 <= x <= 1.0:
            raise ConfigError('%s must be 3 numbers in [0, 1], got %r' % (name, value))
    return c


def parse_world(data, source='world'):
    """Build a :class:`World` from the parsed YAML ``data`` (a dict); raise ConfigError."""
    if not isinstance(data, dict):
        raise ConfigError('%s: a world file must be a mapping, got %r' % (source, type(data)))
    ground = data.get('ground', {})
    if not isinstance(ground, dict):
        raise ConfigError('%s: ground must be a mapping' % source)
    gsize = vector('%s: ground.size' % source, ground.get('size', [40.0, 40.0]), 2)
    for v in gsize:
        positive('%s: ground.size' % source, v)
    gcolor = _color('%s: ground.color' % source, ground.get('color', [0.85, 0.85, 0.85]))
    boxes = []
    raw = data.get('boxes', [])
    if not isinstance(raw, list):
        raise ConfigError('%s: boxes must be a list' % source)
    for i, b in enumerate(raw):
        if not isinstance(b, dict):
            raise ConfigError('%s: boxes[%d] must be a mapping' % (source, i))
        name = str(b.get('name', 'box%d' % i))
        where = '%s: box %s' % (source, name)
        center = vector(where + ' center', b.get('center'), 3)
        size = vector(where + ' size', b.get('size'), 3)
        for v in size:
            positive(where + ' size', v)
        yaw = finite(where + ' yaw', b.get('yaw', 0.0))
        color = _color(where + ' color', b.get('color', [0.8, 0.8, 0.8]))
        boxes.append(Box(name, center, size, yaw, color))
    return World(gsize, gcolor, boxes, name=str(data.get('name', source)))


def load_world(path, param='world_file'):
    """Load the world YAML file at ``path``; a missing or bad file raises ConfigError
    naming ``param``."""
    existing_file(param, path)
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise ConfigError('%s: %s is not valid YAML: %s' % (param, path, e))
    return parse_world(data, source='%s (%s)' % (param, path))
