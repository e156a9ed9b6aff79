"""The pose at an image's stamp before its scan is matched (no ROS master)."""
import math

import numpy as np
import pytest

from vision_tracking.estimation.prediction import PosePredictor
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
