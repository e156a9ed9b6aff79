"""Scripted flights in the simulator core (no ROS), recorded for tests and benchmarks."""
import math

import numpy as np

from vision_tracking import constants
from vision_tracking.control.driver import PathDriver
from vision_tracking.control.paths import Path2D
from vision_tracking.geometry import wrap_angle


def tracker_square(side=2.0, speed=0.5, turn=math.pi / 2, start=constants.PAPER_START[:2],
                   direction=(-1.0, 1.0)):
    """Waypoints (N, 2) of a square of ``side`` m from ``start`` (towards ``direction``'s
    x and y signs), back to the start."""
    x0, y0 = start
    sx, sy = direction
    return np.array([[x0, y0], [x0 + sx * side, y0], [x0 + sx * side, y0 + sy * side],
                     [x0, y0 + sy * side], [x0, y0]])


def fly_tracker(sim, waypoints, speed=0.5, final_yaw_turn=0.0, yaw_rate=0.5, settle=1.0,
                climb_to=None, climb_rate=0.5, every=8):
    """Fly the tracker through ``waypoints`` at ``speed`` (m/s), then turn its yaw by
    ``final_yaw_turn`` (rad), then optionally climb to ``climb_to`` (m).

    Returns a dict of lists: 'scan' [(t, ranges, true pos, true quat)],
    'imu' [(t, ImuReading)],
    'gt' [(t, pos, quat)], 'baro', 'sonar' [(t, value)].
    """
    rec = {'scan': [], 'imu': [], 'gt': [], 'baro': [], 'sonar': [], 'camera': []}
    d = sim.drones['tracker']
    follower = PathDriver(Path2D(waypoints, closed=False), speed, d.pos[2], kp=1.5)
    phase, turned, yaw0, t_phase = 'path', 0.0, None, None
    k = 0
    while True:
        if k % every == 0:
            t = sim.time
            if phase == 'path':
                v = follower.step(t, d.pos)
                if follower.phase == 'done':
                    phase, t_phase = 'settle', t
                wz = 0.0
            elif phase == 'settle':
                v, wz = np.zeros(3), 0.0
                if t - t_phase > settle:
                    phase, yaw0 = 'turn', d.yaw
            elif phase == 'turn':
                v = np.zeros(3)
                turned = wrap_angle(d.yaw - yaw0)
                left = final_yaw_turn - turned
                wz = max(-yaw_rate, min(yaw_rate, 2.0 * left))
                if abs(left) < 0.002:
                    phase, t_phase = 'hold', t
            elif phase == 'hold':
                v, wz = np.zeros(3), 0.0
                if t - t_phase > settle:
                    if climb_to is None:
                        break
                    phase = 'climb'
            else:
                v, wz = np.array([0.0, 0.0, climb_rate]), 0.0
                if d.pos[2] >= climb_to:
                    break
            c, s = math.cos(d.yaw), math.sin(d.yaw)
            sim.set_command('tracker', c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2], wz)
        k += 1
        for r in sim.step():
            if r.role != 'tracker':
                continue
            t = r.stamp_ns * 1e-9
            if r.sensor == 'lidar':
                rec['scan'].append((t, r.data, d.pos.copy(), d.quat.copy()))
            elif r.sensor == 'imu':
                rec['imu'].append((t, r.data))
            elif r.sensor == 'ground_truth':
                rec['gt'].append((t, r.data.pos, r.data.quat))
            elif r.sensor in ('baro', 'sonar'):
                rec[r.sensor].append((t, r.data))
        if sim.time > 300:
            raise RuntimeError('scripted flight did not finish')
    return rec


def fly_target(sim, driver, seconds, every=8):
    """Step ``sim`` for ``seconds`` while ``driver`` (a PathDriver) drives the target
    (yaw 0, so world frame = its cmd_vel frame), commanding every ``every`` steps.
    Returns [(stamp_s, rgb image, target position (3,))] of the tracker's camera frames."""
    frames = []
    n = int(round(seconds * sim.cfg.physics_rate))
    for k in range(n):
        if k % every == 0:
            v = driver.step(sim.time, sim.drones['target'].pos)
            sim.set_command('target', v[0], v[1], v[2], 0.0)
        for r in sim.step():
            if r.sensor == 'camera' and r.role == 'tracker':
                frames.append((r.stamp_ns * 1e-9, r.data, sim.drones['target'].pos.copy()))
    return frames
