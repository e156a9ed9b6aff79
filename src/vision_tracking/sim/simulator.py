"""The testbed's core: a PyBullet world with two quadrotors and their sensors.

ROS-free. :class:`Simulator` advances the physics by fixed steps of
1 / ``physics_rate`` s and returns the sensor readings that fall due at each step; the
ROS bridge node turns them into hector_quadrotor's topics. Time is simulated time in
integer nanoseconds since the start.
"""
import collections
import copy
import math
import time

import numpy as np

from vision_tracking.config import (ConfigError, existing_file, in_range, non_negative,
                                    one_of, positive, vector)
from vision_tracking import constants
from vision_tracking.geometry import Transform, matrix_to_quat, rpy_to_matrix
from vision_tracking.resources import data_path
from vision_tracking.sim import quadrotor as quad
from vision_tracking.sim.raster import RasterCamera
from vision_tracking.sim.sensors import (R_BASE_OPTICAL, BaroModel, CameraModel, ImuModel,
                                         LidarModel, SonarModel, gl_view)
from vision_tracking.sim.world import WORLD_GROUP, load_world

SENSORS = ('camera', 'lidar', 'baro', 'sonar', 'imu')
ROLES = ('tracker', 'target')
RENDERERS = ('raster', 'tiny', 'egl')
ENCODINGS = ('rgb8', 'mono8')


DEFAULTS = {
    'physics_rate': 400.0,        # Hz
    'seed': 0,
    'renderer': 'raster',         # raster (fast, exact flat shading) | tiny | egl (PyBullet)
    'world_file': '',               # '': the package's config/worlds/indoor.yaml
    'gui': False,
    'tracker': {'ns': 'tracker', 'spawn': list(constants.PAPER_START),
                'sensors': list(SENSORS)},
    'target': {'ns': 'target', 'spawn': list(constants.TARGET_START), 'sensors': []},
    'camera': {'rate': 20.0, 'width': 640, 'height': 480, 'hfov_deg': 100.0,
               'encoding': 'rgb8', 'xyz': [0.4, 0.0, 0.0]},
    'lidar': {'rate': 40.0, 'beams': 1081, 'angle_min_deg': -135.0, 'angle_max_deg': 135.0,
              'range_min': 0.1, 'range_max': 30.0, 'noise': 0.005,
              'xyz': [0.0, 0.0, -0.097], 'rpy': [math.pi, 0.0, 0.0], 'threads': 2},
    'baro': {'rate': 10.0, 'noise': 0.1, 'bias_sigma': 1.0, 'drift_sigma': 0.05,
             'drift_tau': 300.0},
    'sonar': {'rate': 10.0, 'range_min': 0.03, 'range_max': 3.0, 'noise': 0.005,
              'fov': 0.35, 'xyz': [-0.1, 0.0, -0.07]},
    'imu': {'rate': 100.0, 'accel_noise': [0.35, 0.35, 0.3], 'gyro_noise': [0.05, 0.05, 0.015],
            'orientation_noise': 0.002},
    'ground_truth': {'rate': 100.0},
    'quadrotor': {},
}

Reading = collections.namedtuple('Reading', 'role sensor stamp_ns data')
"""One sensor reading: role ('tracker'|'target'), sensor name, sim time (ns), data."""

GroundTruth = collections.namedtuple('GroundTruth', 'pos quat vel omega')
"""Ground truth in world: pos (3,) m, quat (x, y, z, w), vel (3,) m/s, omega (3,) rad/s."""

ImuReading = collections.namedtuple('ImuReading', 'quat gyro accel')
"""IMU: quat (x, y, z, w) world->body, gyro (3,) rad/s and accel (3,) m/s^2 in body."""


def _merge(base, over, path=''):
    out = copy.deepcopy(base)
    for k, v in (over or {}).items():
        if isinstance(out.get(k), dict) and isinstance(v, dict) and k != 'quadrotor':
            out[k] = _merge(out[k], v, path + k + '/')
        else:
            out[k] = v
    return out


class SimConfig(object):
    """Checked simulator parameters; see DEFAULTS. ``params`` (dict) overrides them.

    A bad value raises ConfigError naming the ``~param``.
    """

    def __init__(self, params=None):
        known = set(DEFAULTS) | {'max_rtf', 'duration', 'tracker_tf', 'clock_rate', 'wait_for',
                                 'wait_timeout'}
        for k in (params or {}):
            if k not in known:
                raise ConfigError('~%s is not a simulator parameter (known: %s)'
                                  % (k, ', '.join(sorted(known))))
        d = _merge(DEFAULTS, {k: v for k, v in (params or {}).items()
                              if k in DEFAULTS})
        self.raw = d
        self.physics_rate = positive('~physics_rate', d['physics_rate'])
        if self.physics_rate < 240.0:
            raise ConfigError('~physics_rate must be >= 240 Hz, got %r' % d['physics_rate'])
        try:
            self.seed = int(d['seed'])
        except (TypeError, ValueError):
            raise ConfigError('~seed must be an integer, got %r' % d['seed'])
        self.renderer = one_of('~renderer', d['renderer'], RENDERERS)
        self.world_file = existing_file('~world_file', d['world_file'] or
                                        data_path('config', 'worlds', 'indoor.yaml'))
        self.gui = bool(d['gui'])
        self.roles = {}
        for role in ROLES:
            r = d[role]
            ns = r.get('ns', role)
            if not isinstance(ns, str) or not ns.strip('/'):
                raise ConfigError('~%s/ns must be a non-empty name, got %r' % (role, ns))
            spawn = vector('~%s/spawn' % role, r.get('spawn'), 4)
            sensors = r.get('sensors', [])
            if not isinstance(sensors, (list, tuple)):
                raise ConfigError('~%s/sensors must be a list, got %r' % (role, sensors))
            for s in sensors:
                if s not in SENSORS:
                    raise ConfigError('~%s/sensors: unknown sensor %r (known: %s)'
                                      % (role, s, ', '.join(SENSORS)))
            self.roles[role] = {'ns': ns.strip('/'), 'spawn': spawn, 'sensors': list(sensors)}
        c = d['camera']
        self.camera_rate = positive('~camera/rate', c['rate'])
        w = int(positive('~camera/width', c['width']))
        h = int(positive('~camera/height', c['height']))
        hfov = math.radians(in_range('~camera/hfov_deg', c['hfov_deg'], 1.0, 170.0))
        self.camera = CameraModel(w, h, hfov)
        self.camera_encoding = one_of('~camera/encoding', c['encoding'], ENCODINGS)
        self.camera_mount = Transform(R_BASE_OPTICAL, vector('~camera/xyz', c['xyz'], 3))
        lc = d['lidar']
        self.lidar_rate = positive('~lidar/rate', lc['rate'])
        beams = int(positive('~lidar/beams', lc['beams']))
        if beams < 2:
            raise ConfigError('~lidar/beams must be >= 2, got %r' % lc['beams'])
        amin = in_range('~lidar/angle_min_deg', lc['angle_min_deg'], -180, 180)
        amax = in_range('~lidar/angle_max_deg', lc['angle_max_deg'], -180, 180)
        if amax <= amin:
            raise ConfigError('~lidar/angle_max_deg must be > ~lidar/angle_min_deg')
        rmin = positive('~lidar/range_min', lc['range_min'])
        rmax = positive('~lidar/range_max', lc['range_max'])
        if rmax <= rmin:
            raise ConfigError('~lidar/range_max must be > ~lidar/range_min')
        self.lidar = LidarModel(beams, math.radians(amin), math.radians(amax), rmin, rmax,
                                non_negative('~lidar/noise', lc['noise']),
                                int(non_negative('~lidar/threads', lc['threads'])))
        self.lidar_mount = Transform(rpy_to_matrix(*vector('~lidar/rpy', lc['rpy'], 3)),
                                     vector('~lidar/xyz', lc['xyz'], 3))
        b = d['baro']
        self.baro_rate = positive('~baro/rate', b['rate'])
        self.baro = {k: non_negative('~baro/' + k, b[k])
                     for k in ('noise', 'bias_sigma', 'drift_sigma')}
        self.baro['drift_tau'] = positive('~baro/drift_tau', b['drift_tau'])
        s = d['sonar']
        self.sonar_rate = positive('~sonar/rate', s['rate'])
        self.sonar = SonarModel(positive('~sonar/range_min', s['range_min']),
                                positive('~sonar/range_max', s['range_max']),
                                non_negative('~sonar/noise', s['noise']),
                                positive('~sonar/fov', s['fov']))
        # sonar frame: x axis pointing down
        self.sonar_mount = Transform(rpy_to_matrix(0, math.pi / 2, 0),
                                     vector('~sonar/xyz', s['xyz'], 3))
        im = d['imu']
        self.imu_rate = positive('~imu/rate', im['rate'])
        self.imu = ImuModel([non_negative('~imu/accel_noise', x)
                             for x in vector('~imu/accel_noise', im['accel_noise'], 3)],
                            [non_negative('~imu/gyro_noise', x)
                             for x in vector('~imu/gyro_noise', im['gyro_noise'], 3)],
                            non_negative('~imu/orientation_noise', im['orientation_noise']))
        self.gt_rate = positive('~ground_truth/rate', d['ground_truth']['rate'])
        self.quad_params = quad.validate_params(d['quadrotor'])
        self.world = load_world(self.world_file, param='~world_file')

    def rate(self, sensor):
        """Configured rate (Hz) of ``sensor`` ('camera', ..., 'ground_truth')."""
        return {'camera': self.camera_rate, 'lidar': self.lidar_rate, 'baro': self.baro_rate,
                'sonar': self.sonar_rate, 'imu': self.imu_rate,
                'ground_truth': self.gt_rate}[sensor]


class Profile(object):
    """Wall time spent per part (s), for the benchmark and the node's statistics."""

    def __init__(self):
        self.seconds = collections.defaultdict(float)

    def add(self, part, dt):
        self.seconds[part] += dt


class Simulator(object):
    """Two quadrotors in the indoor world, stepped at a fixed rate.

    ``config`` a :class:`SimConfig`; ``warn`` a callable taking a message (a logger).
    ``step()`` advances one physics step and returns the
    list of :class:`Reading` due at the new time.
    """

    def __init__(self, config, warn=None):
        import pybullet as p
        self._p = p
        self.cfg = config
        self.warn = warn or (lambda text: None)
        self.client = p.connect(p.GUI if config.gui else p.DIRECT)
        if config.renderer == 'egl' and not config.gui:
            import pkgutil
            egl = pkgutil.get_loader('eglRenderer')
            if egl is None:
                raise ConfigError('~renderer: egl, but the EGL plugin is not available')
            self._egl = p.loadPlugin(egl.get_filename(), '_eglRendererPlugin',
                                     physicsClientId=self.client)
        p.setGravity(0, 0, -quad.GRAVITY, physicsClientId=self.client)
        self.dt = 1.0 / config.physics_rate
        # an integer rate gives exact integer-ns stamps (no drift over long runs)
        self._rate_int = int(config.physics_rate) if float(config.physics_rate).is_integer() \
            else 0
        p.setTimeStep(self.dt, physicsClientId=self.client)
        self.world_ids = config.world.build(self.client)
        self.world_meshes = config.world.meshes()
        cam = config.camera
        self.raster = RasterCamera(cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy)
        self.world_shaded = [self.raster.shade(m.normals, m.colors) for m in self.world_meshes]
        self.drones = {}
        for i, role in enumerate(ROLES):
            r = config.roles[role]
            self.drones[role] = quad.Quadrotor(self.client, r['ns'], config.quad_params,
                                               r['spawn'], group=2 << i)
        self.profile = Profile()
        self.reset()

    def reset(self):
        """Back to time zero: vehicles at their spawn poses, noise re-seeded."""
        self.steps = 0
        self.baro = {}
        self.rngs = {}
        for i, role in enumerate(ROLES):
            self.drones[role].reset(self.cfg.roles[role]['spawn'])
            for j, s in enumerate(SENSORS):
                self.rngs[role, s] = np.random.default_rng([self.cfg.seed, i, j])
            b = self.cfg.baro
            self.baro[role] = BaroModel(b['noise'], b['bias_sigma'], b['drift_sigma'],
                                        b['drift_tau'], self.rngs[role, 'baro'])
        self._due = {}
        for role in ROLES:
            # ground truth first: its tf then precedes the images of the same stamp
            for s in ['ground_truth'] + self.cfg.roles[role]['sensors']:
                # step index at which it is next due: one period after the start
                self._due[role, s] = self.cfg.physics_rate / self.cfg.rate(s)

    @property
    def time_ns(self):
        """Simulated time since the start, ns."""
        return self.steps * 1000000000 // self._rate_int if self._rate_int \
            else int(round(self.steps * self.dt * 1e9))

    @property
    def time(self):
        """Simulated time since the start, s."""
        return self.time_ns * 1e-9

    def set_command(self, role, vx, vy, vz, wz):
        """cmd_vel for ``role``: returns None, or why it was rejected (then it is logged
        through ``warn`` and taken as zero)."""
        reason = self.drones[role].set_command(vx, vy, vz, wz, self.time)
        if reason is not None:
            self.warn('cmd_vel for %s rejected (%s), taken as zero' % (role, reason))
        return reason

    def close(self):
        """Disconnect from PyBullet."""
        try:
            self._p.disconnect(physicsClientId=self.client)
        except Exception:  # already disconnected
            pass

    # -- stepping --------------------------------------------------------------
    def step(self):
        """Advance one physics step; the readings due at the new time (list of Reading)."""
        t0 = time.perf_counter()
        now = self.time
        for d in self.drones.values():
            d.apply_controls(now, self.dt)
        self._p.stepSimulation(physicsClientId=self.client)
        self.steps += 1
        for d in self.drones.values():
            d.read_state()
        self.profile.add('physics', time.perf_counter() - t0)
        out = []
        stamp = self.time_ns
        for (role, sensor), due in self._due.items():
            if self.steps + 1e-9 < due:
                continue
            self._due[role, sensor] = due + self.cfg.physics_rate / self.cfg.rate(sensor)
            t0 = time.perf_counter()
            data = getattr(self, '_read_' + sensor)(role)
            self.profile.add(sensor, time.perf_counter() - t0)
            out.append(Reading(role, sensor, stamp, data))
        return out

    def body_transform(self, role):
        """world -> ``role``'s base_link as a Transform (true pose)."""
        d = self.drones[role]
        return Transform(d.R, d.pos)

    def _mask(self, role):
        """Ray mask: the world and every other vehicle, not this one."""
        m = WORLD_GROUP
        for r, d in self.drones.items():
            if r != role:
                m |= d.group
        return m

    def _read_ground_truth(self, role):
        d = self.drones[role]
        return GroundTruth(d.pos.copy(), d.quat.copy(), d.vel.copy(), d.omega.copy())

    def _read_imu(self, role):
        d = self.drones[role]
        R, gyro, acc = self.cfg.imu.measure(d.R, d.omega, d.specific_force,
                                            self.rngs[role, 'imu'])
        return ImuReading(matrix_to_quat(R), gyro, acc)

    def _read_baro(self, role):
        return self.baro[role].measure(self.drones[role].pos[2], 1.0 / self.cfg.baro_rate)

    def _read_sonar(self, role):
        T = self.body_transform(role) * self.cfg.sonar_mount
        return self.cfg.sonar.measure(self._p, self.client, T, self._mask(role),
                                      self.rngs[role, 'sonar'])

    def _read_lidar(self, role):
        T = self.body_transform(role) * self.cfg.lidar_mount
        return self.cfg.lidar.scan(self._p, self.client, T, self._mask(role),
                                   self.rngs[role, 'lidar'])

    def camera_pose(self, role):
        """world -> ``role``'s downward_cam_optical_frame (true), a Transform."""
        return self.body_transform(role) * self.cfg.camera_mount

    def render(self, role, renderer=None):
        """The RGB image (H, W, 3) uint8 of ``role``'s downward camera now."""
        T = self.camera_pose(role)
        renderer = renderer or self.cfg.renderer
        if renderer == 'raster':
            meshes = list(self.world_meshes)
            shaded = list(self.world_shaded)
            for r, d in self.drones.items():
                if r == role:
                    continue
                m = d.mesh.transformed(d.R, d.pos)
                meshes.append(m)
                shaded.append(self.raster.shade(m.normals, m.colors))
            return self.raster.render((T.R, T.t), meshes, shaded)
        p = self._p
        cam = self.cfg.camera
        flag = p.ER_BULLET_HARDWARE_OPENGL if renderer == 'egl' else p.ER_TINY_RENDERER
        _, _, rgba, _, _ = p.getCameraImage(cam.width, cam.height, gl_view(T),
                                            cam.gl_projection(), shadow=0, renderer=flag,
                                            physicsClientId=self.client)
        return np.reshape(np.asarray(rgba, dtype=np.uint8),
                          (cam.height, cam.width, 4))[:, :, :3].copy()

    def _read_camera(self, role):
        img = self.render(role)
        if self.cfg.camera_encoding == 'mono8':
            import cv2
            img = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
        return img
