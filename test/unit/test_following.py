"""The PID, the paper's point-to-point law and the live follower (no ROS master)."""
import numpy as np
import pytest

from vision_tracking.config import ConfigError
from vision_tracking.following import (PID, LiveFollower, PointToPoint, pick_frames,
                                       world_to_body)


def test_pid_gains():
    p = PID(0.5, 0.002, 0.0005, limit=10.0)
    assert p.update(1.0, 0.05) == pytest.approx(0.5 + 0.002 * 0.05)      # no D on step 1
    # second step: e 0.8 -> P 0.4, I 0.002 * (0.05 + 0.04), D 0.0005 * (-0.2 / 0.05)
    assert p.update(0.8, 0.05) == pytest.approx(0.4 + 0.002 * 0.09 - 0.0005 * 4.0)


def test_pid_saturation_and_anti_windup():
    p = PID(1.0, 1.0, 0.0, limit=0.5)
    for _ in range(200):                       # a large error held for 10 s
        u = p.update(5.0, 0.05)
        assert u == pytest.approx(0.5)
    assert p.integral < 1e-9 + 0.05 * 5.0      # frozen while saturated: one step at most
    # the error flips: the output follows at once, no wound-up integral to unwind
    assert p.update(-0.2, 0.05) < 0
    q = PID(0.0, 2.0, 0.0, limit=1.0)          # pure I: clamped at limit / ki
    for _ in range(1000):
        q.update(0.1, 0.05)
    assert abs(q.integral) <= 0.5 + 1e-9


def test_point_to_point_tolerant_radius_switch():
    wp = [[1.0, 0.0], [1.0, 1.0]]
    reached = []
    f = PointToPoint(wp, kp=0.5, ki=0.0, kd=0.0, tolerant_radius=0.1,
                     on_reached=lambda i, n: reached.append((i, n)))
    pos, dt = np.zeros(2), 0.05
    v = f.update(pos, dt)
    assert v == pytest.approx([0.5, 0.0])
    # integrate a perfect velocity-following vehicle
    for _ in range(2000):
        pos = pos + f.update(pos, dt) * dt
        if f.done:
            break
    assert f.done and reached == [(1, 2), (2, 2)]
    assert np.linalg.norm(pos - wp[-1]) < 0.1
    # inside the radius of the first point at once: it moves on immediately
    g = PointToPoint(wp, tolerant_radius=0.1)
    g.update([0.95, 0.0], dt)
    assert g.index == 1


def test_point_to_point_saturates():
    f = PointToPoint([[100.0, 100.0]], kp=0.5, max_speed=1.0)
    assert np.linalg.norm(f.update([0, 0], 0.05)) == pytest.approx(1.0)


def test_live_follower_keeps_up_with_a_moving_target():
    f = LiveFollower(kp=1.2, kd=0.0, timeout=0.5)
    pos, dt = np.array([0.0, 0.0]), 0.05
    errs = []
    for k in range(400):
        t = k * dt
        target = np.array([0.5 * t, 0.0])
        if k % 1 == 0:
            f.target(t, target)
        pos = pos + f.update(pos, t, dt) * dt
        if t > 5:
            errs.append(np.linalg.norm(pos - target))
    assert max(errs) < 0.03                       # the feed-forward removes the lag
    assert f.update(pos, 400 * dt + 1.0, dt) is None and f.lost(400 * dt + 1.0)


def test_pick_frames_and_frames():
    pts = np.arange(100).reshape(50, 2)
    sel = pick_frames(pts, 23)
    assert len(sel) == 23 and (sel[0] == pts[0]).all() and (sel[-1] == pts[-1]).all()
    assert world_to_body(1.0, 0.0, np.pi / 2) == pytest.approx((0.0, -1.0))


def test_bad_gains_named():
    with pytest.raises(ConfigError) as e:
        PID(-1, 0, 0, 1)
    assert '~kp' in str(e.value)
    with pytest.raises(ConfigError):
        PointToPoint([[0, 0]], tolerant_radius=0)
