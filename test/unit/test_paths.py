"""Target paths and the path follower (no ROS master)."""
import math

import numpy as np
import pytest

from vision_tracking.config import ConfigError
from vision_tracking.evaluation import point_to_polyline
from vision_tracking.control.driver import PathDriver
from vision_tracking.control.paths import circle, figure8, make_path, rectangle


def test_rectangle_and_circle_geometry():
    r = rectangle((0, 0), (2.0, 1.0))
    assert r.length == pytest.approx(6.0)
    assert r.at(0.0)[0] == pytest.approx([-1.0, -0.5])
    assert r.at(2.5)[0] == pytest.approx([1.0, 0.0])
    c = circle((1, 1), 0.5)
    assert c.length == pytest.approx(math.pi, rel=1e-4)
    assert c.start == pytest.approx([1.0, 0.5])
    f = figure8((0, 0), (2.0, 1.0))
    assert np.abs(f.points[:, 0]).max() == pytest.approx(1.0, abs=1e-3)


def test_follower_walks_the_rectangle_and_stops_at_corners():
    path = rectangle((0, 0), (2.0, 1.6))
    f = PathDriver(path, speed=0.3, altitude=0.3)
    pos, dt, t = np.array([-1.0, -0.8, 0.3]), 0.02, 0.0
    speeds, devs = [], []
    while f.phase != 'done' and t < 60:
        v = f.step(t, pos)
        pos = pos + v * dt                     # a perfect velocity-following vehicle
        t += dt
        speeds.append(np.linalg.norm(v[:2]))
        devs.append(point_to_polyline([pos[:2]], path.points)[0])
    assert f.phase == 'done'
    assert 24.0 < t < 28.0                      # 7.2 m at 0.3 m/s, a little slower at corners
    assert max(speeds) <= 0.31                  # the speed, plus a little error feedback
    assert max(devs) < 0.01                     # it turns the corners, not around them
    assert np.linalg.norm(pos[:2] - [-1.0, -0.8]) < 0.02


def test_the_reference_slows_into_tight_curves():
    """Gerono's figure eight x = a sin t, y = b sin 2t turns with radius a^2 / (8 b) at the
    top of each lobe (t = pi/4): there the reference is no faster than sqrt(accel R);
    on its flat middle it runs at full speed."""
    a, b, accel = 1.0, 0.8, 0.5
    f = PathDriver(figure8((0, 0), (2 * a, 2 * b)), speed=0.5, altitude=0.3, accel=accel)
    top = int(np.argmin(np.linalg.norm(f.path.points - [a / math.sqrt(2), b], axis=1)))
    radius = a ** 2 / (8 * b)
    assert f.ref_speed(f.path.s[top]) <= math.sqrt(accel * radius) * 1.05
    assert f.ref_speed(f.path.s[top]) >= math.sqrt(accel * radius) * 0.8
    middle = len(f.path.points) // 2               # t = pi: the crossing, straight
    assert f.path.points[middle] == pytest.approx([0.0, 0.0], abs=1e-9)
    assert f.ref_speed(f.path.s[middle]) == pytest.approx(0.5)


def test_the_lag_feed_forward_keeps_a_lagging_vehicle_on_its_path():
    """A vehicle whose velocity follows its command with a 1/3 s lag: with the lag fed
    forward it keeps closer to the rectangle, and does not overshoot the path's speed."""
    path = rectangle((0, 0), (2.0, 1.6))
    out = []
    for lag in (0.0, 1.0 / 3.0):
        f = PathDriver(path, speed=0.5, altitude=0.3, kp=3.0, lag=lag)
        pos, vel, dt, t = np.array([-1.0, -0.8, 0.3]), np.zeros(3), 0.01, 0.0
        speeds, devs = [], []
        while f.phase != 'done' and t < 60:
            vel += (f.step(t, pos) - vel) * dt * 3.0
            pos = pos + vel * dt
            t += dt
            speeds.append(np.linalg.norm(vel[:2]))
            devs.append(point_to_polyline([pos[:2]], path.points)[0])
        out.append((max(speeds), max(devs)))
    assert out[1][1] < 0.7 * out[0][1], out
    assert out[1][0] < out[0][0] and out[1][0] < 0.5 * 1.15, out


def test_bad_paths_named():
    with pytest.raises(ConfigError) as e:
        make_path('spiral', (0.0, 0.0), (2.0, 1.6), 0.8)
    assert '~path' in str(e.value)
    with pytest.raises(ConfigError):
        make_path('circle', (0.0, 0.0), (2.0, 1.6), -1)
    with pytest.raises(ConfigError):
        make_path('waypoints', (0.0, 0.0), (2.0, 1.6), 0.8, '/no/such.yaml')


def test_teleop_keys():
    from vision_tracking.control.teleop import Teleop
    t = Teleop(speed=0.4, hold=0.5)
    assert t.key('i', 0.0) and t.step(0.1) == pytest.approx([0.4, 0, 0])
    assert t.step(0.6) == pytest.approx([0, 0, 0])       # key released
    assert t.key('l', 1.0) and t.step(1.2) == pytest.approx([0, -0.4, 0])
    assert t.key('+', 1.3) and t.key('u', 1.3)
    assert t.step(1.4) == pytest.approx([0, 0, 0.5])
    assert not t.key('x', 1.5)
    assert t.key(' ', 1.5) and t.step(1.6) == pytest.approx([0, 0, 0])


def _turns(points):
    d = np.diff(points, axis=0)
    h = np.arctan2(d[:, 1], d[:, 0])
    return np.abs((np.diff(h) + math.pi) % (2 * math.pi) - math.pi)


def test_the_star_turns_sharply_at_each_vertex():
    from vision_tracking.control.paths import star
    s = star((0.0, 0.0), (2.0, 2.0))
    assert s.closed and len(s.points) == 6
    turns = np.degrees(_turns(np.vstack([s.points, s.points[1:2]])))
    assert turns == pytest.approx([144.0] * 5, abs=1e-6)
    assert np.abs(s.points).max() <= 1.0 + 1e-9


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_the_random_path_stays_in_its_box_within_its_curvature(seed):
    """40 m inside the 2 x 1.6 m box, no turn sharper than ~random/min_radius (0.4 m),
    the same path for the same seed and another for another."""
    from vision_tracking.control.driver import target_path
    p = target_path({'path': 'random', 'random/seed': seed})
    assert not p.closed and p.length == pytest.approx(40.0, abs=0.05)
    c = np.array([-2.4, -0.2])
    assert np.all(np.abs(p.points - c) <= np.array([1.0, 0.8]) + 1e-9)
    assert (_turns(p.points) / 0.02).max() <= 1 / 0.4 + 1e-6
    again = target_path({'path': 'random', 'random/seed': seed})
    other = target_path({'path': 'random', 'random/seed': seed + 10})
    assert np.array_equal(p.points, again.points)
    assert not np.allclose(p.points[:200], other.points[:200])
    # it wanders: its heading covers every direction
    d = np.diff(p.points, axis=0)
    assert np.ptp(np.arctan2(d[:, 1], d[:, 0])) > 5.0


def test_a_fast_driver_on_the_random_path_keeps_its_lateral_acceleration():
    """At 2 m/s with ~accel 3 m/s^2 the reference slows where the path curves: its
    lateral acceleration v^2 kappa stays within 10 % of ~accel at every vertex, and it
    is fast where the path is straight enough."""
    from vision_tracking.control.driver import target_path
    p = target_path({'path': 'random'})
    f = PathDriver(p, speed=2.0, altitude=0.3, accel=3.0)
    kappa = _turns(p.points) / 0.02
    v = np.array([f.ref_speed(x) for x in p.s[1:-1]])
    assert (v ** 2 * kappa).max() <= 3.0 * 1.1, (v ** 2 * kappa).max()
    assert v.max() > 1.5 and v.min() < 1.5


def test_a_random_path_too_tight_for_its_box_is_named():
    with pytest.raises(ConfigError) as e:
        make_path('random', (0, 0), (1.0, 1.0), 0.8, random=(10.0, 0.5, 0))
    assert '~random/min_radius' in str(e.value)
