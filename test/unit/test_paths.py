"""Target paths and the path follower (no ROS master)."""
import math

import numpy as np
import pytest

from vision_tracking.config import ConfigError
from vision_tracking.evaluation import point_to_polyline
from vision_tracking.paths import PathFollower, circle, figure8, make_path, rectangle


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
    f = PathFollower(path, speed=0.3, altitude=0.3)
    pos, dt, t = np.array([-1.0, -0.8, 0.3]), 0.02, 0.0
    speeds, devs = [], []
    while f.phase != 'done' and t < 60:
        v = f.command(t, pos)
        pos = pos + v * dt                     # a perfect velocity-following vehicle
        t += dt
        speeds.append(np.linalg.norm(v[:2]))
        devs.append(point_to_polyline([pos[:2]], path.points)[0])
    assert f.phase == 'done'
    assert 24.0 < t < 28.0                      # 7.2 m at 0.3 m/s, a little slower at corners
    assert max(speeds) <= 0.31                  # the speed, plus a little error feedback
    assert max(devs) < 0.01                     # it turns the corners, not around them
    assert np.linalg.norm(pos[:2] - [-1.0, -0.8]) < 0.02


def test_bad_paths_named():
    with pytest.raises(ConfigError) as e:
        make_path('spiral')
    assert '~path' in str(e.value)
    with pytest.raises(ConfigError):
        make_path('circle', radius=-1)
    with pytest.raises(ConfigError):
        make_path('waypoints', waypoints_file='/no/such.yaml')


def test_teleop_keys():
    from vision_tracking.teleop import Teleop
    t = Teleop(speed=0.4, hold=0.5)
    assert t.key('i', 0.0) and t.command(0.1) == pytest.approx([0.4, 0, 0])
    assert t.command(0.6) == pytest.approx([0, 0, 0])       # key released
    assert t.key('l', 1.0) and t.command(1.2) == pytest.approx([0, -0.4, 0])
    assert t.key('+', 1.3) and t.key('u', 1.3)
    assert t.command(1.4) == pytest.approx([0, 0, 0.5])
    assert not t.key('x', 1.5)
    assert t.key(' ', 1.5) and t.command(1.6) == pytest.approx([0, 0, 0])
