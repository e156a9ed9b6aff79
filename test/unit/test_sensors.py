"""Camera projection and rendering, lidar ranges, barometer and sonar (no ROS master)."""
import math

import cv2
import numpy as np
import pytest

from sim_helpers import make_sim, run_for, world_file
from vision_tracking import conversions as conv


def _project_with_camera_info(info, p_optical):
    K = np.array(info.K).reshape(3, 3)
    uvw = K @ p_optical
    return uvw[:2] / uvw[2]


def _dark_blobs(gray, level=128):
    n, labels, stats, cents = cv2.connectedComponentsWithStats(
        (gray < level).astype(np.uint8), connectivity=8)
    return stats[1:], cents[1:]


@pytest.mark.parametrize('marker_xy', [(-2.37, -0.2), (-4.2, -1.6), (-0.5, 1.2)])
def test_world_point_projects_to_predicted_pixel_and_shows_there(marker_xy):
    """A known world point (the centre of a thin dark square on the floor) projects
    through camera_info and tf to a pixel; the rendered square is centred on that pixel
    within 1 px, and the pixel is dark."""
    x, y = marker_xy
    wf = world_file([{'name': 'marker', 'center': [x, y, 0.001], 'size': [0.2, 0.2, 0.002],
                      'color': [0.1, 0.1, 0.1]}])
    sim = make_sim(target={'spawn': [10.0, 10.0, 0.3, 0.0]}, world_file=wf)
    try:
        T = sim.camera_pose('tracker')
        info = conv.camera_info_msg(sim.cfg.camera, conv.header('cam', None))
        p_opt = T.inverse().apply(np.array([x, y, 0.002]))
        u, v = _project_with_camera_info(info, p_opt)
        gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
        stats, cents = _dark_blobs(gray)
        assert len(stats) == 1
        cu, cv_ = cents[0]
        assert math.hypot(cu - u, cv_ - v) < 1.0, (cu, cv_, u, v)
        assert gray[int(round(v)), int(round(u))] < 80
        # its size agrees with the pinhole model too (0.2 m at the camera's height)
        side = 0.2 * sim.cfg.camera.fx / p_opt[2]
        assert abs(math.sqrt(stats[0][4]) - side) < 1.5
    finally:
        sim.close()


def test_raster_and_tinyrenderer_agree():
    """The fast renderer and PyBullet's TinyRenderer put the target in the same place."""
    sim = make_sim(world_file=world_file([]))
    try:
        a = cv2.cvtColor(sim.render('tracker', 'raster'), cv2.COLOR_RGB2GRAY)
        b = cv2.cvtColor(sim.render('tracker', 'tiny'), cv2.COLOR_RGB2GRAY)
        (sa, ca), (sb, cb) = _dark_blobs(a), _dark_blobs(b)
        assert len(sa) == len(sb) == 1
        assert np.linalg.norm(ca[0] - cb[0]) < 1.5
    finally:
        sim.close()


def test_lidar_range_to_known_wall_within_3_sigma():
    wall_x = 3.0
    wf = world_file([{'name': 'w', 'center': [wall_x + 0.1, 0, 1.5], 'size': [0.2, 20, 3.0],
                      'color': [0.3, 0.3, 0.3]}])
    sim = make_sim(world_file=wf, tracker={'spawn': [0.0, 0.0, 1.5, 0.0],
                                           'sensors': ['lidar']},
                   target={'spawn': [-5, -5, 0.3, 0]})
    try:
        scans = []
        run_for(sim, 0.5, lambda s, r: scans.extend(x.data for x in r if x.sensor == 'lidar'))
        assert len(scans) == 20
        lid = sim.cfg.lidar
        angles = lid.angle_min + lid.increment * np.arange(lid.beams)
        # the laser is mounted upside down: beam angle a points along body (cos a, -sin a)
        T = sim.body_transform('tracker') * sim.cfg.lidar_mount
        ranges = scans[-1]
        sel = np.abs(angles) < math.radians(40)
        dirs = np.stack([np.cos(angles), np.sin(angles), 0 * angles], 1) @ T.R.T
        expected = (wall_x - T.t[0]) / dirs[:, 0]
        err = ranges[sel] - expected[sel]
        assert np.all(np.abs(err) < 3 * lid.noise), np.abs(err).max()
        # noise really is there, about the configured sigma
        assert 0.5 * lid.noise < np.std(err) < 1.5 * lid.noise
        # beams pointing away from the only wall see nothing: +inf
        assert np.all(np.isinf(ranges[np.abs(angles) > math.radians(120)]))
    finally:
        sim.close()


def test_lidar_above_the_walls_sees_nothing():
    sim = make_sim(tracker={'spawn': [-2.0, 0.0, 3.6, 0.0], 'sensors': ['lidar']})
    try:
        scans = []
        run_for(sim, 0.1, lambda s, r: scans.extend(x.data for x in r if x.sensor == 'lidar'))
        assert np.all(np.isinf(scans[-1]))
    finally:
        sim.close()


def test_baro_sonar_imu_readings():
    sim = make_sim(seed=3)
    try:
        got = {}
        run_for(sim, 2.0, lambda s, r: [got.setdefault(x.sensor, []).append(x.data)
                                        for x in r if x.role == 'tracker'])
        assert len(got['baro']) == 20 and len(got['sonar']) == 20 and len(got['imu']) == 200
        baro = np.array(got['baro'])
        bias = sim.baro['tracker'].bias
        assert abs(np.mean(baro) - (2.68734 + bias)) < 0.1
        # sonar sees the floor from 2.6 m (within its 3 m range)
        sonar = np.array(got['sonar'])
        assert np.all(np.abs(sonar - (2.68734 - 0.07)) < 0.03)
        acc = np.array([i.accel for i in got['imu']])
        assert abs(acc[:, 2].mean() - 9.81) < 0.1
    finally:
        sim.close()


def test_noise_is_seeded():
    def scans(seed):
        s = make_sim(seed=seed)
        try:
            out = []
            run_for(s, 0.2, lambda sim_, r: out.extend(x.data for x in r if x.sensor == 'lidar'))
            return np.array(out)
        finally:
            s.close()
    a, b, c = scans(1), scans(1), scans(2)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_camera_effects_noise_blur_and_brightness_are_seeded_and_do_what_they_say():
    from vision_tracking.sim.sensors import CameraEffects, CameraModel
    cam = CameraModel(64, 48, math.radians(100.0))
    img = np.full((48, 64, 3), 200, np.uint8)
    img[:, 30:34] = 20                                   # a thin dark vertical bar
    off = CameraEffects(cam)
    assert not off.active and off.apply(img, (0.0, 0.0), None) is img
    noisy = CameraEffects(cam, noise_std=5.0, brightness_std=0.1)
    a = noisy.apply(img, (0.0, 0.0), np.random.default_rng(3))
    b = noisy.apply(img, (0.0, 0.0), np.random.default_rng(3))
    assert np.array_equal(a, b) and not np.array_equal(a, img)     # seeded, not ideal
    blur = CameraEffects(cam, exposure=0.02)
    across = blur.apply(img, (8.0, 0.0), None)          # motion across the bar: smeared
    along = blur.apply(img, (0.0, 8.0), None)           # along it: unchanged inside
    assert across[24, 30:34].min() > 60 and across[24, 26:38].max() < 200
    assert np.array_equal(along[10:38], img[10:38])
