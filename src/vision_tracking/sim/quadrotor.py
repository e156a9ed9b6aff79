"""A hector-like quadrotor in PyBullet: rigid-body dynamics driven by thrust and torques.

The simulator plays hector_quadrotor's controller cascade: ``cmd_vel`` (a velocity in
the yaw-aligned frame and a yaw rate) -> a velocity PI loop -> a desired tilt and thrust
-> an attitude PD loop -> body torques. Thrust acts along the body z axis, so the body
tilts to accelerate. Aerodynamic drag is quadratic in the air speed.

When no command has arrived for ``cmd_timeout`` s the vehicle brakes and holds the
position where the timeout struck (hector's own controller would descend instead).
At start it holds its spawn pose: the motors are on from the start.

Frames: ``world`` (REP-103, z up); body ``base_link`` x forward, y left, z up. Units SI.
"""
import math

import numpy as np

from vision_tracking import environment
from vision_tracking import params as P
from vision_tracking.geometry import quat_to_matrix, rpy_to_quat, wrap_angle
from vision_tracking.sim.raster import box_mesh, merge_meshes, prism_mesh

GRAVITY = 9.81

def _pos_vector(name, default, doc, unit, lo=0.0, above=True):
    return P.Param(name, 'vector', list(default), doc, unit, lo=lo, above=above,
                   length=len(default))


SCHEMA = P.Schema('quadrotor', [
    P.pos('mass', 1.477, 'mass', 'kg'),
    _pos_vector('inertia', [0.01152, 0.01152, 0.0218], 'principal moments of inertia',
                'kg m²'),
    P.pos('arm_length', 0.275, 'centre to rotor axis', 'm'),
    P.pos('rotor_radius', 0.12, 'rotor radius (0.8 m tip to tip with the arms)', 'm'),
    _pos_vector('collision_size', [0.79, 0.79, 0.16], 'collision box', 'm'),
    P.pos('drag_xy', 0.12, 'horizontal quadratic drag', 'N/(m/s)²'),
    P.pos('drag_z', 0.1, 'vertical quadratic drag', 'N/(m/s)²'),
    P.pos('max_vel_xy', 10.0, "|v_xy| limit of cmd_vel (hector's)", 'm/s'),
    P.pos('max_vel_z', 5.0, 'vertical limit of cmd_vel', 'm/s'),
    P.pos('max_yaw_rate', 3.0, 'yaw rate limit of cmd_vel', 'rad/s'),
    P.pos('absurd_vel', 100.0, 'a command beyond this is rejected (m/s or rad/s)', '-'),
    P.pos('max_tilt', 0.7854, 'tilt limit (45 deg)', 'rad'),
    P.pos('max_thrust', 30.0, 'thrust limit', 'N'),
    P.pos('vel_kp_xy', 3.0, 'horizontal velocity loop, proportional', '1/s'),
    P.nonneg('vel_ki_xy', 0.3, 'horizontal velocity loop, integral', '1/s²'),
    P.pos('vel_kp_z', 5.0, 'vertical velocity loop, proportional', '1/s'),
    P.nonneg('vel_ki_z', 2.0, 'vertical velocity loop, integral', '1/s²'),
    P.pos('hold_kp', 1.5, 'position hold gain (after a cmd_vel timeout)', '1/s'),
    P.pos('hold_max_vel', 1.0, 'position hold speed limit', 'm/s'),
    P.pos('yaw_kp', 4.0, 'yaw hold gain', '1/s'),
    P.pos('att_wn', 22.0, 'attitude loop natural frequency', 'rad/s'),
    P.pos('att_zeta', 0.9, 'attitude loop damping', '-'),
    P.pos('cmd_timeout', 0.5, 'no cmd_vel for this long: hold the position', 's'),
    _pos_vector('body_color', [0.12, 0.12, 0.14], 'RGB of the body', '-', above=False),
    _pos_vector('rotor_color', [0.22, 0.22, 0.25], 'RGB of the rotors', '-', above=False),
])

DEFAULT_PARAMS = SCHEMA.defaults()


def validate_params(params, prefix='~quadrotor/'):
    """Merged, checked quadrotor params (a Params, lists for the vectors); a bad value
    raises ConfigError naming it."""
    p = SCHEMA.resolve(params, prefix[1:] if prefix.startswith('~') else prefix)
    return P.Params({k: list(v) if isinstance(v, tuple) else v for k, v in p.items()},
                    p.prefix)


def visual_mesh(params):
    """The quadrotor's render mesh in ``base_link``: hub, '+' arms and four rotor discs."""
    arm = params['arm_length']
    rr = params['rotor_radius']
    body, rotor = params['body_color'], params['rotor_color']
    parts = [box_mesh([0.22, 0.22, 0.09], body),
             box_mesh([2 * arm, 0.05, 0.03], body, center=(0, 0, 0.01)),
             box_mesh([0.05, 2 * arm, 0.03], body, center=(0, 0, 0.01))]
    for dx, dy in ((arm, 0), (-arm, 0), (0, arm), (0, -arm)):
        parts.append(prism_mesh(rr, 0.012, rotor, center=(dx, dy, 0.035), sides=12))
    return merge_meshes(parts)


class CmdCheck(object):
    """Checks a velocity command against the vehicle's limits."""

    def __init__(self, params):
        self.absurd = params['absurd_vel']

    def check(self, vx, vy, vz, wz):
        """None if the command is usable, else a reason string (NaN, inf, absurd)."""
        for name, v in (('linear.x', vx), ('linear.y', vy), ('linear.z', vz),
                        ('angular.z', wz)):
            if not math.isfinite(v):
                return '%s is %r' % (name, v)
            if abs(v) > self.absurd:
                return '%s = %g is beyond %g' % (name, v, self.absurd)
        return None


class Quadrotor(object):
    """One quadrotor body in PyBullet with its inner controllers.

    ``client`` the PyBullet client id; ``spawn`` (x, y, z, yaw) in world (m, rad);
    ``group`` the collision-filter bit of this body.
    """

    def __init__(self, client, name, params, spawn, group):
        p = environment.pybullet()
        self._p = p
        self.client = client
        self.name = name
        self.params = params
        self.group = group
        self.mass = params['mass']
        self.inertia = np.array(params['inertia'])
        self.mesh = visual_mesh(params)
        half = [s / 2 for s in params['collision_size']]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        arm, rr = params['arm_length'], params['rotor_radius']
        rgba = list(params['body_color']) + [1]
        vis = p.createVisualShapeArray(
            shapeTypes=[p.GEOM_BOX, p.GEOM_BOX, p.GEOM_CYLINDER, p.GEOM_CYLINDER,
                        p.GEOM_CYLINDER, p.GEOM_CYLINDER],
            halfExtents=[[arm, 0.025, 0.015], [0.025, arm, 0.015]] + [[0, 0, 0]] * 4,
            radii=[0, 0, rr, rr, rr, rr], lengths=[0, 0, 0.012, 0.012, 0.012, 0.012],
            rgbaColors=[rgba] * 6,
            visualFramePositions=[[0, 0, 0], [0, 0, 0], [arm, 0, 0.035], [-arm, 0, 0.035],
                                  [0, arm, 0.035], [0, -arm, 0.035]],
            physicsClientId=client)
        x, y, z, yaw = spawn
        self.body = p.createMultiBody(self.mass, col, vis, [x, y, z], rpy_to_quat(0, 0, yaw),
                                      physicsClientId=client)
        p.changeDynamics(self.body, -1, localInertiaDiagonal=self.inertia.tolist(),
                         linearDamping=0.0, angularDamping=0.0, physicsClientId=client)
        p.setCollisionFilterGroupMask(self.body, -1, group, 0xFFFF, physicsClientId=client)
        self.check = CmdCheck(params)
        wn, zeta = params['att_wn'], params['att_zeta']
        self._kr, self._kw = wn * wn, 2 * zeta * wn
        self.reset(spawn)

    def reset(self, spawn):
        """Place the vehicle level and at rest at ``spawn`` (x, y, z, yaw), holding there."""
        x, y, z, yaw = spawn
        self._p.resetBasePositionAndOrientation(self.body, [x, y, z], rpy_to_quat(0, 0, yaw),
                                                physicsClientId=self.client)
        self._p.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        self.cmd = np.zeros(4)            # vx, vy, vz (yaw-aligned frame), yaw rate
        self.last_cmd_t = None            # s; None: no command yet -> hold
        self.hold_pos = np.array([x, y, z], dtype=float)
        self.yaw_des = float(yaw)
        self.holding = True
        self._vi = np.zeros(3)            # velocity-loop integrators, m/s
        self.specific_force = np.array([0.0, 0.0, GRAVITY])   # body frame, m/s^2
        self.read_state()

    # -- state -----------------------------------------------------------------
    def read_state(self):
        """Refresh pos (3,), quat (x, y, z, w), R (3, 3), vel (3,) world, omega (3,) world."""
        p = self._p
        pos, quat = p.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
        vel, omega = p.getBaseVelocity(self.body, physicsClientId=self.client)
        self.pos = np.array(pos)
        self.quat = np.array(quat)
        self.R = quat_to_matrix(quat)
        self.vel = np.array(vel)
        self.omega = np.array(omega)

    @property
    def yaw(self):
        """Current yaw (rad) in world."""
        return math.atan2(self.R[1, 0], self.R[0, 0])

    # -- commands --------------------------------------------------------------
    def set_command(self, vx, vy, vz, wz, now):
        """Take a cmd_vel at sim time ``now`` (s). Returns None, or the reason it was
        rejected (not finite or absurd: it is dropped, the command in force stays, and its
        age goes on counting toward ``cmd_timeout``)."""
        reason = self.check.check(vx, vy, vz, wz)
        if reason is not None:
            return reason
        prm = self.params
        vxy = math.hypot(vx, vy)
        if vxy > prm['max_vel_xy']:
            vx, vy = vx * prm['max_vel_xy'] / vxy, vy * prm['max_vel_xy'] / vxy
        vz = max(-prm['max_vel_z'], min(prm['max_vel_z'], vz))
        wz = max(-prm['max_yaw_rate'], min(prm['max_yaw_rate'], wz))
        self.cmd = np.array([vx, vy, vz, wz])
        self.last_cmd_t = now
        self.holding = False
        return reason

    # -- control and physics ---------------------------------------------------
    def apply_controls(self, now, dt, air=None):
        """Compute and apply this step's thrust, torque and drag (before stepSimulation).
        ``air``: the air's velocity (vx, vy, vz) m/s, world (sim.wind), which the drag acts
        against; None: still air.

        In plain floats, component by component (numpy on 3-vectors cost ~35 us a call,
        at 400 Hz per vehicle a tenth of the bridge's time): velocity PI -> desired
        acceleration and thrust direction (tilt-limited), geometric attitude control to it
        with the commanded yaw rate, quadratic drag; world frame unless said."""
        prm = self.params
        if not self.holding and (self.last_cmd_t is None
                                 or now - self.last_cmd_t > prm['cmd_timeout']):
            self.holding = True
            self.hold_pos = self.pos.copy()
            self.yaw_des = self.yaw
        px, py, pz = self.pos.tolist()
        vx, vy, vz = self.vel.tolist()
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = self.R.tolist()
        yaw = math.atan2(r10, r00)
        if self.holding:
            hx, hy, hz = self.hold_pos.tolist()
            k = prm['hold_kp']
            dx, dy, dz = k * (hx - px), k * (hy - py), k * (hz - pz)
            n = math.sqrt(dx * dx + dy * dy + dz * dz)
            if n > prm['hold_max_vel']:
                g = prm['hold_max_vel'] / n
                dx, dy, dz = dx * g, dy * g, dz * g
            yaw_rate = prm['yaw_kp'] * wrap_angle(self.yaw_des - yaw)
        else:
            c, s = math.cos(yaw), math.sin(yaw)
            cx, cy, cz, yaw_rate = self.cmd.tolist()
            dx, dy, dz = c * cx - s * cy, s * cx + c * cy, cz
        # velocity PI -> desired acceleration; anti-windup: the integral's share of the
        # acceleration bounded to 3 m/s^2
        ex, ey, ez = dx - vx, dy - vy, dz - vz
        kxy, kz = prm['vel_kp_xy'], prm['vel_kp_z']
        ixy, iz = prm['vel_ki_xy'], prm['vel_ki_z']
        lxy = 3.0 / max(ixy, 1e-9) if ixy > 0 else 0.0
        lz = 3.0 / max(iz, 1e-9) if iz > 0 else 0.0
        ix, iy, izz = self._vi.tolist()
        ix = min(max(ix + ex * dt, -lxy), lxy)
        iy = min(max(iy + ey * dt, -lxy), lxy)
        izz = min(max(izz + ez * dt, -lz), lz)
        self._vi = np.array([ix, iy, izz])
        m = self.mass
        fx = m * (kxy * ex + ixy * ix)
        fy = m * (kxy * ey + ixy * iy)
        fz = max(m * (kz * ez + iz * izz + GRAVITY), 0.1 * m * GRAVITY)
        # tilt limit
        fxy = math.hypot(fx, fy)
        tmax = math.tan(prm['max_tilt'])
        if fxy > fz * tmax:
            fx *= fz * tmax / fxy
            fy *= fz * tmax / fxy
        nf = math.sqrt(fx * fx + fy * fy + fz * fz)
        zx, zy, zz = fx / nf, fy / nf, fz / nf           # the desired body z
        # desired body y: z x (cos yaw, sin yaw, 0), normalized; body x = y x z
        c, s = math.cos(yaw), math.sin(yaw)
        yx, yy, yz = -zz * s, zz * c, zx * s - zy * c
        n = math.sqrt(yx * yx + yy * yy + yz * yz)
        yx, yy, yz = yx / n, yy / n, yz / n
        xx, xy, xz = yy * zz - yz * zy, yz * zx - yx * zz, yx * zy - yy * zx
        # attitude error e_r = vee(R_des^T R - R^T R_des) / 2 (columns of R: body axes)
        er0 = 0.5 * ((zx * r01 + zy * r11 + zz * r21) - (r02 * yx + r12 * yy + r22 * yz))
        er1 = 0.5 * ((xx * r02 + xy * r12 + xz * r22) - (r00 * zx + r10 * zy + r20 * zz))
        er2 = 0.5 * ((yx * r00 + yy * r10 + yz * r20) - (r01 * xx + r11 * xy + r21 * xz))
        ox, oy, oz = self.omega.tolist()
        w0 = r00 * ox + r10 * oy + r20 * oz                 # body rates: R^T omega
        w1 = r01 * ox + r11 * oy + r21 * oz
        w2 = r02 * ox + r12 * oy + r22 * oz
        j0, j1, j2 = self.inertia.tolist()
        kr, kw = self._kr, self._kw
        t0 = j0 * (-kr * er0 - kw * w0)
        t1 = j1 * (-kr * er1 - kw * w1)
        t2 = j2 * (-kr * er2 - kw * (w2 - yaw_rate))
        # gyroscopic term w x (J w)
        h0, h1, h2 = j0 * w0, j1 * w1, j2 * w2
        t0 += w1 * h2 - w2 * h1
        t1 += w2 * h0 - w0 * h2
        t2 += w0 * h1 - w1 * h0
        thrust = min(max(fx * r02 + fy * r12 + fz * r22, 0.0), prm['max_thrust'])
        cxy, cz = prm['drag_xy'], prm['drag_z']
        if air is not None:                                  # velocity relative to the air
            vx, vy, vz = vx - air[0], vy - air[1], vz - air[2]
        gx = r02 * thrust - cxy * vx * abs(vx)
        gy = r12 * thrust - cxy * vy * abs(vy)
        gz = r22 * thrust - cz * vz * abs(vz)
        p = self._p
        p.applyExternalForce(self.body, -1, [gx, gy, gz], [px, py, pz], p.WORLD_FRAME,
                             physicsClientId=self.client)
        p.applyExternalTorque(self.body, -1, [r00 * t0 + r01 * t1 + r02 * t2,
                                              r10 * t0 + r11 * t1 + r12 * t2,
                                              r20 * t0 + r21 * t1 + r22 * t2],
                              p.WORLD_FRAME, physicsClientId=self.client)
        ax, ay, az = gx / m, gy / m, gz / m                  # body: R^T force / m
        self.specific_force = np.array([r00 * ax + r10 * ay + r20 * az,
                                        r01 * ax + r11 * ay + r21 * az,
                                        r02 * ax + r12 * ay + r22 * az])
