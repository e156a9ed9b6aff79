"""The PID, the paper's point-to-point law, the live controller and the tracker's state
machine (no ROS master)."""
import math
import os

import numpy as np
import pytest

from vision_tracking.config import ConfigError
from vision_tracking.control.live import LiveController
from vision_tracking.control.pid import PID
from vision_tracking.control.tracker import make_controller, world_to_body
from vision_tracking.control.waypoints import PointToPoint, pick_frames
from vision_tracking.estimation import target_filter
from vision_tracking.estimation.target_filter import TargetFilter
from vision_tracking.control.states import FollowerState as S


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
    v = f.step(0.0, pos)
    assert v == pytest.approx([0.5, 0.0])
    # integrate a perfect velocity-following vehicle
    for k in range(1, 2000):
        pos = pos + f.step(k * dt, pos) * dt
        if f.done:
            break
    assert f.done and reached == [(1, 2), (2, 2)]
    assert np.linalg.norm(pos - wp[-1]) < 0.1
    # inside the radius of the first point at once: it moves on immediately
    g = PointToPoint(wp, tolerant_radius=0.1)
    g.step(0.0, [0.95, 0.0])
    assert g.index == 1


def test_point_to_point_saturates():
    f = PointToPoint([[100.0, 100.0]], kp=0.5, max_speed=1.0)
    assert np.linalg.norm(f.step(0.0, [0, 0])) == pytest.approx(1.0)


def test_live_follower_keeps_up_with_a_moving_target():
    f = LiveController(kp=1.2, kd=0.0, timeout=0.5, max_accel=0.0)
    pos, dt = np.array([0.0, 0.0]), 0.05
    errs = []
    for k in range(400):
        t = k * dt
        target = np.array([0.5 * t, 0.0])
        if k % 1 == 0:
            f.target(t, target)
        pos = pos + f.step(t, pos) * dt
        if t > 5:
            errs.append(np.linalg.norm(pos - target))
    assert max(errs) < 0.03                       # the feed-forward removes the lag
    assert f.step(400 * dt + 1.0, pos) is None and f.lost(400 * dt + 1.0)


def test_pick_frames_and_frames():
    pts = np.arange(100).reshape(50, 2)
    sel = pick_frames(pts, 23)
    assert len(sel) == 23 and (sel[0] == pts[0]).all() and (sel[-1] == pts[-1]).all()
    assert world_to_body(1.0, 0.0, np.pi / 2) == pytest.approx((0.0, -1.0))


def test_bad_gains_named():
    with pytest.raises(ConfigError) as e:
        PointToPoint([[0, 0]], kp=-1)
    assert '~kp' in str(e.value)
    with pytest.raises(ConfigError):
        PointToPoint([[0, 0]], tolerant_radius=0)
    # composed into the tracker's schema, a bad live gain is named as the node knows it
    with pytest.raises(ConfigError) as e:
        make_controller(live={'kp': -1})
    assert '~live/kp' in str(e.value) and "'~kp'" not in str(e.value)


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


def _fly(follower, target_at, seconds, lag=1.0 / 3.0, dt=0.05, pos=(0.0, 0.0), push=None):
    """A vehicle with a first-order velocity loop (time constant ``lag`` s) under
    ``follower``; returns the positions (N, 2), the commands (N, 2) and the reference
    velocities (N, 2), every ``dt``. ``target_at(t)`` None: no estimate then; a target
    lost: a zero command (the tracker's hold brakes). ``push(t)``: an acceleration (2,)
    m/s^2 on the vehicle that its velocity loop does not know (a wind's drag)."""
    pos, vel = np.array(pos, dtype=float), np.zeros(2)
    out, cmds, refs = [], [], []
    for k in range(int(seconds / dt)):
        t = k * dt
        xy = target_at(t)
        if xy is not None:
            follower.target(t, xy)
        follower.pose(t, pos)
        u = follower.step(t, pos)
        u = np.zeros(2) if u is None else u
        cmds.append(u)
        refs.append(follower.v_ref.copy() if follower.v_ref is not None else np.zeros(2))
        pos = _vehicle(pos, vel, u, lag, dt, 0.0 if push is None else push(t))
        out.append(pos.copy())
    return np.array(out), np.array(cmds), np.array(refs)


def _vehicle(pos, vel, u, lag, dt, push=0.0):
    """A first-order velocity loop (time constant ``lag`` s) under command ``u`` for ``dt``
    s, pushed by an acceleration ``push`` (m/s^2), integrated finer than dt: the new
    position; ``vel`` is updated in place."""
    for _ in range(10):
        vel += ((u - vel) / lag + push) * (dt / 10)
        pos = pos + vel * dt / 10
    return pos


def test_approach_brakes_in_time_and_the_reference_obeys_max_accel():
    """From 1.1 m off a still target: no overshoot with approach_accel (and the lag fed
    forward), and v_ref changes by at most max_accel dt per command."""
    target = np.array([1.1, 0.0])
    f = LiveController(kp=3.0, kd=0.0, max_speed=1.5, approach_accel=0.6, max_accel=1.5,
                       vehicle_lag=1.0 / 3.0)
    path, _, refs = _fly(f, lambda t: target, 6.0)
    assert path[-1] == pytest.approx(target, abs=0.01)
    assert path[:, 0].max() < 1.1 + 0.01                    # no overshoot to speak of
    assert np.linalg.norm(np.diff(refs, axis=0), axis=1).max() <= 1.5 * 0.05 + 1e-9
    g = LiveController(kp=3.0, kd=0.0, max_speed=1.5, max_accel=0.0)   # no braking: overshoots
    path, _, _ = _fly(g, lambda t: target, 6.0)
    assert path[:, 0].max() > 1.1 + 0.05


def test_without_estimates_the_tracker_coasts_then_brakes_near_where_it_was():
    """A target at 0.5 m/s whose estimates stop at 6 s (the detector died): with ``coast``
    the tracker stops within 0.25 m of where it was then; extrapolating the target until the
    timeout (coast 0) carries it farther."""
    def target(t):
        return np.array([0.5 * t, 0.0]) if t < 6.0 else None

    far = {}
    for coast in (0.2, 0.0):
        f = LiveController(kp=3.0, kd=0.2, max_accel=2.5, vehicle_lag=1.0 / 3.0,
                           approach_accel=0.6, timeout=0.5, coast=coast)
        path, _, _ = _fly(f, target, 9.0)
        t = np.arange(len(path)) * 0.05 + 0.05
        p0 = path[np.argmin(np.abs(t - 6.0))]
        far[coast] = np.linalg.norm(path[t >= 6.0] - p0, axis=1).max()
        assert np.linalg.norm(path[-1] - path[-5]) < 0.01             # it stopped
    assert far[0.2] < 0.25 and far[0.0] > far[0.2] + 0.05, far


def test_the_vehicle_lag_feed_forward_cuts_the_tracking_error_at_a_turn():
    """A target at 0.5 m/s that turns by 90 degrees: the follower that knows the vehicle's
    lag stays closer (RMS over the run) than the one that does not."""
    def target(t):
        return np.array([0.5 * t, 0.0]) if t < 4 else np.array([2.0, 0.5 * (t - 4)])

    errs = []
    for lag in (0.0, 1.0 / 3.0):
        f = LiveController(kp=3.0, kd=0.0, max_speed=1.5, feedforward=1.0,
                           target={'noise': 0.005, 'accel_psd': 0.1}, max_accel=1.5,
                           vehicle_lag=lag)
        path, _, _ = _fly(f, target, 8.0)
        ts = np.arange(len(path)) * 0.05 + 0.05
        e = np.linalg.norm(path - np.array([target(t) for t in ts]), axis=1)[20:]
        errs.append(float(np.sqrt(np.mean(e ** 2))))
    assert errs[1] < 0.7 * errs[0], errs


def test_the_inner_velocity_loop_uses_the_measured_velocity():
    f = LiveController(kp=1.0, kd=0.0, feedforward=0.0, velocity_gain=1.0, pose_filter=1.0,
                       pose_alpha=1.0, max_accel=0.0)
    f.target(0.0, [1.0, 0.0])
    f.pose(0.0, [0.0, 0.0])
    f.pose(0.1, [0.02, 0.0])                       # moving at 0.2 m/s
    u = f.step(0.1, [0.0, 0.0])
    assert u == pytest.approx([1.0 + 1.0 * (1.0 - 0.2), 0.0])   # v_ref + kv (v_ref - v)


def _windy_rms(push, seconds=12.0, **gains):
    """RMS distance (m) over the last half of a run behind a target at 0.5 m/s along x,
    the vehicle pushed by ``push(t)`` (m/s^2), the live loop of config/live.yaml with
    ``gains``; and the mean error (2,) m there."""
    f = LiveController(kp=3.0, kd=0.2, max_accel=2.5, vehicle_lag=1.0 / 3.0,
                       approach_accel=0.6, **gains)
    path, _, _ = _fly(f, lambda t: np.array([0.5 * t, 0.0]), seconds, push=push)
    ts = np.arange(len(path)) * 0.05 + 0.05
    e = (path - np.c_[0.5 * ts, np.zeros_like(ts)])[len(ts) // 2:]
    return float(np.sqrt(np.mean(np.sum(e ** 2, axis=1)))), e.mean(axis=0)


def test_wind_rejection_leaves_no_steady_offset_in_a_steady_wind():
    """A steady push across the path (0.73 m/s^2: the drag of a 3 m/s wind on the
    testbed's tracker) that the vehicle's velocity loop does not take out: without wind
    rejection the tracker sits ~8 cm downwind (push x lag / kp); with the wind observer
    the push is found and taken out of the command: no offset."""
    def push(t):
        return np.array([0.0, 0.73])
    rms_off, mean_off = _windy_rms(push)
    rms_on, mean_on = _windy_rms(push, wind_observer=3.0)
    assert mean_off[1] > 0.06, mean_off
    assert abs(mean_on[1]) < 0.005 and rms_on < 0.01, (rms_on, mean_on)


def test_wind_rejection_halves_the_error_in_gusts():
    """Gusts (a push of 0.5-1.0 m/s^2 varying over 1-3 s, both axes): the wind observer
    at least halves the RMS error."""
    def push(t):
        return np.array([0.6 * math.sin(2.1 * t) + 0.4 * math.sin(0.7 * t + 1.0),
                         0.73 + 0.5 * math.sin(1.3 * t + 0.4)])
    rms_off, _ = _windy_rms(push)
    rms_on, _ = _windy_rms(push, wind_observer=3.0)
    assert rms_on < 0.5 * rms_off, (rms_on, rms_off)


@pytest.mark.parametrize('kw, name', [
    ({'target': {'noise': 0}}, '~target/noise'),
    ({'target': {'accel_psd': -1}}, '~target/accel_psd'),
    ({'pose_filter': 1.5}, '~pose_filter'), ({'vehicle_lag': -0.1}, '~vehicle_lag'),
    ({'approach_accel': -1}, '~approach_accel'), ({'velocity_gain': -1}, '~velocity_gain'),
    ({'wind_observer': -1}, '~wind_observer'),
    ({'pose_alpha': 0.0}, '~pose_alpha'), ({'pose_alpha': 1.5}, '~pose_alpha'),
])
def test_bad_live_params_named(kw, name):
    with pytest.raises(ConfigError) as e:
        LiveController(**kw)
    assert name in str(e.value)


def test_the_command_never_exceeds_twice_the_speed_limit():
    """Without a rate limit a step of the reference would make the lag term huge."""
    f = LiveController(kp=3.0, kd=0.0, max_speed=1.0, vehicle_lag=0.33, max_accel=0.0)
    f.target(0.0, [0.0, 0.0])
    assert np.linalg.norm(f.step(0.0, [0.0, 0.0])) == pytest.approx(0.0)
    f.target(0.05, [5.0, 0.0])                     # the estimate jumps 5 m
    u = f.step(0.05, [0.0, 0.0])
    assert np.linalg.norm(u) == pytest.approx(2.0)


# -- the tracker's state machine (what trajectory_follower runs) -----------------------
class Log(object):
    """Collects a TrackerController's callbacks."""

    def __init__(self):
        self.states, self.frames, self.reached = [], None, []

    def kw(self):
        return dict(on_state=lambda s, why: self.states.append(s),
                    on_waypoints=lambda f, z: setattr(self, 'frames', f),
                    on_reached=lambda i, n: self.reached.append(i))


def _body_to_world(cmd, yaw):
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([c * cmd.vx - s * cmd.vy, s * cmd.vx + c * cmd.vy])


def _paper_run(points, start=(1.0, 2.0), yaw=0.3):
    """A paper-mode controller fed a capture of ``points`` (the target's desired points)
    inside the driver's running..done window, then flown by a perfect vehicle: the
    controller, its log and the flown path."""
    log = Log()
    c = make_controller(mode='paper', n_frames=5, **log.kw())
    pos = np.array(start, dtype=float)
    c.pose(0.0, (pos[0], pos[1], 2.5), yaw)
    assert c.step(0.0) is not None and c.state == S.CAPTURING
    c.desired_point(0.5, (9.0, 9.0), 0.5)           # before the window: left out
    c.target_state('running', 1.0)
    for k, p in enumerate(points):
        c.desired_point(1.0 + 0.1 * k, p, 1.0 + 0.1 * k)
    c.target_state('done', 1.0 + 0.1 * len(points))
    flown, t = [pos.copy()], 1.0 + 0.1 * len(points)
    for k in range(4000):
        t += 0.05
        cmd = c.step(t)
        pos = pos + _body_to_world(cmd, yaw) * 0.05
        c.pose(t, (pos[0], pos[1], 2.5), yaw)
        flown.append(pos.copy())
        if c.state == S.DONE:
            break
    return c, log, np.array(flown)


def test_paper_mode_captures_rebases_and_follows_every_waypoint():
    pts = [(0.0, 0.0), (0.5, 0.0), (1.0, 0.0), (1.0, 0.5), (1.0, 1.0)]
    c, log, flown = _paper_run(pts)
    assert log.states == [S.CAPTURING, S.FOLLOWING, S.DONE]
    # the frames are the capture (the point before the window left out), re-based on the
    # tracker's start (1, 2): displacements from the first frame
    assert log.frames == pytest.approx(np.array(pts) + [1.0, 2.0])
    assert log.reached == [1, 2, 3, 4]
    for w in log.frames[1:]:                        # the vehicle passed every waypoint
        assert np.linalg.norm(flown - w, axis=1).min() < 0.1


def test_paper_mode_waits_while_the_capture_window_is_open():
    log = Log()
    c = make_controller(mode='paper', **log.kw())
    c.pose(0.0, (0.0, 0.0, 2.5), 0.0)
    c.target_state('running', 1.0)
    for k in range(50):
        c.desired_point(1.0 + 0.1 * k, (0.1 * k, 0.0), 1.0 + 0.1 * k)
        cmd = c.step(1.0 + 0.1 * k)
        assert abs(cmd.vx) < 1e-9 and abs(cmd.vy) < 1e-9        # holds its position
    assert c.state == S.CAPTURING and log.frames is None


def test_brakes_when_localization_is_lost_and_resumes():
    pts = [(0.0, 0.0), (2.0, 0.0), (4.0, 0.0)]
    log = Log()
    c = make_controller(mode='paper', n_frames=3, **log.kw())
    c.pose(0.0, (0.0, 0.0, 2.5), 0.0)
    c.target_state('running', 0.0)
    for k, p in enumerate(pts):
        c.desired_point(0.1 * k, p, 0.1 * k)
    c.target_state('done', 0.3)
    for k in range(20):                             # following: moving toward (2, 0)
        c.pose(0.3 + 0.05 * k, (0.0, 0.0, 2.5), 0.0)
        cmd = c.step(0.3 + 0.05 * k)
    assert c.state == S.FOLLOWING and cmd.vx > 0.1
    c.localization(False)
    c.pose(1.35, (0.0, 0.0, 2.5), 0.0)
    cmd = c.step(1.35)
    assert c.state == S.HOLDING and cmd == (0.0, 0.0, 0.0, 0.0)
    c.localization(True)
    c.pose(1.4, (0.0, 0.0, 2.5), 0.0)
    cmd = c.step(1.4)
    assert c.state == S.FOLLOWING and cmd.vx > 0.0
    # the command after a brake ramps up again at max_accel
    assert cmd.vx <= c.p.max_accel * 0.05 + 1e-9
    assert log.states == [S.CAPTURING, S.FOLLOWING, S.HOLDING, S.FOLLOWING]


def test_live_mode_holds_without_a_target_follows_and_holds_when_it_is_lost():
    log = Log()
    c = make_controller(mode='live', live={'timeout': 0.5}, **log.kw())
    pos = np.zeros(2)
    c.pose(0.0, (0.0, 0.0, 2.5), 0.0)
    cmd = c.step(0.0)
    assert c.state == S.HOLDING and abs(cmd.vx) < 1e-9        # no target yet
    for k in range(1, 40):                          # a target 1 m ahead, still
        t = 0.05 * k
        c.target(t, (1.0, 0.0))
        cmd = c.step(t)
        pos = pos + _body_to_world(cmd, 0.0) * 0.05
        c.pose(t, (pos[0], pos[1], 2.5), 0.0)
    assert c.state == S.LIVE and pos[0] > 0.5
    held = pos.copy()
    for k in range(40, 100):                        # no estimate for 3 s: lost, hold
        t = 0.05 * k
        cmd = c.step(t)
        pos = pos + _body_to_world(cmd, 0.0) * 0.05
        c.pose(t, (pos[0], pos[1], 2.5), 0.0)
    assert c.state == S.HOLDING
    assert np.linalg.norm(pos - held) < 0.3         # it brakes and stays near
    assert log.states == [S.LIVE, S.HOLDING, S.LIVE, S.HOLDING]


def test_live_mode_searches_higher_without_a_target_and_comes_back_down_with_it():
    """search_altitude: after search_after s without the target the tracker climbs (its
    camera sees more), and once the target is back it returns to its own altitude."""
    log = Log()
    c = make_controller(mode='live', live={'timeout': 0.5}, search_altitude=2.7, search_after=1.0,
                          kz=1.0, **log.kw())
    z = 1.6
    for k in range(0, 200):                         # 10 s, no target
        t = 0.05 * k
        c.pose(t, (0.0, 0.0, z), 0.0)
        cmd = c.step(t)
        z += cmd.vz * 0.05
        if t < 0.95:
            assert c.state == S.HOLDING and abs(cmd.vz) < 1e-9
    assert c.state == S.SEARCHING and abs(z - 2.7) < 0.05, z
    for k in range(200, 400):                       # the target, right below
        t = 0.05 * k
        c.pose(t, (0.0, 0.0, z), 0.0)
        c.target(t, (0.0, 0.0))
        cmd = c.step(t)
        z += cmd.vz * 0.05
    assert c.state == S.LIVE and abs(z - 1.6) < 0.05, z
    assert log.states == [S.LIVE, S.HOLDING, S.SEARCHING, S.LIVE]
    # lost while moving at 0.5 m/s: it brakes, and the search keeps the hold it began
    c = make_controller(mode='live', live={'timeout': 0.5}, search_altitude=2.7,
                        search_after=1.0)
    pos, v = np.zeros(2), np.array([0.5, 0.0])
    for k in range(0, 200):
        t = 0.05 * k
        c.pose(t, (pos[0], pos[1], 2.0), 0.0)
        if t < 2.0:
            c.target(t, pos + [0.0 + 0.5 * 0.05, 0.0])
        cmd = c.step(t)
        v = v + (_body_to_world(cmd, 0.0) - v) * 0.05 / 0.33    # hector's velocity lag
        pos = pos + v * 0.05
        if t > 5.5:
            assert np.linalg.norm(v) < 0.1, (t, v)
    assert c.state == S.SEARCHING
    # without search_altitude it holds where it is
    c = make_controller(mode='live', live={'timeout': 0.5})
    for k in range(0, 100):
        c.pose(0.05 * k, (0.0, 0.0, 1.6), 0.0)
        assert abs(c.step(0.05 * k).vz) < 1e-9 and c.state == S.HOLDING


def test_altitude_and_yaw_hold():
    c = make_controller(mode='live', kz=1.0, kyaw=2.0)
    c.pose(0.0, (0.0, 0.0, 2.5), 0.2)               # holds z 2.5 and yaw 0.2 from here
    c.pose(0.05, (0.0, 0.0, 2.3), 0.1)
    cmd = c.step(0.05)
    assert cmd.vz == pytest.approx(0.2) and cmd.wz == pytest.approx(2.0 * 0.1)
    c2 = make_controller(mode='live', altitude=2.8)
    c2.pose(0.0, (0.0, 0.0, 2.5), 3.1)
    c2.pose(0.05, (0.0, 0.0, 2.5), -3.1)            # yaw wraps: the short way round
    cmd = c2.step(0.05)
    assert cmd.vz == pytest.approx(0.3) and cmd.wz == pytest.approx(6.2 - 2 * np.pi, abs=1e-9)


# -- the watchdogs and the safety envelope -------------------------------------------
def _live_at(c, t, xy, z=2.5):
    c.pose(t, (xy[0], xy[1], z), 0.0)
    return c.step(t)


def test_a_stale_pose_brakes_and_tracking_resumes_when_it_is_fresh():
    """The scan matcher dies: no pose for longer than pose_timeout -> holding, zero
    command; poses back -> live again."""
    c = make_controller(mode='live', pose_timeout=0.5)
    for k in range(20):
        c.target(0.05 * k, (1.0, 0.0))
        cmd = _live_at(c, 0.05 * k, (0.0, 0.0))
    assert c.state == S.LIVE and cmd.vx > 0.2
    for k in range(20, 40):                         # poses stop at t = 0.95 s
        c.target(0.05 * k, (1.0, 0.0))
        cmd = c.step(0.05 * k)
    assert c.state == S.HOLDING and cmd == (0.0, 0.0, 0.0, 0.0)
    c.target(2.0, (1.0, 0.0))
    assert _live_at(c, 2.0, (0.0, 0.0)).vx > 0.0 and c.state == S.LIVE


def test_a_pose_from_before_the_clock_went_back_is_not_flown_on():
    """A bag looping (60 s -> 5 s) with the localization dead since: the last pose, of the
    old timeline, looked 55 s young (5 - 59.95 < pose_timeout) and the follower flew on it;
    it holds, and is live again on a pose of the new timeline."""
    c = make_controller(mode='live', pose_timeout=0.5)
    for k in range(20):
        t = 59.0 + 0.05 * k
        c.target(t, (1.0, 0.0))
        cmd = _live_at(c, t, (0.0, 0.0))
    assert c.state == S.LIVE and cmd.vx > 0.2
    for k in range(4):
        c.target(5.0 + 0.05 * k, (1.0, 0.0))
        cmd = c.step(5.0 + 0.05 * k)
    assert c.state == S.HOLDING and abs(cmd.vx) < 0.2
    c.target(5.3, (1.0, 0.0))
    assert _live_at(c, 5.3, (0.0, 0.0)).vx > 0.0 and c.state == S.LIVE


def test_a_latched_localization_ok_that_is_not_refreshed_brakes():
    c = make_controller(mode='paper', localization_timeout=0.5)
    c.pose(0.0, (0.0, 0.0, 2.5), 0.0)
    c.localization(True, 0.0)
    assert c.step(0.3) is not None and c.state == S.CAPTURING
    c.pose(0.9, (0.0, 0.0, 2.5), 0.0)
    assert c.step(0.9) == (0.0, 0.0, 0.0, 0.0)     # ok heard 0.9 s ago: not trusted


def test_the_geofence_stops_the_tracker_at_the_fence():
    """A target that leaves the fence is followed to the fence and no further."""
    c = make_controller(mode='live', geofence=(-1.0, -1.0, 1.0, 1.0), fence_accel=1.0)
    pos = np.array([0.0, 0.0])
    for k in range(200):                            # the target walks out at 0.5 m/s
        t = 0.05 * k
        c.target(t, (min(0.5 * t, 1.8), 0.0))       # 1.8 m: within the margin, believed
        cmd = _live_at(c, t, pos)
        pos = pos + _body_to_world(cmd, 0.0) * 0.05
        assert pos[0] <= 1.0 + 0.005                # the braking profile, 20 Hz steps
    assert pos[0] > 0.9                             # at the fence
    assert not c.target(10.0, (5.0, 0.0)) and c.rejected['target'] == 1   # far outside
    assert not c.target(10.0, (float('nan'), 0.0))


def test_the_altitude_band_and_vertical_limit():
    c = make_controller(mode='live', altitude=5.0, max_altitude=2.9, max_vz=0.3)
    c.pose(0.0, (0.0, 0.0, 2.0), 0.0)
    assert c.step(0.0).vz == pytest.approx(0.3)     # climbs at max_vz toward 2.9 only
    c.pose(0.1, (0.0, 0.0, 2.88), 0.0)
    assert 0.0 < c.step(0.1).vz <= np.sqrt(2 * 1.0 * 0.02) + 1e-9   # brakes before 2.9
    c.pose(0.2, (0.0, 0.0, 3.2), 0.0)
    assert c.step(0.2).vz < 0                       # above the band: back down
    with pytest.raises(ConfigError) as e:
        make_controller(min_altitude=3.0, max_altitude=2.0)
    assert '~max_altitude' in str(e.value)
    with pytest.raises(ConfigError):
        make_controller(geofence=(1.0, 0.0, -1.0, 2.0))


def test_stop_holds_start_resumes_and_restart_captures_again():
    log = Log()
    c = make_controller(mode='paper', n_frames=3, **log.kw())
    pos = np.zeros(2)
    c.pose(0.0, (0.0, 0.0, 2.5), 0.0)
    c.target_state('running', 0.0)
    for k, p in enumerate([(0.0, 0.0), (2.0, 0.0), (4.0, 0.0)]):
        c.desired_point(0.1 * k, p, 0.1 * k)
    c.target_state('done', 0.3)
    for k in range(20):
        t = 0.3 + 0.05 * k
        cmd = _live_at(c, t, pos)
        pos = pos + _body_to_world(cmd, 0.0) * 0.05
    assert c.state == S.FOLLOWING
    c.stop()
    held = pos.copy()
    for k in range(20, 80):                         # it brakes and comes back to a hold
        t = 0.3 + 0.05 * k
        cmd = _live_at(c, t, pos)
        pos = pos + _body_to_world(cmd, 0.0) * 0.05
    assert c.state == S.STOPPED and abs(cmd.vx) < 0.02 and np.linalg.norm(pos - held) < 0.1
    c.start()
    assert c.state == S.FOLLOWING and _live_at(c, 4.4, pos).vx > 0.0
    c.restart()
    assert c.state == S.CAPTURING and c.ptp is None and c.pose_ is not None
    assert log.states[-4:] == [S.FOLLOWING, S.STOPPED, S.FOLLOWING, S.CAPTURING]


def test_live_tuning_changes_the_gains_and_keeps_the_state():
    """LiveController.tune (dynamic_reconfigure's end): the PID takes the new kp at once;
    a param that may not change while running is refused."""
    from vision_tracking.control.live import LiveController
    c = LiveController(kp=3.0, kd=0.0, approach_accel=0.0, max_accel=0.0, vehicle_lag=0.0)
    c.target(0.0, [1.0, 0.0])
    c.step(0.0, [0.8, 0.0])
    v1 = c.step(0.05, [0.8, 0.0])
    c.tune({'kp': 1.0})
    v2 = c.step(0.10, [0.8, 0.0])
    assert v1[0] == pytest.approx(0.6, abs=1e-6) and v2[0] == pytest.approx(0.2, abs=1e-6)
    with pytest.raises(KeyError):
        c.tune({'timeout': 2.0})


def test_point_to_point_passes_every_waypoint_already_within_the_radius_at_once():
    """Frames closer together than the tolerant radius (a slow target's lap): all those
    the tracker is already within are passed in the same step, and it heads for the first
    one outside (one per step would stall on each for a control period)."""
    reached = []
    f = PointToPoint([[0.05, 0.0], [0.1, 0.0], [1.0, 0.0]], kp=0.5, ki=0.0, kd=0.0,
                     tolerant_radius=0.2, max_speed=1.0,
                     on_reached=lambda i, n: reached.append((i, n)))
    v = f.step(0.0, (0.0, 0.0))
    assert reached == [(1, 3), (2, 3)] and f.index == 2
    assert v == pytest.approx([0.5, 0.0])        # kp x the 1 m to the third
    assert f.step(0.05, (0.9, 0.0)) == pytest.approx([0.0, 0.0]) and f.done


def test_the_pose_alpha_beta_filter_smooths_jitter_without_lagging_a_steady_motion():
    """Poses at 40 Hz of a tracker flying 0.5 m/s along x with 2 mm of jitter (an external
    SLAM's): with pose_alpha 0.5 (the default) the position the loop uses is within 1 mm of the
    truth on average (no lag) and jitters at most 80 % as much as the poses (70 % measured);
    with pose_alpha 1 it is the pose itself."""
    rng = np.random.default_rng(0)
    smooth, raw = LiveController(), LiveController(pose_alpha=1.0)
    err_s, err_r = [], []
    for k in range(400):
        t = 0.025 * k
        truth = np.array([0.5 * t, 0.0])
        pose = truth + rng.normal(0.0, 0.002, 2)
        smooth.pose(t, pose)
        raw.pose(t, pose)
        if k > 40:
            tc = t + 0.01                              # the control step after the pose
            want = np.array([0.5 * tc, 0.0])
            err_s.append(smooth.position(tc, pose) - want)
            err_r.append(raw.position(tc, pose) - pose)
    err_s = np.array(err_s)
    assert np.all(np.abs(err_r) < 1e-12)               # alpha 1: the pose as it is
    assert np.linalg.norm(err_s.mean(axis=0)) < 0.001
    jitter = np.sqrt(np.mean(np.sum(err_s ** 2, 1)))
    assert jitter < 0.8 * 0.002 * math.sqrt(2), jitter
    # a time going back (a bag looped) starts it again at the pose
    smooth.pose(0.0, [5.0, 5.0])
    assert smooth.position(0.0, [5.0, 5.0]) == pytest.approx([5.0, 5.0])


def test_a_restarted_paper_follower_resumes_at_its_first_unreached_waypoint():
    pts = [(0.0, 0.0), (0.5, 0.0), (1.0, 0.0), (1.0, 0.5), (1.0, 1.0)]
    log = Log()
    c = make_controller(mode='paper', n_frames=5, **log.kw())
    assert c.progress() is None                     # no path yet
    c.pose(0.0, (1.0, 2.0, 2.5), 0.3)
    c.target_state('running', 0.0)
    for k, p in enumerate(pts):
        c.desired_point(0.1 * k, p, 0.1 * k)
    c.target_state('done', 0.5)
    pos, t = np.array([1.0, 2.0]), 0.5
    while log.reached[-1:] != [2]:                  # fly until two waypoints are reached
        t += 0.05
        pos = pos + _body_to_world(c.step(t), 0.3) * 0.05
        c.pose(t, (pos[0], pos[1], 2.5), 0.3)
    kept = c.progress()
    assert kept[:3] == [2.5, 0.3, 2] and len(kept) == 3 + 2 * 5
    # a new instance (a respawn): it takes the progress up where it was
    log2 = Log()
    d = make_controller(mode='paper', n_frames=5, **log2.kw())
    assert d.resume(kept) and d.state == S.FOLLOWING
    assert log2.frames == pytest.approx(np.array(pts) + [1.0, 2.0], abs=1e-4)
    assert log2.reached == [2] and d.ptp.index == 2
    d.pose(t, (pos[0], pos[1], 2.5), 0.3)
    for k in range(2000):
        t += 0.05
        pos = pos + _body_to_world(d.step(t), 0.3) * 0.05
        d.pose(t, (pos[0], pos[1], 2.5), 0.3)
        if d.state == S.DONE:
            break
    assert log2.reached == [2, 3, 4] and d.state == S.DONE
    # not a progress, or live mode: nothing changes
    for bad in ([], [2.5, 0.3], [2.5, 0.3, 9] + kept[3:], [2.5, float('nan'), 1] + kept[3:],
                [2.5, 0.3, 1, 1.0, 2.0], ['a', 0.3, 1] + kept[3:]):
        e = make_controller(mode='paper')
        assert not e.resume(bad) and e.state == S.CAPTURING
    assert not make_controller(mode='live').resume(kept)


def test_a_dead_pose_source_brakes_the_moving_tracker_within_a_short_distance():
    """The scan matcher dies while the tracker follows a target at 0.5 m/s (a vehicle with
    hector's 1/3 s velocity loop): after pose_timeout it brakes at live/max_accel with the
    lag fed forward, and stops within 0.15 m of where it was; a zero command (no lag
    known) lets the velocity loop coast it farther."""
    far = {}
    for lag in (1.0 / 3.0, 0.0):
        c = make_controller(mode='live', pose_timeout=0.15, live={
            'vehicle_lag': lag, 'max_accel': 2.5, 'kp': 3.0, 'kd': 0.2})
        pos, vel, dt = np.zeros(2), np.zeros(2), 0.05
        for k in range(200):
            t = dt * k
            c.target(t, (0.5 * t + 0.1, 0.0))
            if t < 6.0:                              # the poses stop at 6 s
                c.pose(t, (pos[0], pos[1], 2.5), 0.0)
            if abs(t - 6.0) < 1e-9:
                p0 = pos.copy()
            u = _body_to_world(c.step(t), 0.0)
            for _ in range(10):
                vel += (u - vel) * (dt / 10) * 3.0
                pos = pos + vel * dt / 10
            if t > 6.0:
                far[lag] = max(far.get(lag, 0.0), float(np.linalg.norm(pos - p0)))
        assert c.state == S.HOLDING and np.linalg.norm(vel) < 0.01
    assert far[1.0 / 3.0] < 0.15 and far[0.0] > far[1.0 / 3.0] + 0.03, far


def test_a_tick_fills_in_only_when_estimates_stop():
    from vision_tracking.control.tracker import tick_commands
    assert tick_commands(1.0, None, 0.05, 1.5)
    assert not tick_commands(1.0375, 1.0, 0.05, 1.5)    # 0.75 periods after an estimate
    assert not tick_commands(1.07, 1.0, 0.05, 1.5)
    assert tick_commands(1.08, 1.0, 0.05, 1.5)           # 1.6 periods: the estimates stopped
    assert not tick_commands(0.99, 1.0, 0.05, 1.5)       # the clock behind the estimate


def _live_lap(phase, fill_after, seed=0):
    """tracking RMSE (m) of tools/live_model.py's model of the live loop (physics,
    estimates at 20 Hz with 8 mm of noise 30 ms late, poses at 40 Hz), commanded as
    trajectory_follower does: on each estimate, and by its 20 Hz tick (``phase`` of 400 Hz
    steps into the estimates' period) where tick_commands says so."""
    import yaml
    root = os.path.join(os.path.dirname(__file__), '..', '..')
    from tools import live_model
    with open(os.path.join(root, 'config', 'live.yaml')) as f:
        fp = dict(yaml.safe_load(f)['trajectory_follower'], fill_after=fill_after)
    return live_model.run(fp, seed=seed, phase=phase)[0]


def test_live_tracking_does_not_depend_on_the_ticks_phase():
    """Estimates delivered at step 12 of each 20: a tick at step 10 comes 0.9 periods after
    the last estimate's command. It does not command (fill_after 1.5): the run tracks as
    with a tick just after the estimate; with 0.75 it commanded, 40 % worse or more."""
    good = _live_lap(14, 1.5)
    assert _live_lap(10, 1.5) <= 1.1 * good
    assert _live_lap(10, 0.75) > 1.3 * good


LIVE = dict(kp=3.0, kd=0.2, max_accel=2.5, vehicle_lag=1.0 / 3.0, approach_accel=0.6,
            target={'noise': 0.008, 'accel_psd': 0.1}, timeout=0.5, coast=0.1)


def _fly_delayed(follower, truth, seconds, delay, drop=0.0, seed=0, lag=1.0 / 3.0, dt=0.05):
    """_fly with a camera whose estimates come ``delay`` s after their capture (stamped
    at it), ``drop`` of them lost (seeded): the RMS xy error to ``truth(t)`` after 3 s."""
    rng = np.random.default_rng(seed)
    pos, vel = np.array(truth(0.0), dtype=float), np.zeros(2)
    errs = []
    for k in range(int(seconds / dt)):
        t = k * dt
        if t >= delay and rng.random() >= drop:
            follower.target(t - delay, truth(t - delay), now=t)
        follower.pose(t, pos)
        u = follower.step(t, pos)
        u = np.zeros(2) if u is None else u
        pos = _vehicle(pos, vel, u, lag, dt)
        if t > 3.0:
            errs.append(np.linalg.norm(pos - truth(t)))
    return float(np.sqrt(np.mean(np.square(errs))))


def test_delay_compensation_follows_a_target_seen_late():
    """A target on a circle (0.8 m, 0.6 m/s) seen 200 ms late with 10 % of the images lost
    (three seeds): compensated (coast from the estimate's arrival, the filter predicting it
    from its capture to now) it is tracked within 2.2x the error of a camera with no delay
    (measured 0.057 against 0.030 m: the constant-velocity prediction lags the turn);
    uncompensated, every estimate is already older than ``coast`` when it arrives, the
    tracker brakes and falls behind (measured 1.14 m). The constant-acceleration filter
    predicts the turn: 0.038 m (bound 0.8x the constant-velocity one's)."""
    w = 0.6 / 0.8

    def circle(t):
        return np.array([0.8 * math.cos(w * t), 0.8 * math.sin(w * t)])
    none = _fly_delayed(LiveController(**LIVE), circle, 20.0, 0.0)
    errs = {}
    for comp in (True, False):
        errs[comp] = [_fly_delayed(LiveController(compensate=comp, **LIVE), circle, 20.0,
                                   0.2, drop=0.1, seed=s) for s in (0, 1, 2)]
    assert max(errs[True]) <= 2.2 * none, (none, errs)
    assert min(errs[False]) > 0.3, errs
    accel = dict(LIVE, target={'noise': 0.008, 'accel_psd': 0.1, 'model': 'acceleration',
                               'jerk_psd': 20.0})
    ca = [_fly_delayed(LiveController(accel), circle, 20.0, 0.2, drop=0.1, seed=s)
          for s in (0, 1, 2)]
    assert max(ca) < 0.8 * min(errs[True]), (ca, errs[True])
    # with no delay, the arrival is the stamp: the same as before
    assert _fly_delayed(LiveController(compensate=False, **LIVE), circle, 20.0, 0.0) == \
        pytest.approx(none, rel=1e-9)


def test_a_decaying_acceleration_predicts_over_a_delay_with_less_error():
    """The circle of the test above (0.6 m/s), 10 % of the estimates lost and 8 mm of noise
    on each, live.yaml's filter (constant acceleration, jerk_psd 5), three seeds: carried
    whole over the horizon, the acceleration estimate's noise is the larger part of a
    prediction's error; decayed over it (``accel_decay`` 0.1 s) the prediction 0.2 s ahead
    is nearer the truth (bound 0.95x the held acceleration's, every seed; measured
    0.86-0.88x), and 0.4 s ahead more so (bound 0.85x; measured 0.73-0.75x). The decay
    itself: h s ahead, x + v h + a tau (h - tau (1 - exp(-h / tau))), between the
    constant velocity and the constant acceleration."""
    w = 0.6 / 0.8

    def circle(t):
        return np.array([0.8 * math.cos(w * t), 0.8 * math.sin(w * t)])

    def error(decay, seed, h):
        rng = np.random.default_rng(seed)
        f = TargetFilter(model='acceleration', jerk_psd=5.0, noise=0.008, accel_decay=decay)
        errs = []
        for k in range(400):
            t = 0.05 * k
            if rng.random() >= 0.1:
                f.update(t, circle(t) + rng.normal(0.0, 0.008, 2))
            if t > 3.0:
                errs.append(np.linalg.norm(f.predict(t + h)[0] - circle(t + h)))
        return float(np.sqrt(np.mean(np.square(errs))))
    for h, bound in ((0.2, 0.95), (0.4, 0.85)):
        ratios = [error(0.1, s, h) / error(0.0, s, h) for s in (0, 1, 2)]
        assert max(ratios) < bound, (h, ratios)
    x = np.array([0.0, 0.0, 1.0, 0.0, 2.0, 0.0])
    tau, h = 0.2, 0.4
    xy, v = target_filter.decayed(x, h, tau)
    assert xy[0] == pytest.approx(h + 2.0 * tau * (h - tau * (1 - math.exp(-h / tau))))
    assert h < xy[0] < h + 0.5 * 2.0 * h * h and 1.0 < v[0] < 1.0 + 2.0 * h
    assert target_filter.decayed(x, h, 1e4)[0][0] == pytest.approx(h + h * h, rel=1e-3)


def test_the_timeout_counts_from_the_arrival_with_compensation():
    f = LiveController(timeout=0.5, coast=0.1)
    f.target(10.0, [0.0, 0.0], now=10.4)            # 0.4 s late
    assert not f.lost(10.8) and f.age(10.8) == pytest.approx(0.4)
    g = LiveController(timeout=0.5, coast=0.1, compensate=False)
    g.target(10.0, [0.0, 0.0], now=10.4)
    assert g.lost(10.8)


def test_the_constant_acceleration_filter_finds_a_steady_acceleration():
    """A target accelerating at 0.5 m/s^2 along x from rest, estimates at 15 Hz with 8 mm
    noise, eight seeds: at 4 s the acceleration model's velocity (jerk_psd 0.1) is within
    0.06 m/s of the truth, 2 m/s (measured at most 0.045), and its median error smaller
    than the velocity model's, which lags the acceleration (measured median -0.037, at
    most 0.084); its prediction 1 s ahead is within 0.12 m of the truth over the seeds'
    median (measured 0.058; a transition with a dt² for dt²/2 is 0.3 m off)."""
    errs = {'velocity': [], 'acceleration': []}
    ahead = []
    for seed in range(8):
        for model in errs:
            rng = np.random.default_rng(seed)
            f = TargetFilter(noise=0.008, model=model, accel_psd=0.1, jerk_psd=0.1)
            for k in range(61):
                t = k / 15.0
                f.update(t, [0.25 * t * t + rng.normal(0, 0.008), rng.normal(0, 0.008)])
            errs[model].append(f.velocity[0] - 2.0)
        ahead.append(f.predict(5.0)[0][0] - 0.25 * 5.0 ** 2)   # 1 s ahead: x + v + a/2
    assert max(abs(e) for e in errs['acceleration']) < 0.06, errs
    # predicted 1 s ahead (the acceleration's half-square term): median 0.06 m off
    assert abs(float(np.median(ahead))) < 0.12, ahead
    assert np.median(errs['velocity']) < -0.025, errs           # it lags
    assert abs(np.median(errs['acceleration'])) < abs(np.median(errs['velocity'])), errs


def _fly_hidden(follower, truth, seconds, hidden, images=True, lag=1.0 / 3.0, dt=0.05):
    """_fly with the target hidden in ``hidden`` (t0, t1) s: no estimate then, and images
    without it (``images``) or none at all (a dead camera). The tracker's xy (N, 2) and the
    truth's, every dt."""
    pos, vel = np.array(truth(0.0), dtype=float), np.zeros(2)
    out, tru = [], []
    for k in range(int(seconds / dt)):
        t = k * dt
        if not hidden[0] <= t < hidden[1]:
            follower.target(t, truth(t), now=t)
        elif images:
            follower.no_target(t)
        follower.pose(t, pos)
        u = follower.step(t, pos)
        u = np.zeros(2) if u is None else u
        pos = _vehicle(pos, vel, u, lag, dt)
        out.append(pos.copy())
        tru.append(truth(t))
    return np.array(out), np.array(tru)


def test_a_hidden_target_is_followed_on_its_prediction_a_dead_camera_is_not():
    """A target along +x at 0.6 m/s hidden for 2 s (5-7 s): with occlusion_coast 2.5 and
    images still coming, the tracker follows its prediction, within 0.1 m of it when it
    comes out (measured 0.030 m, its usual lag); without (0), it brakes and is 1.09 m
    behind; a dead camera (no images) with occlusion_coast on stops as before, within
    0.25 m of where the estimates stopped (measured 0.055)."""
    def line(t):
        return np.array([0.6 * t, 0.0])
    out = {}
    for oc in (2.5, 0.0):
        f = LiveController(occlusion_coast=oc, **LIVE)
        path, truth = _fly_hidden(f, line, 8.0, (5.0, 7.0))
        out[oc] = float(np.linalg.norm(path[139] - truth[139]))    # t = 6.95 s
    assert out[2.5] < 0.1 and out[0.0] > 0.8, out
    f = LiveController(occlusion_coast=2.5, **LIVE)
    path, _ = _fly_hidden(f, line, 8.0, (5.0, 9.0), images=False)
    assert np.linalg.norm(path[-1] - path[100]) < 0.25          # from t = 5 s
    # a hidden target that never comes back is lost after occlusion_coast
    g = LiveController(occlusion_coast=2.5, **LIVE)
    _fly_hidden(g, line, 9.0, (5.0, 9.0))
    assert g.lost(8.0) and not g.occluded(9.0 + LIVE['timeout'] + 0.1)


def _circle(t, r=0.8, speed=0.6):
    """A target on a circle of ``r`` m at ``speed`` m/s (xy, m)."""
    w = speed / r
    return np.array([r * math.cos(w * t), r * math.sin(w * t)])


@pytest.mark.parametrize('turn_after', [0.3, 0.0])
def test_a_coasted_target_keeps_turning_as_it_turned(turn_after):
    """A target on a circle of 0.8 m at 0.6 m/s, estimates at 20 Hz with 8 mm noise, eight
    seeds, the acceleration model (jerk_psd 5, live.yaml's): with turn_after 0.3 and the
    whole turn carried on (turn_share 1) its prediction 2 s after the last estimate is a
    turn, median 0.35 m off at most (measured 0.223, max 0.469); after 2 s hidden and 0.5 s
    seen again, 1 s ahead, median 0.25 m at most (measured 0.146: the rate of the fit before
    the gap kept); with turn_after 0 (the constant acceleration carried on) more than
    0.8 m off (measured 1.365) and 0.3 m (0.372)."""
    ahead, again = [], []
    for seed in range(8):
        rng = np.random.default_rng(seed)
        f = TargetFilter(noise=0.008, model='acceleration', jerk_psd=5.0,
                         turn_after=turn_after, turn_share=1.0)
        for k in range(80):
            f.update(k * 0.05, _circle(k * 0.05) + rng.normal(0, 0.008, 2))
        ahead.append(np.linalg.norm(f.predict(3.95 + 2.0)[0] - _circle(5.95)))
        for k in range(120, 130):                          # hidden 3.95-6.0 s
            f.update(k * 0.05, _circle(k * 0.05) + rng.normal(0, 0.008, 2))
        again.append(np.linalg.norm(f.predict(6.45 + 1.0)[0] - _circle(7.45)))
    if turn_after > 0:
        assert np.median(ahead) < 0.35 and max(ahead) < 0.6, ahead
        assert np.median(again) < 0.25 and max(again) < 0.45, again
    else:
        assert np.median(ahead) > 0.8 and np.median(again) > 0.3, (ahead, again)


def test_a_target_hidden_in_a_turn_is_followed_round_it():
    """The follower with occlusion_coast 2.5 and the acceleration model, the target on a
    circle of 0.8 m at 0.6 m/s hidden 5-7 s: with turn_after 0.3 and turn_share 1 it is
    within 0.12 m of it throughout (measured 0.058 at most); with half the turn (live.yaml's
    0.5) within 0.6 m (0.445); with turn_after 0 it is 0.4 m off when it comes out
    (0.591)."""
    out = {}
    for turn_after, share in ((0.3, 1.0), (0.3, 0.5), (0.0, 1.0)):
        kw = dict(LIVE, target={'noise': 0.008, 'model': 'acceleration', 'jerk_psd': 5.0,
                                'turn_after': turn_after, 'turn_share': share})
        f = LiveController(occlusion_coast=2.5, **kw)
        path, truth = _fly_hidden(f, _circle, 8.0, (5.0, 7.0))
        out[turn_after, share] = np.linalg.norm(path - truth, axis=1)
    assert out[0.3, 1.0][100:140].max() < 0.12, out[0.3, 1.0][100:140]
    assert out[0.3, 0.5][100:140].max() < 0.6, out[0.3, 0.5][100:140]
    assert out[0.0, 1.0][139] > 0.4, out[0.0, 1.0][139]


def test_the_target_filters_covariance_grows_while_the_target_is_not_seen():
    """The live tracker's target output (``~target``: the filter's position and xy
    covariance) at the time asked, not the latest estimate's: its variance 1 s after the
    last estimate at least 20 times that at it (acceleration model, jerk_psd 5), and
    growing with the time."""
    from vision_tracking.control.tracker import make_controller
    ctl = make_controller(mode='live', **{'live/target/model': 'acceleration',
                                          'live/target/jerk_psd': 5.0})
    for k in range(40):
        ctl.target(k * 0.05, (0.03 * k, 0.0))
    t = 39 * 0.05
    var = [np.trace(ctl.live_outputs(t + h)[3][1]) for h in (0.0, 0.5, 1.0)]
    assert var[0] < var[1] < var[2] and var[2] > 20 * var[0], var


def test_the_follower_states_are_one_type_read_back_from_their_text():
    from vision_tracking.control.tracker import make_controller
    assert [S(s.value) for s in S] == list(S)
    assert S.LIVE == 'live' and '%s' % S.HOLDING == 'holding' and 'live' in {S.LIVE}
    with pytest.raises(ValueError):
        S('hovering')
    c = make_controller({'mode': 'live'})
    assert type(c.state) is S and c.state in (S.HOLDING, S.LIVE)
    with pytest.raises(ValueError):
        c._set_state('hovering')


def test_two_offset_trackers_end_where_their_offsets_put_them():
    """A formation (tracker.launch's offset_x, offset_y): two live followers of one target
    on a 2 m circle at 0.5 m/s, offsets (1, 0) and (-0.6, 0.8) m in map; over the last 5 s
    each is within 6 cm of the target plus its offset (measured 4.1 cm), 1.7 m apart."""
    def circle(t):
        a = 0.25 * t
        return np.array([2.0 * math.cos(a), 2.0 * math.sin(a)])
    ends = []
    for offset in ((1.0, 0.0), (-0.6, 0.8)):
        c = make_controller(mode='live', live={'offset': list(offset)})
        pos, vel = np.array(circle(0.0)) + offset, np.zeros(2)
        errs = []
        for k in range(int(25.0 / 0.05)):
            t = 0.05 * k
            c.target(t, circle(t))
            c.pose(t, (pos[0], pos[1], 2.5), 0.0)
            cmd = c.step(t)
            u = np.array(_body_to_world(cmd, 0.0))
            pos = _vehicle(pos, vel, u, 1.0 / 3.0, 0.05)
            if t >= 20.0:
                errs.append(np.linalg.norm(pos - (circle(t + 0.05) + offset)))
        assert c.state == S.LIVE
        assert max(errs) < 0.06, (offset, max(errs))
        ends.append(pos)
    assert np.linalg.norm(ends[0] - ends[1]) == pytest.approx(math.hypot(1.6, 0.8), abs=0.1)
