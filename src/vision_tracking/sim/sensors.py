"""Sensor models of the testbed: downward camera, 2D lidar, barometer, sonar, IMU.

Each model is pure maths on the vehicle state; ray casts go through PyBullet. Mount
transforms are ``base_link -> sensor frame``. Noise comes from a numpy Generator passed
in, so a run is reproducible from its seed.
"""
import math

import numpy as np

from vision_tracking.geometry import Transform, rpy_to_matrix

# base_link -> <ns>/downward_cam_optical_frame: optical z = -body z (down),
# x = -body y, y = -body x (image top = vehicle forward).
R_BASE_OPTICAL = np.array([[0.0, -1.0, 0.0],
                           [-1.0, 0.0, 0.0],
                           [0.0, 0.0, -1.0]])


class CameraModel(object):
    """Ideal pinhole model of the downward camera.

    ``width``, ``height`` px; ``hfov`` rad (horizontal field of view).
    fx = fy = (width / 2) / tan(hfov / 2); principal point at the image centre
    ((width - 1) / 2, (height - 1) / 2), pixel centres at integer coordinates.
    """

    def __init__(self, width, height, hfov):
        self.width, self.height = int(width), int(height)
        self.fx = self.fy = (self.width / 2.0) / math.tan(hfov / 2.0)
        self.cx = (self.width - 1) / 2.0
        self.cy = (self.height - 1) / 2.0

    @property
    def K(self):
        """3x3 intrinsic matrix."""
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1.0]])

    def project(self, p_optical):
        """Pixel (u, v) of a point (3,) in the optical frame (z > 0)."""
        x, y, z = p_optical
        return self.fx * x / z + self.cx, self.fy * y / z + self.cy

    def gl_projection(self, near=0.05, far=100.0):
        """OpenGL projection matrix (column-major list of 16) for PyBullet renderers."""
        w, h = self.width, self.height
        P = np.array([
            [2 * self.fx / w, 0, 1 - 2 * (self.cx + 0.5) / w, 0],
            [0, 2 * self.fy / h, 2 * (self.cy + 0.5) / h - 1, 0],
            [0, 0, -(far + near) / (far - near), -2 * far * near / (far - near)],
            [0, 0, -1, 0]])
        return P.T.reshape(-1).tolist()


def gl_view(T_world_optical):
    """OpenGL view matrix (column-major list of 16) of an optical-frame pose."""
    # GL camera: x right, y up, looking along -z: rotate the optical frame by pi about x
    R = T_world_optical.R @ np.diag([1.0, -1.0, -1.0])
    T = Transform(R, T_world_optical.t).inverse()
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = T.R, T.t
    return M.T.reshape(-1).tolist()


class LidarModel(object):
    """A planar scanning lidar like the Hokuyo UTM-30LX.

    Beams at ``angle_min + i * increment`` (rad) in the laser frame's x-y plane; ranges in
    m with Gaussian noise ``noise`` (sigma, m); no return is +inf, closer than ``range_min``
    is -inf (REP-117). ``threads``: Bullet's ray-test threads (0 = Bullet decides).
    """

    def __init__(self, beams, angle_min, angle_max, range_min, range_max, noise, threads):
        self.beams = int(beams)
        self.angle_min, self.angle_max = float(angle_min), float(angle_max)
        self.increment = (self.angle_max - self.angle_min) / (self.beams - 1)
        self.range_min, self.range_max = float(range_min), float(range_max)
        self.noise = float(noise)
        self.threads = int(threads)
        a = self.angle_min + self.increment * np.arange(self.beams)
        self.dirs = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=1)

    def scan(self, p, client, T_world_laser, mask, rng, scene=None, movers=()):
        """Cast the beams from ``T_world_laser``; (beams,) float32. With ``scene`` (a
        :class:`vision_tracking.sim.raycast.BoxScene`) against it and ``movers`` (the other
        vehicles' boxes) in numpy, else in PyBullet ``client`` (``rayTestBatch``, the bodies
        of ``mask``)."""
        origin = T_world_laser.t
        d = self.dirs @ T_world_laser.R.T
        if scene is not None:
            r = scene.distances(origin, d, movers)
            frac = np.where(r <= self.range_max, r / self.range_max, 2.0)
        else:
            to = origin + d * self.range_max
            frm = np.broadcast_to(origin, to.shape)
            hits = p.rayTestBatch(frm, to, numThreads=self.threads, collisionFilterMask=mask,
                                  physicsClientId=client)
            frac = np.array([h[2] if h[0] >= 0 else 2.0 for h in hits])
        r = frac * self.range_max
        if self.noise > 0:
            r = r + rng.normal(0.0, self.noise, self.beams)
        r = np.where(frac > 1.0, np.inf, r)
        r = np.where(r < self.range_min, -np.inf, r)
        return r.astype(np.float32)


class BaroModel(object):
    """Barometric altitude: true z + per-run bias + Gauss-Markov drift + white noise (m)."""

    def __init__(self, noise, bias_sigma, drift_sigma, drift_tau, rng):
        self.noise = float(noise)
        self.drift_sigma = float(drift_sigma)
        self.drift_tau = float(drift_tau)
        self.rng = rng
        self.bias = rng.normal(0.0, bias_sigma) if bias_sigma > 0 else 0.0
        self.drift = 0.0

    def measure(self, z, dt):
        """Altitude reading (m) for true height ``z`` (m), ``dt`` s after the last one."""
        if self.drift_sigma > 0:
            a = math.exp(-dt / self.drift_tau)
            self.drift = a * self.drift + self.drift_sigma * math.sqrt(1 - a * a) * \
                self.rng.normal()
        return z + self.bias + self.drift + self.rng.normal(0.0, self.noise)


class SonarModel(object):
    """Downward ultrasonic range (m): one ray along the sonar frame's x axis."""

    def __init__(self, range_min, range_max, noise, fov):
        self.range_min, self.range_max = float(range_min), float(range_max)
        self.noise, self.fov = float(noise), float(fov)

    def measure(self, p, client, T_world_sonar, mask, rng):
        """Range (m), +inf when nothing is within range_max, -inf when below range_min."""
        o = T_world_sonar.t
        d = T_world_sonar.R[:, 0]
        h = p.rayTest(o.tolist(), (o + d * self.range_max).tolist(),
                      collisionFilterMask=mask, physicsClientId=client)[0]
        if h[0] < 0:
            return math.inf
        r = h[2] * self.range_max + rng.normal(0.0, self.noise)
        return -math.inf if r < self.range_min else r


class ImuModel(object):
    """IMU: orientation, body rates (rad/s) and specific force (m/s^2) with white noise."""

    def __init__(self, accel_noise, gyro_noise, orientation_noise):
        self.accel_noise = np.asarray(accel_noise, dtype=float)
        self.gyro_noise = np.asarray(gyro_noise, dtype=float)
        self.orientation_noise = float(orientation_noise)

    def measure(self, R_world_body, omega_world, specific_force_body, rng):
        """(R_world_imu (3, 3), gyro (3,), accel (3,)) in the body frame."""
        gyro = R_world_body.T @ omega_world + rng.normal(0.0, 1.0, 3) * self.gyro_noise
        acc = specific_force_body + rng.normal(0.0, 1.0, 3) * self.accel_noise
        n = rng.normal(0.0, self.orientation_noise, 3) if self.orientation_noise > 0 \
            else np.zeros(3)
        return R_world_body @ rpy_to_matrix(*n), gyro, acc


class CameraEffects(object):
    """What makes the rendered image a real camera's (all off by default): lens distortion
    (plumb_bob: k1, k2, p1, p2, k3, the image warped so that camera_info's D undoes it),
    motion blur (the image's motion during ``exposure`` s, from the camera's velocity over
    the ground at its height), a brightness gain per image (normal, ``brightness_std``),
    sensor noise (normal, ``noise_std`` grey levels). ``apply(img, flow_px, rng)`` with
    ``flow_px`` the image motion (du, dv) px during the exposure."""

    def __init__(self, model, D=(0.0,) * 5, exposure=0.0, brightness_std=0.0, noise_std=0.0):
        import cv2
        self.model = model
        self.D = np.asarray(D, dtype=float).reshape(5)
        self.exposure, self.brightness_std, self.noise_std = exposure, brightness_std, noise_std
        self.maps = None
        if np.any(self.D != 0.0):
            # for each pixel of the distorted image, where it is in the ideal one
            u, v = np.meshgrid(np.arange(model.width, dtype=np.float32),
                               np.arange(model.height, dtype=np.float32))
            pts = np.stack([u.ravel(), v.ravel()], axis=1).reshape(-1, 1, 2)
            und = cv2.undistortPoints(pts, model.K, self.D, P=model.K).reshape(
                model.height, model.width, 2)
            self.maps = (und[..., 0].astype(np.float32), und[..., 1].astype(np.float32))

    @property
    def active(self):
        return self.maps is not None or self.exposure > 0 or self.brightness_std > 0 or \
            self.noise_std > 0

    def apply(self, img, flow_px, rng):
        import cv2
        out = img
        if self.exposure > 0:
            du, dv = flow_px
            n = int(round(math.hypot(du, dv)))
            if n >= 2:
                k = np.zeros((2 * n + 1, 2 * n + 1), np.float32)
                for s in np.linspace(-0.5, 0.5, 2 * n + 1):
                    k[int(round(n + s * dv)), int(round(n + s * du))] = 1.0
                out = cv2.filter2D(out, -1, k / k.sum(), borderType=cv2.BORDER_REPLICATE)
        if self.maps is not None:
            out = cv2.remap(out, self.maps[0], self.maps[1], cv2.INTER_LINEAR,
                            borderMode=cv2.BORDER_REPLICATE)
        if self.brightness_std > 0 or self.noise_std > 0:
            f = out.astype(np.float32)
            if self.brightness_std > 0:
                f *= max(0.0, 1.0 + rng.normal(0.0, self.brightness_std))
            if self.noise_std > 0:
                f += rng.normal(0.0, self.noise_std, f.shape).astype(np.float32)
            out = np.clip(f, 0, 255).astype(np.uint8)
        return out
