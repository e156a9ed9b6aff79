"""A small flat-shaded polygon rasterizer for the downward camera.

PyBullet's TinyRenderer costs 50-65 ms per 640x480 frame on a 2-core machine with no
GPU, which caps the whole simulator below real time at 20 Hz. The scene here is made of
convex polyhedra (boxes, prisms) seen by a pinhole camera, so it can be drawn exactly,
face by face, with ``cv2.fillConvexPoly``: back faces culled, faces clipped against the
near plane and the image borders, objects painted far to near. That costs a few
milliseconds per frame.

Conventions: the camera frame is the ``_optical`` frame (REP-103: z forward, x right,
y down); a point (X, Y, Z) in it projects to pixel u = fx X / Z + cx, v = fy Y / Z + cy,
where integer (u, v) is the centre of a pixel (OpenCV's convention). Colours are RGB in
[0, 1]; the output is an (H, W, 3) uint8 RGB image, or with ``gray`` an (H, W) uint8
image equal to OpenCV's RGB -> grey conversion of it (hector's downward camera is L8):
a third of the memory written, and no conversion.
"""
import math

import cv2
import numpy as np

_SHIFT = 4                 # fixed-point bits for sub-pixel polygon vertices
_SCALE = float(1 << _SHIFT)


class Mesh(object):
    """A convex polyhedron (or a single polygon) with flat-coloured faces.

    ``vertices`` (N, 3) m; ``faces`` a list of index arrays, counter-clockwise seen from
    outside; ``normals`` (F, 3) outward unit normals; ``colors`` a list of F RGB triples.
    """

    __slots__ = ('vertices', 'faces', 'normals', 'colors')

    def __init__(self, vertices, faces, normals, colors):
        self.vertices = np.asarray(vertices, dtype=float)
        self.faces = [np.asarray(f, dtype=int) for f in faces]
        self.normals = np.asarray(normals, dtype=float)
        self.colors = [tuple(c) for c in colors]

    def transformed(self, R, t):
        """This mesh moved by rotation ``R`` (3, 3) and translation ``t`` (3,)."""
        return Mesh(self.vertices @ np.asarray(R).T + t, self.faces,
                    self.normals @ np.asarray(R).T, self.colors)


def box_mesh(size, color, center=(0.0, 0.0, 0.0)):
    """A box of full extents ``size`` (3,) m centred at ``center``, one colour."""
    hx, hy, hz = np.asarray(size, dtype=float) / 2
    c = np.asarray(center, dtype=float)
    v = np.array([[-hx, -hy, -hz], [hx, -hy, -hz], [hx, hy, -hz], [-hx, hy, -hz],
                  [-hx, -hy, hz], [hx, -hy, hz], [hx, hy, hz], [-hx, hy, hz]]) + c
    faces = [[4, 5, 6, 7], [3, 2, 1, 0], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    normals = [[0, 0, 1], [0, 0, -1], [0, -1, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0]]
    return Mesh(v, faces, normals, [color] * 6)


def prism_mesh(radius, height, color, center=(0.0, 0.0, 0.0), sides=16):
    """A vertical regular prism (a cylinder of ``sides`` facets), radius and height in m."""
    c = np.asarray(center, dtype=float)
    a = np.arange(sides) * 2 * math.pi / sides
    ring = np.stack([radius * np.cos(a), radius * np.sin(a), np.zeros(sides)], axis=1)
    bottom = ring + c - [0, 0, height / 2]
    top = ring + c + [0, 0, height / 2]
    v = np.vstack([bottom, top])
    faces = [list(range(sides, 2 * sides)), list(range(sides - 1, -1, -1))]
    normals = [[0, 0, 1], [0, 0, -1]]
    for i in range(sides):
        j = (i + 1) % sides
        faces.append([i, j, sides + j, sides + i])
        mid = (a[i] + a[j]) / 2
        normals.append([math.cos(mid), math.sin(mid), 0])
    return Mesh(v, faces, normals, [color] * len(faces))


def merge_meshes(meshes):
    """One mesh holding the faces of all ``meshes`` (drawn as one object)."""
    verts, faces, normals, colors = [], [], [], []
    offset = 0
    for m in meshes:
        verts.append(m.vertices)
        faces.extend(f + offset for f in m.faces)
        normals.append(m.normals)
        colors.extend(m.colors)
        offset += len(m.vertices)
    return Mesh(np.vstack(verts), faces, np.vstack(normals), colors)


def _clip(poly, plane):
    """Sutherland-Hodgman: keep the part of ``poly`` (K, 3) where plane . [p, 1] >= 0."""
    d = poly @ plane[:3] + plane[3]
    out = []
    k = len(poly)
    for i in range(k):
        j = (i + 1) % k
        pi, pj, di, dj = poly[i], poly[j], d[i], d[j]
        if di >= 0:
            out.append(pi)
        if (di >= 0) != (dj >= 0):
            out.append(pi + (pj - pi) * (di / (di - dj)))
    return np.array(out) if len(out) >= 3 else None


def to_gray(rgb):
    """(F, 1) int grey levels of (F, 3) 0-255 RGB colours, exactly as cv2.cvtColor's."""
    px = np.asarray(rgb, dtype=np.uint8).reshape(1, -1, 3)
    return cv2.cvtColor(px, cv2.COLOR_RGB2GRAY).reshape(-1, 1).astype(int)


class RasterCamera(object):
    """Pinhole camera that rasterizes meshes into an RGB image.

    ``width``, ``height`` px; ``fx``, ``fy``, ``cx``, ``cy`` px; ``near`` m.
    Lighting: colour * (ambient + diffuse * max(0, n . l)), ``light`` the unit direction
    towards the light in the world frame.
    """

    def __init__(self, width, height, fx, fy, cx, cy, near=0.05, ambient=0.72,
                 diffuse=0.28, light=(0.3, 0.2, 0.93), background=(0.55, 0.6, 0.7)):
        self.width, self.height = int(width), int(height)
        self.fx, self.fy, self.cx, self.cy = float(fx), float(fy), float(cx), float(cy)
        self.near = float(near)
        self.ambient, self.diffuse = float(ambient), float(diffuse)
        direction = np.asarray(light, dtype=float)
        self.light = direction / np.linalg.norm(direction)
        self.background = tuple(int(round(255 * c)) for c in background)
        # Clip planes in the camera frame, a: a . [x, y, z, 1] >= 0 inside; a margin of
        # 2 px keeps edges exact at the borders.
        m = 2.0
        left = -(self.cx + m) / self.fx
        right = (self.width - 1 - self.cx + m) / self.fx
        top = -(self.cy + m) / self.fy
        bottom = (self.height - 1 - self.cy + m) / self.fy
        self._planes = [np.array([0, 0, 1.0, -self.near]),
                        np.array([1.0, 0, -left, 0]), np.array([-1.0, 0, right, 0]),
                        np.array([0, 1.0, -top, 0]), np.array([0, -1.0, bottom, 0])]
        self._bounds = (left, right, top, bottom)

    def shade(self, normals, colors, gray=False):
        """Face colours (F, 3) as 0-255 ints for world-frame ``normals`` (F, 3); with
        ``gray`` (F, 1): OpenCV's grey of those colours."""
        k = self.ambient + self.diffuse * np.clip(normals @ self.light, 0.0, None)
        c = np.asarray(colors, dtype=float) * k[:, None]
        rgb = np.clip(np.round(255 * c), 0, 255).astype(int)
        return to_gray(rgb) if gray else rgb

    def render(self, T_world_cam, meshes, shaded=None, gray=False):
        """Draw ``meshes`` (world frame) seen from the camera at ``T_world_cam``.

        ``T_world_cam``: (R (3, 3), t (3,)) of the optical frame in the world frame.
        ``shaded``: optional list of precomputed face colours per mesh (see :meth:`shade`,
        grey ones with ``gray``). Returns an (H, W, 3) uint8 RGB image, or (H, W) grey.
        """
        R, t = T_world_cam
        Rt = np.asarray(R).T
        if gray:
            img = np.empty((self.height, self.width), np.uint8)
            img[:] = int(to_gray(np.array([self.background]))[0, 0])
        else:
            img = np.empty((self.height, self.width, 3), np.uint8)
            img[:] = self.background
        left, right, top, bottom = self._bounds
        items = []
        for k, mesh in enumerate(meshes):
            pc = (mesh.vertices - t) @ Rt.T
            z = pc[:, 2]
            if z.max() < self.near:
                continue
            x, y = pc[:, 0], pc[:, 1]
            # whole-object frustum test (conservative)
            if np.all(x > right * np.maximum(z, 0) + 1e-9) and np.all(z > 0):
                continue
            if np.all(x < left * np.maximum(z, 0) - 1e-9) and np.all(z > 0):
                continue
            if np.all(y > bottom * np.maximum(z, 0) + 1e-9) and np.all(z > 0):
                continue
            if np.all(y < top * np.maximum(z, 0) - 1e-9) and np.all(z > 0):
                continue
            items.append((-max(z.min(), 0.0) if k else -np.inf, k, pc))
        # the first mesh (the ground) first, then far to near
        items.sort(key=lambda it: it[0])
        for _, k, pc in items:
            mesh = meshes[k]
            cols = shaded[k] if shaded is not None else self.shade(mesh.normals, mesh.colors,
                                                                  gray)
            normals_c = mesh.normals @ Rt.T
            self._draw(img, pc, mesh.faces, normals_c, cols)
        return img

    def _draw(self, img, pc, faces, normals_c, cols):
        z = pc[:, 2]
        zs = np.where(z > 1e-9, z, 1e-9)
        u = self.fx * pc[:, 0] / zs + self.cx
        v = self.fy * pc[:, 1] / zs + self.cy
        inside = ((z >= self.near) & (u > -2) & (u < self.width + 1)
                  & (v > -2) & (v < self.height + 1))
        for f, face in enumerate(faces):
            # back-face culling: the camera is at the origin of this frame
            if normals_c[f] @ pc[face[0]] >= 0:
                continue
            color = tuple(int(c) for c in cols[f])
            if inside[face].all():
                pts = np.stack([u[face], v[face]], axis=1)
            else:
                poly = pc[face]
                for plane in self._planes:
                    poly = _clip(poly, plane)
                    if poly is None:
                        break
                if poly is None:
                    continue
                pts = np.stack([self.fx * poly[:, 0] / poly[:, 2] + self.cx,
                                self.fy * poly[:, 1] / poly[:, 2] + self.cy], axis=1)
            cv2.fillConvexPoly(img, np.round(pts * _SCALE).astype(np.int32), color,
                               cv2.LINE_8, _SHIFT)
