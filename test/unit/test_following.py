"""The PID, the paper's point-to-point law and the live follower (no ROS master)."""
import numpy as np
import pytest

from vision_tracking.config import ConfigError
from vision_tracking.following import (PID, LiveFollower, PointToPoint, TargetFilter,
                                       pick_frames, world_to_body)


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


def test_target_filter_finds_the_velocity_and_restarts_on_a_jump():
    rng = np.random.default_rng(3)
    f = TargetFilter(noise=0.008, accel_psd=0.1, gate=0.5)
    vs = []
    for k in range(80):                            # 4 s at 20 Hz, 0.5 m/s along x
        t = 0.05 * k
        f.update(t, [0.5 * t + rng.normal(0, 0.008), 1.0 + rng.normal(0, 0.008)])
        if t >= 2.0:
            vs.append(f.velocity)
    assert np.mean(vs, axis=0) == pytest.approx([0.5, 0.0], abs=0.03)
    assert np.std(vs, axis=0).max() < 0.12         # m/s: the price of 8 mm estimates
    xy, v = f.predict(4.0)
    assert xy == pytest.approx([2.0, 1.0], abs=0.03)   # predicted on to 4.0 s
    f.update(4.0, [5.0, 5.0])                      # 3 m off: a wrong blob or a new sighting
    xy, v = f.predict(4.0)
    assert xy == pytest.approx([5.0, 5.0]) and v == pytest.approx([0.0, 0.0])


def _fly(follower, target_at, seconds, lag=1.0 / 3.0, dt=0.05, pos=(0.0, 0.0)):
    """A vehicle with a first-order velocity loop (time constant ``lag`` s) under
    ``follower``; returns the positions (N, 2), the commands (N, 2) and the reference
    velocities (N, 2), every ``dt``."""
    pos, vel = np.array(pos, dtype=float), np.zeros(2)
    out, cmds, refs = [], [], []
    for k in range(int(seconds / dt)):
        t = k * dt
        follower.target(t, target_at(t))
        follower.pose(t, pos)
        u = follower.update(pos, t, dt)
        cmds.append(u)
        refs.append(follower.v_ref.copy())
        for _ in range(10):                        # integrate the vehicle finer than dt
            vel += (u - vel) * (dt / 10) / lag
            pos = pos + vel * dt / 10
        out.append(pos.copy())
    return np.array(out), np.array(cmds), np.array(refs)


def test_approach_brakes_in_time_and_the_reference_obeys_max_accel():
    """From 1.1 m off a still target: no overshoot with approach_accel (and the lag fed
    forward), and v_ref changes by at most max_accel dt per command."""
    target = np.array([1.1, 0.0])
    f = LiveFollower(kp=3.0, kd=0.0, max_speed=1.5, approach_accel=0.6, max_accel=1.5,
                     lag=1.0 / 3.0)
    path, _, refs = _fly(f, lambda t: target, 6.0)
    assert path[-1] == pytest.approx(target, abs=0.01)
    assert path[:, 0].max() < 1.1 + 0.01                    # no overshoot to speak of
    assert np.linalg.norm(np.diff(refs, axis=0), axis=1).max() <= 1.5 * 0.05 + 1e-9
    g = LiveFollower(kp=3.0, kd=0.0, max_speed=1.5)        # no braking limit: overshoots
    path, _, _ = _fly(g, lambda t: target, 6.0)
    assert path[:, 0].max() > 1.1 + 0.05


def test_the_vehicle_lag_feed_forward_cuts_the_tracking_error_at_a_turn():
    """A target at 0.5 m/s that turns by 90 degrees: the follower that knows the vehicle's
    lag stays closer (RMS over the run) than the one that does not."""
    def target(t):
        return np.array([0.5 * t, 0.0]) if t < 4 else np.array([2.0, 0.5 * (t - 4)])

    errs = []
    for lag in (0.0, 1.0 / 3.0):
        f = LiveFollower(kp=3.0, kd=0.0, max_speed=1.5, feedforward=1.0, target_noise=0.005,
                         target_accel_psd=0.1, max_accel=1.5, lag=lag)
        path, _, _ = _fly(f, target, 8.0)
        ts = np.arange(len(path)) * 0.05 + 0.05
        e = np.linalg.norm(path - np.array([target(t) for t in ts]), axis=1)[20:]
        errs.append(float(np.sqrt(np.mean(e ** 2))))
    assert errs[1] < 0.7 * errs[0], errs


def test_the_inner_velocity_loop_uses_the_measured_velocity():
    f = LiveFollower(kp=1.0, kd=0.0, feedforward=0.0, velocity_gain=1.0, pose_filter=1.0)
    f.target(0.0, [1.0, 0.0])
    f.pose(0.0, [0.0, 0.0])
    f.pose(0.1, [0.02, 0.0])                       # moving at 0.2 m/s
    u = f.update([0.0, 0.0], 0.1, 0.05)
    assert u == pytest.approx([1.0 + 1.0 * (1.0 - 0.2), 0.0])   # v_ref + kv (v_ref - v)


@pytest.mark.parametrize('kw, name', [
    ({'target_noise': 0}, '~target_noise'), ({'target_accel_psd': -1}, '~target_accel_psd'),
    ({'pose_filter': 1.5}, '~pose_filter'), ({'lag': -0.1}, '~vehicle_lag'),
    ({'approach_accel': -1}, '~approach_accel'), ({'velocity_gain': -1}, '~velocity_gain'),
])
def test_bad_live_params_named(kw, name):
    with pytest.raises(ConfigError) as e:
        LiveFollower(**kw)
    assert name in str(e.value)


def test_the_command_never_exceeds_twice_the_speed_limit():
    """Without a rate limit a step of the reference would make the lag term huge."""
    f = LiveFollower(kp=3.0, kd=0.0, max_speed=1.0, lag=0.33)
    f.target(0.0, [0.0, 0.0])
    assert np.linalg.norm(f.update([0.0, 0.0], 0.0, 0.05)) == pytest.approx(0.0)
    f.target(0.05, [5.0, 0.0])                     # the estimate jumps 5 m
    u = f.update([0.0, 0.0], 0.05, 0.05)
    assert np.linalg.norm(u) == pytest.approx(2.0)
