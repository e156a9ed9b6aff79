"""The pose at an image's stamp before its scan is matched (no ROS master)."""
import math

import numpy as np
import pytest

from vision_tracking.estimation.prediction import MAX_RATE, PosePredictor, YawRateHistory
from vision_tracking.geometry import Transform, matrix_to_rpy, rpy_to_matrix, rpy_to_quat


def pose(t, roll=0.0, pitch=0.0):
    """A tracker flying at (0.5, -0.3, 0.05) m/s, turning at 0.4 rad/s, at ``t``."""
    return Transform(rpy_to_matrix(roll, pitch, 0.3 + 0.4 * t),
                     np.array([1.0 + 0.5 * t, 2.0 - 0.3 * t, 1.7 + 0.05 * t]))


def imu(p, t0, t1, roll_rate=1.0):
    """IMU samples at 100 Hz from t0 to t1: roll ramping at ``roll_rate`` rad/s, pitch
    -0.1 rad, any yaw (the predictor takes roll and pitch only)."""
    for k in range(int(round(t0 * 100)), int(round(t1 * 100)) + 1):
        t = 0.01 * k
        assert p.imu(t, rpy_to_quat(roll_rate * t, -0.1, 2.0 + t))


def test_constant_velocity_and_the_imus_attitude_at_the_stamp():
    p = PosePredictor(max_ahead=0.06)
    imu(p, 0.0, 0.15)
    t = 0.15                                  # the image; the latest pose 25 ms older
    got = p.predict(t, 0.125, pose(0.125, 0.125, -0.1), 0.115, pose(0.115, 0.115, -0.1))
    want = pose(t)
    assert np.allclose(got.t, want.t, atol=1e-12)
    roll, pitch, yaw = matrix_to_rpy(got.R)
    assert roll == pytest.approx(0.15, abs=1e-9)        # the IMU at t, not at 0.125
    assert pitch == pytest.approx(-0.1, abs=1e-9)
    assert yaw == pytest.approx(0.3 + 0.4 * t, abs=1e-9)


def test_yaw_across_pi_is_carried_the_short_way():
    p = PosePredictor()
    imu(p, 0.0, 0.1, roll_rate=0.0)
    a = Transform(rpy_to_matrix(0.0, -0.1, math.pi - 0.01), np.zeros(3))
    b = Transform(rpy_to_matrix(0.0, -0.1, -math.pi + 0.01), np.zeros(3))
    got = p.predict(0.1, 0.09, b, 0.08, a)    # +0.02 rad in 10 ms
    assert matrix_to_rpy(got.R)[2] == pytest.approx(-math.pi + 0.03, abs=1e-9)


@pytest.mark.parametrize('t, t1, t0, imu_until, why', [
    (0.20, 0.125, 0.115, 0.20, 'further ahead than max_ahead'),
    (0.10, 0.125, 0.115, 0.20, 'before the latest pose: tf interpolates, no prediction'),
    (0.15, 0.125, 0.125, 0.20, 'no velocity from one pose'),
    (0.15, 0.125, 0.115, 0.14, 'the IMU has not reached the stamp'),
])
def test_no_prediction(t, t1, t0, imu_until, why):
    p = PosePredictor(max_ahead=0.06)
    imu(p, 0.0, imu_until)
    assert p.predict(t, t1, pose(t1), t0, pose(t0)) is None, why


def test_no_imu_no_prediction_and_bad_orientations_kept_out():
    p = PosePredictor()
    assert p.predict(0.15, 0.125, pose(0.125), 0.115, pose(0.115)) is None
    assert not p.imu(0.1, (0.0, 0.0, 0.0, 2.0))
    assert not p.imu(0.1, (float('nan'), 0.0, 0.0, 1.0))
    assert len(p.attitude) == 0
    with pytest.raises(ValueError, match='max_ahead'):
        PosePredictor(max_ahead=float('nan'))


def wobble(t):
    """A tracker whose yaw wobbles with its attitude (3 Hz, 20 mrad) while it turns at
    0.4 rad/s, rolled 0.2 and pitched -0.1 rad: (yaw, yaw rate) at ``t``."""
    w = 2.0 * math.pi * 3.0
    return 0.3 + 0.4 * t + 0.02 * math.sin(w * t), 0.4 + 0.02 * w * math.cos(w * t)


def gyro_imu(p, t0, t1, roll=0.2, pitch=-0.1):
    """IMU samples at 100 Hz: the body rates of ``wobble``'s yaw rate at a fixed roll and
    pitch (q = yaw rate sin(roll) cos(pitch), r = yaw rate cos(roll) cos(pitch))."""
    for k in range(int(round(t0 * 100)), int(round(t1 * 100)) + 1):
        t = 0.01 * k
        _, rate = wobble(t)
        gyro = (-rate * math.sin(pitch), rate * math.sin(roll) * math.cos(pitch),
                rate * math.cos(roll) * math.cos(pitch))
        assert p.imu(t, rpy_to_quat(roll, pitch, 5.0), gyro)


def wobbling_pose(t):
    return Transform(rpy_to_matrix(0.2, -0.1, wobble(t)[0]), np.array([1.0, 2.0, 1.7]))


def test_the_yaw_is_turned_by_the_gyro_not_carried_on_at_the_poses_rate():
    t, t1, t0 = 2.15, 2.125, 2.1
    p = PosePredictor()
    gyro_imu(p, 1.5, 2.15)
    got = matrix_to_rpy(p.predict(t, t1, wobbling_pose(t1), t0, wobbling_pose(t0)).R)[2]
    assert got == pytest.approx(wobble(t)[0], abs=1e-4)     # trapezoids at 100 Hz: 3e-5
    # without body rates, the poses' rate: the wobble makes it off by more than 1 mrad
    q = PosePredictor()
    imu(q, 1.5, 2.15, roll_rate=0.0)
    cv = matrix_to_rpy(q.predict(t, t1, wobbling_pose(t1), t0, wobbling_pose(t0)).R)[2]
    assert abs(cv - wobble(t)[0]) > 1e-3


def test_the_gyro_must_cover_both_stamps_else_the_poses_rate():
    p = PosePredictor()
    imu(p, 0.0, 0.13, roll_rate=0.0)       # orientation only up to 0.13
    gyro_imu(p, 0.14, 0.15)                # body rates from 0.14: not back to t1 = 0.125
    got = p.predict(0.15, 0.125, pose(0.125, 0.0, -0.1), 0.115, pose(0.115, 0.0, -0.1))
    assert matrix_to_rpy(got.R)[2] == pytest.approx(0.3 + 0.4 * 0.15, abs=1e-9)


def test_yaw_rate_integral_is_exact_for_a_linear_rate_and_none_outside():
    h = YawRateHistory()
    for k in range(11):
        h.add(0.01 * k, 1.0 + 2.0 * 0.01 * k)          # rate 1 + 2 t
    assert h.integral(0.013, 0.087) == pytest.approx(
        (0.087 - 0.013) + (0.087 ** 2 - 0.013 ** 2), abs=1e-12)
    assert h.integral(0.05, 0.05) == 0.0
    assert h.integral(0.0, 0.1) == pytest.approx(0.1 + 0.01, abs=1e-12)
    assert h.integral(-0.001, 0.05) is None and h.integral(0.05, 0.101) is None
    h.add(0.1, 99.0)                                    # a copy of the last stamp: kept out
    assert h.integral(0.09, 0.1) == pytest.approx(0.01 * (1.0 + 0.19), abs=1e-12)
    h.add(0.05, 0.0)                                    # time went back: a new history
    assert len(h) == 1 and h.integral(0.0, 0.1) is None


@pytest.mark.parametrize('gyro', [(float('nan'), 0.0, 0.0), (0.0, 0.0, float('inf')),
                                  (0.0, 0.0, MAX_RATE + 1.0)])
def test_impossible_body_rates_keep_the_whole_sample_out(gyro):
    p = PosePredictor()
    assert not p.imu(0.1, rpy_to_quat(0.0, 0.0, 0.0), gyro)
    assert len(p.attitude) == 0 and len(p.yaw_rate) == 0
