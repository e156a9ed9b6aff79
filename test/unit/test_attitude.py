"""The IMU attitude history that levels each scan at its own stamp (no ROS master)."""
import math

import pytest

from vision_tracking.estimation.attitude import AttitudeHistory


def test_interpolates_between_samples_and_clamps_outside():
    h = AttitudeHistory(horizon=1.0)
    assert h.at(0.0) is None
    for k in range(11):                       # 100 Hz, roll ramps at 0.5 rad/s
        t = 0.01 * k
        h.add(t, 0.5 * t, -0.2 * t, 1e-4)
    r, p, v = h.at(0.0425)
    assert r == pytest.approx(0.02125, abs=1e-12)
    assert p == pytest.approx(-0.0085, abs=1e-12)
    assert v == pytest.approx(1e-4)
    assert h.at(-1.0)[0] == 0.0               # before the first: the first
    assert h.at(5.0)[0] == pytest.approx(0.05)  # after the last: the last


def test_forgets_beyond_the_horizon_and_restarts_when_time_goes_back():
    h = AttitudeHistory(horizon=0.5)
    for k in range(200):
        h.add(0.01 * k, math.sin(k), 0.0, 1e-4)
    assert len(h) == 51                       # 1.49 .. 1.99 s
    h.add(0.2, 0.3, 0.1, 1e-4)                # a bag looped
    assert len(h) == 1 and h.at(1.0)[:2] == (0.3, 0.1)


def test_an_orientation_that_is_no_unit_quaternion_gives_no_attitude():
    from vision_tracking.estimation.attitude import roll_pitch_of_quat
    from vision_tracking.estimation.tracker_pose import Localizer
    from vision_tracking.geometry import rpy_to_quat
    q = rpy_to_quat(0.1, -0.05, 0.3)
    r, p = roll_pitch_of_quat(q)
    assert r == pytest.approx(0.1) and p == pytest.approx(-0.05)
    # a driver's rounding (norm 1.05) is taken; an unset (0, 0, 0, 0), a doubled or a
    # half quaternion is not: it would level the scans by a made-up attitude
    assert roll_pitch_of_quat([1.05 * v for v in q]) is not None
    for bad in ([0.0, 0.0, 0.0, 0.0], [2.0 * v for v in q], [0.5 * v for v in q],
                [float('nan'), 0.0, 0.0, 1.0]):
        assert roll_pitch_of_quat(bad) is None, bad
    warnings = []
    loc = Localizer(initial_pose=(0.0, 0.0, 2.5, 0.0), warn=warnings.append)
    assert loc.imu(0.0, [0.0, 0.0, 0.0, 2.0], 1e-4) == []
    assert len(loc.attitude) == 0 and any('unit quaternion' in w for w in warnings)
