"""The paper's Eq. (1) and the pinhole transform (no ROS master)."""
import math

import numpy as np
import pytest

from vision_tracking.geometry import Transform, rpy_to_matrix
from vision_tracking.perception import target_localizer
from vision_tracking.perception.target_localizer import scale_transform
from vision_tracking.perception.transform import PinholeTransform, intersect_plane
from vision_tracking.sim.sensors import R_BASE_OPTICAL, CameraModel


def pinhole(**given):
    """A PinholeTransform from the target localizer's params (its defaults but ``given``)."""
    p = target_localizer.SCHEMA.resolve(given)
    return PinholeTransform(p.target_height, p.initial_position, p.desired_path)


def test_scale_mode_reproduces_eq1_worked_by_hand():
    t = scale_transform()
    # 32 / 3780 = 0.0084656 m per pixel
    assert t.k == pytest.approx(0.008465608, rel=1e-6)
    # d_p = (10, 20) px -> d_r = (0.084656, -0.169312) m
    assert t.displacement(10, 20) == pytest.approx([0.0846561, -0.1693122], abs=1e-6)
    # a trajectory: frames at (200, 330), (210, 330), (210, 310), (195.5, 312)
    p1 = t.desired(200, 330)
    assert p1 == pytest.approx([-2.3744, -0.6065, 2.68734])
    p2 = t.desired(210, 330)           # +10 px right: +0.084656 m in x
    assert p2 == pytest.approx([-2.289744, -0.6065, 2.68734], abs=1e-6)
    p3 = t.desired(210, 310)           # -20 px down (i.e. up the image): +0.169312 m in y
    assert p3 == pytest.approx([-2.289744, -0.437188, 2.68734], abs=1e-6)
    p4 = t.desired(195.5, 312)         # -14.5 px, +2 px: -0.122751, -0.016931
    assert p4 == pytest.approx([-2.412495, -0.454119, 2.68734], abs=1e-6)
    # the target position: offset from the image centre (319.5, 239.5), on the target's
    # plane (~target_height: the marker on its top, 0.335 m)
    assert t.target(319.5 + 100, 239.5 - 50) == pytest.approx(
        [-2.3744 + 0.8465608, -0.6065 + 0.4232804, 0.335], abs=1e-6)
    t.reset()
    assert t.desired(0, 0) == pytest.approx([-2.3744, -0.6065, 2.68734])


def _camera_pose(pos, roll=0.0, pitch=0.0, yaw=math.pi / 2):
    """Optical frame pose in map of a downward camera on a body at ``pos``."""
    R_body = rpy_to_matrix(roll, pitch, yaw)
    return R_body @ R_BASE_OPTICAL, np.asarray(pos, dtype=float)


@pytest.mark.parametrize('altitude', [1.0, 2.7, 5.0])
@pytest.mark.parametrize('tilt', [(0.0, 0.0), (math.radians(5), 0.0), (0.0, math.radians(5)),
                                  (math.radians(-5), math.radians(5))])
def test_pinhole_recovers_a_ground_point_within_1cm(altitude, tilt):
    cam = CameraModel(640, 480, math.radians(100))
    R, t = _camera_pose([-2.0, -0.5, altitude], *tilt)
    for ground in ([-2.3, -0.2, 0.0], [-1.2, -1.1, 0.0], [-2.0, -0.5, 0.0]):
        p_opt = R.T @ (np.array(ground) - t)
        u, v = cam.project(p_opt)
        assert 0 <= u < 640 and 0 <= v < 480
        # detections are reported to 0.01 px at best: round to be realistic
        u, v = round(u, 2), round(v, 2)
        got = pinhole(target_height=0.0).target(cam.K, R, t, u, v)
        assert np.linalg.norm(got - ground) < 0.01, (got, ground)


def test_scale_mode_is_wrong_away_from_its_altitude_pinhole_is_not():
    """Why the pinhole mode exists: Eq. (1)'s 8.47 mm/px is right near 2.27 m above the
    target plane with fx = 268.5 only."""
    cam = CameraModel(640, 480, math.radians(100))
    err = {}
    for altitude in (1.0, 5.0):
        R, t = _camera_pose([0.0, 0.0, altitude])
        a, b = np.array([0.5, 0.3, 0.0]), np.array([-0.4, -0.2, 0.0])
        ua, va = cam.project(R.T @ (a - t))
        ub, vb = cam.project(R.T @ (b - t))
        s = scale_transform()
        d = s.displacement(ub - ua, vb - va)
        err[altitude] = abs(np.linalg.norm(d) - np.linalg.norm((b - a)[:2]))
        pin = pinhole(target_height=0.0)
        dp = pin.target(cam.K, R, t, ub, vb) - pin.target(cam.K, R, t, ua, va)
        assert np.linalg.norm(dp - (b - a)) < 1e-6
    assert err[1.0] > 0.3 and err[5.0] > 0.5


def test_pinhole_rejects_rays_that_miss_the_plane():
    K = CameraModel(640, 480, math.radians(100)).K
    with pytest.raises(ValueError):
        intersect_plane(K, np.eye(3), [0, 0, 1.0], 319.5, 239.5, 0.0)  # looks up (+z)


def test_pinhole_desired_path_modes():
    rel = pinhole(desired_path='relative')
    assert rel.desired([1.0, 2.0, 0.3]) == pytest.approx([-2.3744, -0.6065, 2.68734])
    assert rel.desired([1.5, 1.0, 0.3]) == pytest.approx([-1.8744, -1.6065, 2.68734])
    above = pinhole(desired_path='above')
    assert above.desired([1.5, 1.0, 0.3]) == pytest.approx([1.5, 1.0, 2.68734])


@pytest.mark.parametrize('marker_xy', [(-3.6, 0.5), (-1.2, -1.2), (-2.37, -0.2)])
def test_undistortion_recovers_a_ground_point_within_1cm(marker_xy):
    """A lens with k1 = -0.25 (barrel) in the simulator: the marker's centroid in the
    distorted image, undistorted with camera_info's D by target_localizer's core and cast
    on the ground plane, lands within 1 cm of where the marker is; without D it does not."""
    import os
    import sys
    import cv2
    sys.path.insert(0, os.path.dirname(__file__))
    from sim_helpers import make_sim, world_file
    from vision_tracking.perception.target_localizer import TargetLocalizer
    x, y = marker_xy
    wf = world_file([{'name': 'marker', 'center': [x, y, 0.001], 'size': [0.1, 0.1, 0.002],
                      'color': [0.1, 0.1, 0.1]}])
    D = [-0.25, 0.0, 0.0, 0.0, 0.0]
    sim = make_sim(target={'spawn': [10.0, 10.0, 0.3, 0.0]}, world_file=wf,
                   camera={'distortion': D})
    try:
        T = sim.camera_pose('tracker')
        gray = sim._read_camera('tracker')      # mono8, hector's L8
        _, _, stats, cents = cv2.connectedComponentsWithStats((gray < 128).astype(np.uint8))
        assert len(cents) == 2
        u, v = cents[1]
        cam = sim.cfg.camera
        errs = []
        for d in (D, None):
            loc = TargetLocalizer(transform='pinhole', target_height=0.002)
            loc.intrinsics(cam.K.reshape(-1), cam.width, cam.height, d)
            target, _ = loc.locate(1.0, u, v, T, (cam.width, cam.height))
            errs.append(math.hypot(target[0] - x, target[1] - y))
        assert errs[0] < 0.01, errs
        if abs(x + 2.37) > 0.5:
            assert errs[1] > 0.05, errs                 # the distortion matters there
    finally:
        sim.close()


def _tilted_view(sim, z, roll, pitch, distortion=None):
    """(detection, camera pose, true xy) of the testbed's target under a tracker at ``z``
    tilted by roll/pitch (rad), its camera 0.4 m ahead of the target (as while tracking)."""
    from vision_tracking.geometry import rpy_to_quat
    from vision_tracking.perception.detector import TargetDetector, expected_area
    from vision_tracking import constants
    p = sim._p
    tr, tg = sim.drones['tracker'], sim.drones['target']
    xy = (-2.4, -0.6)
    p.resetBasePositionAndOrientation(tr.body, [xy[0], xy[1] - 0.4, z],
                                      rpy_to_quat(roll, pitch, math.pi / 2),
                                      physicsClientId=sim.client)
    p.resetBasePositionAndOrientation(tg.body, [xy[0], xy[1], 0.3], rpy_to_quat(0, 0, 0.3),
                                      physicsClientId=sim.client)
    tr.read_state()
    tg.read_state()
    gray = sim._read_camera('tracker')      # mono8, hector's L8
    T = sim.camera_pose('tracker')
    cam = sim.cfg.camera
    det = TargetDetector(selection='expected').detect(
        gray, expected_area(0.254, cam.fx, cam.fy, T.t[2] - constants.TARGET_TOP))
    assert det.found
    return det, T, xy


@pytest.mark.parametrize('z', [1.6, 2.2])
@pytest.mark.parametrize('k1', [0.0, -0.25])
def test_the_centroid_on_the_plane_does_not_move_with_the_tilt(z, k1):
    """The image centroid of the (large, close) target moves on the plane with the camera's
    tilt (perspective: 8-13 mm at 7 deg, what drove the tracker to wobble at 1-2 Hz); its
    centroid on the plane, from the area's moments (the detector's spread), stays within
    3 mm of the level camera's, with and without lens distortion."""
    import os
    import sys
    sys.path.insert(0, os.path.dirname(__file__))
    from sim_helpers import make_sim
    from vision_tracking.perception.target_localizer import TargetLocalizer
    D = [k1, 0.0, 0.0, 0.0, 0.0]
    sim = make_sim(camera={'distortion': D} if k1 else {})
    try:
        cam = sim.cfg.camera
        got = {}
        for tilt in [(0.0, 0.0), (0.12, 0.0), (-0.12, 0.0), (0.0, 0.12), (0.0, -0.12)]:
            det, T, xy = _tilted_view(sim, z, *tilt)
            loc = TargetLocalizer(transform='pinhole')
            loc.intrinsics(cam.K.reshape(-1), cam.width, cam.height, D if k1 else None)
            size = (cam.width, cam.height)
            plane, _ = loc.locate(1.0, det.u, det.v, T, size, det.spread)
            image, _ = loc.locate(1.0, det.u, det.v, T, size)
            got[tilt] = (np.array(plane[:2]), np.array(image[:2]), np.array(xy))
        level_p, level_i, xy = got[(0.0, 0.0)]
        assert np.linalg.norm(level_p - xy) < 0.01
        moved_p = max(np.linalg.norm(g[0] - level_p) for g in got.values())
        moved_i = max(np.linalg.norm(g[1] - level_i) for g in got.values())
        assert moved_p < 0.003, (moved_p, moved_i)
        if not k1:
            # (barrel distortion shrinks the near side and hides part of the effect: 3 mm)
            assert moved_i > 0.007, (moved_p, moved_i)
    finally:
        sim.close()


def test_a_spread_that_is_no_covariance_is_refused():
    from vision_tracking.perception.target_localizer import LocateError, TargetLocalizer
    loc = TargetLocalizer(transform='pinhole')
    loc.intrinsics([268.5, 0, 319.5, 0, 268.5, 239.5, 0, 0, 1], 640, 480)
    R = rpy_to_matrix(math.pi, 0.0, 0.0)
    for bad in ([float('nan'), 0, 1], [-1.0, 0, 1], [1.0, 5.0, 1.0], [1e7, 0, 1], [1, 2]):
        with pytest.raises(LocateError):
            loc.locate(1.0, 319.5, 239.5, Transform(R, [0, 0, 2.0]), (640, 480), bad)
    t, _ = loc.locate(1.0, 319.5, 239.5, Transform(R, [0, 0, 2.0]), (640, 480), [0, 0, 0])
    assert t[:2] == pytest.approx([0.0, 0.0], abs=1e-9)


def test_a_detection_outside_the_lens_models_image_circle_is_refused():
    """k1 = -0.25 on this 100 deg camera folds back beyond about 207 px from the centre: no
    ray lands on a distorted pixel there, and undistortPoints returns no answer (a target
    seen there was put 0.9 m off). The localizer refuses it; inside, it undistorts."""
    from vision_tracking.perception.target_localizer import LocateError, TargetLocalizer
    from vision_tracking.perception.transform import distort
    K = [268.5, 0, 319.5, 0, 268.5, 239.5, 0, 0, 1]
    D = [-0.25, 0.0, 0.0, 0.0, 0.0]
    loc = TargetLocalizer(transform='pinhole')
    loc.intrinsics(K, 640, 480, D)
    cam = Transform(rpy_to_matrix(math.pi, 0.0, 0.0), [0.0, 0.0, 2.2])
    with pytest.raises(LocateError):
        loc.locate(1.0, 152.0, 380.0, cam, (640, 480))          # 218 px from the centre
    t, _ = loc.locate(1.0, 193.0, 337.0, cam, (640, 480))       # 160 px: inside
    # the ray of the undistorted pixel lands on the detection again
    ideal = loc.undistort_many([[193.0, 337.0]], np.array(K).reshape(3, 3), (640, 480))
    assert np.allclose(distort(np.array(K).reshape(3, 3), D, ideal), [[193.0, 337.0]],
                       atol=0.05)
    assert np.isfinite(t).all()
