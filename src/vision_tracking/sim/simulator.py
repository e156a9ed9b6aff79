"""The testbed's core: a PyBullet world with quadrotors and their sensors.

ROS-free. :class:`Simulator` advances the physics by fixed steps of
1 / ``physics_rate`` s and returns the sensor readings that fall due at each step; the
ROS bridge node turns them into hector_quadrotor's topics. Time is simulated time in
integer nanoseconds since the start.
"""
import collections
import math
import time

import numpy as np

from vision_tracking import constants, environment
from vision_tracking import params as P
from vision_tracking.config import ConfigError, existing_file
from vision_tracking.geometry import Transform, matrix_to_quat, rpy_to_matrix
from vision_tracking.resources import data_path
from vision_tracking.sim import quadrotor as quad
from vision_tracking.sim.raster import RasterCamera
from vision_tracking.sim.raycast import BoxScene
from vision_tracking.sim.sensors import (R_BASE_OPTICAL, BaroModel, CameraEffects, CameraModel,
                                         ImuModel, LidarModel, SonarModel, gl_view)
from vision_tracking.sim.wind import SCHEMA as WIND_SCHEMA
from vision_tracking.sim.wind import Wind
from vision_tracking.sim.world import WORLD_GROUP, load_world

SENSORS = ('camera', 'lidar', 'baro', 'sonar', 'imu')
PUBLISH_ORDER = ('imu', 'lidar', 'baro', 'sonar', 'camera')
"""The order of the readings due at one step (after ground truth)."""
ROLES = ('tracker', 'target')
"""The two vehicles every configuration has; ``~vehicles`` adds more."""
MAX_VEHICLES = 14        # each has a collision-filter bit of 16 (the world has one)
RENDERERS = ('raster', 'tiny', 'egl')
ENCODINGS = ('rgb8', 'mono8')


def _vec(name, default, doc, unit='', lo=None, above=False):
    return P.Param(name, 'vector', list(default), doc, unit, lo=lo, above=above,
                   length=len(default))


SCHEMA = P.Schema('simulator', [
    P.num('physics_rate', 400.0, 'fixed physics step; 400 divides every sensor rate', 'Hz',
          lo=240.0),
    P.integer('seed', 0, unit='-', doc='seeds every simulated noise source'),
    P.choice('renderer', 'raster', RENDERERS, "the camera: raster (our flat-shaded "
             "rasterizer, ~4 ms a frame) | tiny | egl (PyBullet's)"),
    P.text('world_file', '', "the world ('': the package's config/worlds/indoor.yaml)"),
    P.flag('gui', False, "PyBullet's window"),
    P.text('tracker/ns', 'tracker', "the tracker's namespace"),
    P.vector('tracker/spawn', constants.PAPER_START, 4, "x, y, z, yaw at the start (the "
             "paper's)", 'm, rad'),
    P.items('tracker/sensors', SENSORS, 'its sensors: a subset of ' + ', '.join(SENSORS)),
    P.flag('tracker/ground_truth_tf', False, 'publish world -> <ns>/base_link from ground '
           'truth (false: its localization does)'),
    P.text('target/ns', 'target', "the target's namespace"),
    P.vector('target/spawn', constants.TARGET_START, 4, 'x, y, z, yaw at the start', 'm, rad'),
    P.items('target/sensors', [], 'its sensors'),
    P.flag('target/ground_truth_tf', True, 'publish world -> <ns>/base_link from ground truth'),
    P.items('vehicles', [], 'more vehicles, each a dict: ns, spawn [x, y, z, yaw] (both '
            'required), sensors (default all), ground_truth_tf (default false), solid '
            '(default true; false: it meets nothing)'),
    P.pos('camera/rate', 20.0, 'downward camera rate', 'Hz'),
    P.integer('camera/width', 640, lo=1, unit='px', doc='image width'),
    P.integer('camera/height', 480, lo=1, unit='px', doc='image height'),
    P.num('camera/hfov_deg', 100.0, 'horizontal field of view; fx = (width/2) / tan(hfov/2)',
          'deg', 1.0, 170.0),
    P.choice('camera/encoding', 'mono8', ENCODINGS, "image encoding (hector's L8: mono8, "
             'rendered grey; rgb8 costs twice the drawing and three times the bytes)'),
    P.vector('camera/xyz', [0.4, 0.0, 0.0], 3, "mount in base_link (hector's); looks "
             'straight down', 'm'),
    P.vector('camera/distortion', [0.0] * 5, 5, 'plumb_bob k1, k2, p1, p2, k3 of the lens '
             "(camera_info's D; the image is warped by it)", '-'),
    P.nonneg('camera/exposure', 0.0, 'exposure time: the motion blur of a moving camera (0: '
             'none)', 's'),
    P.nonneg('camera/brightness_std', 0.0, 'brightness gain per image, normal around 1', '-'),
    P.nonneg('camera/noise_std', 0.0, 'sensor noise, normal', 'grey levels'),
    P.pos('lidar/rate', 40.0, 'lidar rate (Hokuyo UTM-30LX)', 'Hz'),
    P.integer('lidar/beams', 1081, lo=2, unit='-', doc='beams per scan'),
    P.num('lidar/angle_min_deg', -135.0, 'first beam', 'deg', -180.0, 180.0),
    P.num('lidar/angle_max_deg', 135.0, 'last beam', 'deg', -180.0, 180.0),
    P.pos('lidar/range_min', 0.1, 'closer returns are -inf (REP-117)', 'm'),
    P.pos('lidar/range_max', 30.0, 'no return is +inf', 'm'),
    P.nonneg('lidar/noise', 0.005, 'Gaussian range noise sigma', 'm'),
    P.vector('lidar/xyz', [0.0, 0.0, -0.097], 3, 'mount in base_link', 'm'),
    P.vector('lidar/rpy', [math.pi, 0.0, 0.0], 3, "mount rotation (upside down, as in "
             "hector's model)", 'rad'),
    P.integer('lidar/threads', 2, lo=0, unit='-', doc='Bullet ray-test threads (0: Bullet '
              'decides; lidar/caster bullet)'),
    P.choice('lidar/caster', 'boxes', ('boxes', 'bullet'), "the beams: boxes (cast in numpy "
             "against the world's boxes, the ground and the other vehicles' collision boxes: "
             "6-10x cheaper) or bullet (PyBullet's rayTestBatch; the ranges agree to under 1 mm "
             "but at grazing edges)"),
    P.pos('baro/rate', 10.0, 'pressure_height rate (z + bias + drift + noise)', 'Hz'),
    P.nonneg('baro/noise', 0.1, 'white noise sigma', 'm'),
    P.nonneg('baro/bias_sigma', 1.0, 'sigma of the per-run bias', 'm'),
    P.nonneg('baro/drift_sigma', 0.05, 'Gauss-Markov drift sigma', 'm'),
    P.pos('baro/drift_tau', 300.0, 'drift correlation time', 's'),
    P.pos('sonar/rate', 10.0, 'sonar_height rate', 'Hz'),
    P.pos('sonar/range_min', 0.03, 'shortest range', 'm'),
    P.pos('sonar/range_max', 3.0, 'longest range', 'm'),
    P.nonneg('sonar/noise', 0.005, 'range noise sigma', 'm'),
    P.pos('sonar/fov', 0.35, 'field of view (reported only)', 'rad'),
    P.vector('sonar/xyz', [-0.1, 0.0, -0.07], 3, 'mount in base_link (x axis down)', 'm'),
    P.pos('imu/rate', 100.0, 'raw_imu rate', 'Hz'),
    _vec('imu/accel_noise', [0.35, 0.35, 0.3], 'accelerometer sigma per axis', 'm/s²', 0.0),
    _vec('imu/gyro_noise', [0.05, 0.05, 0.015], 'gyro sigma per axis', 'rad/s', 0.0),
    P.nonneg('imu/orientation_noise', 0.002, 'orientation sigma per axis', 'rad'),
    P.pos('ground_truth/rate', 100.0, 'ground_truth/state rate (hector\'s)', 'Hz'),
    P.pos('ground_truth/tf_rate', 20.0, 'rate of the ground-truth tf (world -> <ns>/base_link, '
          'for rviz and the ground-truth mode): every tf listener receives each one; at '
          'most ~ground_truth/rate', 'Hz'),
] + WIND_SCHEMA.prefixed('') + quad.SCHEMA.prefixed('quadrotor/'))


VEHICLE = P.Schema('vehicle', [
    P.text('ns', '', 'its namespace (required)'),
    P.vector('spawn', [0.0, 0.0, 0.0, 0.0], 4, 'x, y, z, yaw at the start (required)',
             'm, rad'),
    P.items('sensors', SENSORS, 'its sensors'),
    P.flag('ground_truth_tf', False, 'publish world -> <ns>/base_link from ground truth'),
    P.flag('solid', True, "its collision box meets the other vehicles' and the world's "
           '(false: nothing, so that a look-alike can pass nearer to the target than their '
           "0.79 m boxes, and through an occluder's posts, without a crash; the lidars "
           'still see it)'),
])
"""One entry of ``~vehicles``."""

Reading = collections.namedtuple('Reading', 'role sensor stamp_ns data')
"""One sensor reading: role (a vehicle's name: 'tracker', 'target' or the ns of one of
``~vehicles``), sensor name, sim time (ns), data."""

GroundTruth = collections.namedtuple('GroundTruth', 'pos quat vel omega')
"""Ground truth in world: pos (3,) m, quat (x, y, z, w), vel (3,) m/s, omega (3,) rad/s."""

ImuReading = collections.namedtuple('ImuReading', 'quat gyro accel')
"""IMU: quat (x, y, z, w) world->body, gyro (3,) rad/s and accel (3,) m/s^2 in body."""


class SimConfig(object):
    """Checked simulator parameters (:data:`SCHEMA`); ``params`` (dict, nested or flat, or
    a Params) overrides the defaults. A bad value raises ConfigError naming the ``~param``.
    """

    def __init__(self, params=None):
        d = SCHEMA.resolve(params)
        self.raw = d
        self.physics_rate = d['physics_rate']
        self.seed = d['seed']
        self.renderer = d['renderer']
        self.world_file = existing_file('~world_file', d['world_file'] or
                                        data_path('config', 'worlds', 'indoor.yaml'))
        self.gui = d['gui']
        self.vehicles = collections.OrderedDict()
        for role in ROLES:
            self._add_vehicle(role, d.section(role + '/'), '~%s/' % role)
        extra = d['vehicles']
        for i, v in enumerate(extra):
            label = '~vehicles[%d]' % i
            if not isinstance(v, dict):
                raise ConfigError('%s must be a dict (ns, spawn, sensors), got %r' % (label, v))
            for k in ('ns', 'spawn'):
                if k not in v:
                    raise ConfigError('%s/%s is required' % (label, k))
            vp = VEHICLE.resolve(v, prefix=label[1:] + '/')
            self._add_vehicle(vp['ns'].strip('/'), vp, label + '/')
        if len(self.vehicles) > MAX_VEHICLES:
            raise ConfigError('~vehicles: at most %d vehicles in all, got %d'
                              % (MAX_VEHICLES, len(self.vehicles)))
        self.camera_rate = d['camera/rate']
        self.camera = CameraModel(d['camera/width'], d['camera/height'],
                                  math.radians(d['camera/hfov_deg']))
        self.camera_encoding = d['camera/encoding']
        self.camera_effects = dict(D=d['camera/distortion'], exposure=d['camera/exposure'],
                                   brightness_std=d['camera/brightness_std'],
                                   noise_std=d['camera/noise_std'])
        self.camera_mount = Transform(R_BASE_OPTICAL, d['camera/xyz'])
        self.lidar_rate = d['lidar/rate']
        amin, amax = d['lidar/angle_min_deg'], d['lidar/angle_max_deg']
        if amax <= amin:
            raise ConfigError('~lidar/angle_max_deg must be > ~lidar/angle_min_deg')
        rmin, rmax = d['lidar/range_min'], d['lidar/range_max']
        if rmax <= rmin:
            raise ConfigError('~lidar/range_max must be > ~lidar/range_min')
        self.lidar = LidarModel(d['lidar/beams'], math.radians(amin), math.radians(amax),
                                rmin, rmax, d['lidar/noise'], d['lidar/threads'])
        self.lidar_mount = Transform(rpy_to_matrix(*d['lidar/rpy']), d['lidar/xyz'])
        self.lidar_caster = d['lidar/caster']
        self.baro_rate = d['baro/rate']
        self.baro = {k: d['baro/' + k] for k in ('noise', 'bias_sigma', 'drift_sigma',
                                                  'drift_tau')}
        self.sonar_rate = d['sonar/rate']
        self.sonar = SonarModel(d['sonar/range_min'], d['sonar/range_max'], d['sonar/noise'],
                                d['sonar/fov'])
        # sonar frame: x axis pointing down
        self.sonar_mount = Transform(rpy_to_matrix(0, math.pi / 2, 0), d['sonar/xyz'])
        self.imu_rate = d['imu/rate']
        self.imu = ImuModel(list(d['imu/accel_noise']), list(d['imu/gyro_noise']),
                            d['imu/orientation_noise'])
        self.gt_rate = d['ground_truth/rate']
        self.gt_tf_rate = min(d['ground_truth/tf_rate'], self.gt_rate)
        self.quad_params = quad.validate_params(d.section('quadrotor/'))
        names = {r: v['ns'] for r, v in self.vehicles.items()}
        for w in d['wind/vehicles']:
            if w not in names and w not in names.values():
                raise ConfigError('~wind/vehicles: %r is no vehicle (%s)'
                                  % (w, ', '.join(sorted(names))))
        #: the roles the wind acts on
        self.windy = [r for r, ns in names.items()
                      if r in d['wind/vehicles'] or ns in d['wind/vehicles']]
        self.world = load_world(self.world_file, param='~world_file')

    def _add_vehicle(self, name, v, label):
        ns = v['ns'].strip('/')
        if not ns:
            raise ConfigError('%sns must be a non-empty name, got %r' % (label, v['ns']))
        if name in self.vehicles or ns in [x['ns'] for x in self.vehicles.values()]:
            raise ConfigError('%sns: %r is the namespace of another vehicle' % (label, ns))
        for x in v['sensors']:
            if x not in SENSORS:
                raise ConfigError('%ssensors: unknown sensor %r (known: %s)'
                                  % (label, x, ', '.join(SENSORS)))
        self.vehicles[name] = {'ns': ns, 'spawn': tuple(v['spawn']),
                               'sensors': list(v['sensors']),
                               'ground_truth_tf': v['ground_truth_tf'],
                               'solid': v.get('solid', True)}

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
    """The quadrotors of ``config.vehicles`` in the world, stepped at a fixed rate.

    ``config`` a :class:`SimConfig`; ``warn`` a callable taking a message (a logger).
    ``step()`` advances one physics step and returns the
    list of :class:`Reading` due at the new time.
    """

    def __init__(self, config, warn=None):
        p = environment.pybullet()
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
        self.scene = BoxScene.of_world(config.world) if config.lidar_caster == 'boxes' \
            else None
        self._half = np.asarray(config.quad_params['collision_size'], dtype=float) / 2.0
        self.world_meshes = config.world.meshes()
        cam = config.camera
        self.effects = CameraEffects(cam, **config.camera_effects)
        self.raster = RasterCamera(cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy)
        self.world_shaded = [self.raster.shade(m.normals, m.colors) for m in self.world_meshes]
        self.world_gray = [self.raster.shade(m.normals, m.colors, True)
                           for m in self.world_meshes]
        self.drones = {}
        for i, (role, r) in enumerate(config.vehicles.items()):
            self.drones[role] = quad.Quadrotor(self.client, r['ns'], config.quad_params,
                                               r['spawn'], group=2 << i)
        # a vehicle that is not solid meets nothing (PyBullet's filter ORs the two sides,
        # (group A & mask B) or (group B & mask A), by default: both 0)
        for role, r in config.vehicles.items():
            if not r['solid']:
                p.setCollisionFilterGroupMask(self.drones[role].body, -1, 0, 0,
                                              physicsClientId=self.client)
        self.profile = Profile()
        self.reset()

    def reset(self):
        """Back to time zero: vehicles at their spawn poses, noise re-seeded."""
        self.steps = 0
        self.baro = {}
        self.rngs = {}
        for i, (role, v) in enumerate(self.cfg.vehicles.items()):
            self.drones[role].reset(v['spawn'])
            for j, s in enumerate(SENSORS):
                self.rngs[role, s] = np.random.default_rng([self.cfg.seed, i, j])
            b = self.cfg.baro
            self.baro[role] = BaroModel(b['noise'], b['bias_sigma'], b['drift_sigma'],
                                        b['drift_tau'], self.rngs[role, 'baro'])
        # the wind's own stream: [seed, i, j] are the sensors'
        self.wind = Wind.of(self.cfg.raw, np.random.default_rng([self.cfg.seed, 1000]))
        self._due = {}
        for role, v in self.cfg.vehicles.items():
            # ground truth first: its tf then precedes the images of the same stamp; then
            # the IMU and the lidar: the scan matcher (which waits for the IMU sample at its
            # scan's stamp) starts before the image is out (the bridge publishes each reading
            # as it is read: the scan goes while the image is drawn), and the target
            # localizer, which needs that scan's pose for the image, waits less
            order = ['ground_truth'] + sorted(v['sensors'], key=PUBLISH_ORDER.index)
            for s in order:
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
        through ``warn`` and dropped: the command in force stays)."""
        reason = self.drones[role].set_command(vx, vy, vz, wz, self.time)
        if reason is not None:
            self.warn('cmd_vel for %s rejected (%s), dropped' % (role, reason))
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
        self.step_physics()
        return list(self.readings())

    def step_physics(self):
        """Advance one physics step; then :meth:`readings` has the readings due."""
        t0 = time.perf_counter()
        now = self.time
        air = self.wind.step(self.dt) if self.wind.active else None
        for role, d in self.drones.items():
            d.apply_controls(now, self.dt, air if role in self.cfg.windy else None)
        self._p.stepSimulation(physicsClientId=self.client)
        self.steps += 1
        for d in self.drones.values():
            d.read_state()
        self.profile.add('physics', time.perf_counter() - t0)

    def readings(self):
        """The readings due at the time now (a generator of Reading), each read when it
        is asked for: a caller that publishes each as it comes gets the scan out while
        the image is still being drawn."""
        stamp = self.time_ns
        for (role, sensor), due in self._due.items():
            if self.steps + 1e-9 < due:
                continue
            self._due[role, sensor] = due + self.cfg.physics_rate / self.cfg.rate(sensor)
            t0 = time.perf_counter()
            data = getattr(self, '_read_' + sensor)(role)
            self.profile.add(sensor, time.perf_counter() - t0)
            yield Reading(role, sensor, stamp, data)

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
        movers = [(d.R, d.pos, self._half) for r, d in self.drones.items() if r != role] \
            if self.scene is not None else ()
        return self.cfg.lidar.scan(self._p, self.client, T, self._mask(role),
                                   self.rngs[role, 'lidar'], self.scene, movers)

    def _image_flow(self, role):
        """(du, dv) px: how far the ground under the camera moves in the image during the
        exposure (the camera's velocity in its optical frame, at its height)."""
        d = self.drones[role]
        T = self.camera_pose(role)
        h = max(T.t[2] - 0.0, 0.1)
        v_opt = T.R.T @ (np.asarray(d.vel) + np.cross(d.omega, T.t - d.pos))
        cam, e = self.cfg.camera, self.cfg.camera_effects['exposure']
        # a static ground point moves opposite to the camera
        return (-cam.fx * v_opt[0] * e / h, -cam.fy * v_opt[1] * e / h)

    def camera_pose(self, role):
        """world -> ``role``'s downward_cam_optical_frame (true), a Transform."""
        return self.body_transform(role) * self.cfg.camera_mount

    def render(self, role, renderer=None, gray=False):
        """The image of ``role``'s downward camera now: RGB (H, W, 3) uint8, or with
        ``gray`` (H, W) uint8 (OpenCV's grey of the RGB one; the raster camera draws it
        directly)."""
        T = self.camera_pose(role)
        renderer = renderer or self.cfg.renderer
        if renderer == 'raster':
            meshes = list(self.world_meshes)
            shaded = list(self.world_gray if gray else self.world_shaded)
            for r, d in self.drones.items():
                if r == role:
                    continue
                m = d.mesh.transformed(d.R, d.pos)
                meshes.append(m)
                shaded.append(self.raster.shade(m.normals, m.colors, gray))
            return self.raster.render((T.R, T.t), meshes, shaded, gray)
        p = self._p
        cam = self.cfg.camera
        flag = p.ER_BULLET_HARDWARE_OPENGL if renderer == 'egl' else p.ER_TINY_RENDERER
        _, _, rgba, _, _ = p.getCameraImage(cam.width, cam.height, gl_view(T),
                                            cam.gl_projection(), shadow=0, renderer=flag,
                                            physicsClientId=self.client)
        rgb = np.reshape(np.asarray(rgba, dtype=np.uint8),
                         (cam.height, cam.width, 4))[:, :, :3].copy()
        if gray:
            import cv2
            return cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
        return rgb

    def _read_camera(self, role):
        # mono8 (hector's L8) is rendered grey: the effects then act on grey levels
        img = self.render(role, gray=self.cfg.camera_encoding == 'mono8')
        if self.effects.active:
            img = self.effects.apply(img, self._image_flow(role), self.rngs[role, 'camera'])
        return img
