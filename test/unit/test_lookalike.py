"""The crossing look-alike (control.lookalike): each pass crosses the target's path at the
chosen distance, ahead or behind as its seed says; the target driver's crossing path."""
import math

import numpy as np
import pytest

from vision_tracking.control.driver import TargetDriver
from vision_tracking.control.lookalike import Crossing


def fly(crossing, target, dt=0.02, t_end=60.0, lag=0.0):
    """A look-alike beside ``target(t)`` -> (position (3,), velocity (3,)), commanded at
    1/``dt`` Hz: a vehicle whose velocity follows the command with time constant ``lag`` s
    (0: at once, an ideal vehicle; the simulator's quadrotor: 1/3 s), integrated in steps of
    ``dt`` / 8; its positions (N, 2) and the target's (N, 2), one per command."""
    pos = np.array(target(0.0)[0]) + np.array([0.0, -1.5, 0.0])
    vel = np.zeros(3)
    mine, theirs = [], []
    h = dt / 8.0
    for t in np.arange(0.0, t_end, dt):
        p, v = target(t)
        u = crossing.step(t, pos, p, v)
        for k in range(8):
            vel = u if lag <= 0 else vel + (u - vel) * (h / lag)
            pos = pos + h * vel
        mine.append(pos[:2].copy())
        theirs.append(np.asarray(p)[:2])
    return np.array(mine), np.array(theirs)


def passes(mine, theirs, heading=0.0):
    """The closest approach (m) and the side (+1 ahead, -1 behind) of each crossing of the
    target's path line (the look-alike's y in the target's frame changing sign)."""
    c, s = math.cos(heading), math.sin(heading)
    rel = mine - theirs
    x = c * rel[:, 0] + s * rel[:, 1]
    y = -s * rel[:, 0] + c * rel[:, 1]
    out = []
    for i in np.nonzero(np.diff(np.sign(y)) != 0)[0][1:]:      # past the first approach
        lo, hi = max(0, i - 100), i + 100
        out.append((float(np.min(np.hypot(x[lo:hi], y[lo:hi]))), float(np.sign(x[i]))))
    return out


def straight(speed):
    return lambda t: (np.array([speed * t - 5.0, 0.0, 0.3]), np.array([speed, 0.0, 0.0]))


@pytest.mark.parametrize('distance', [0.3, 0.5, 1.0])
def test_each_pass_crosses_at_the_chosen_distance(distance):
    """A target driving straight at 0.8 m/s: every pass's closest approach is the chosen
    distance (within 4 cm: the look-alike's own lag, and its keep-out slowing it as it
    comes), and there are passes on both sides."""
    mine, theirs = fly(Crossing(distance, 1.2, 0.5, seed=3, kp=3.0), straight(0.8))
    got = passes(mine, theirs)
    assert len(got) >= 8                        # 60 s, 2.4 m a pass at 0.5 m/s: <= 12
    for d, _ in got:
        assert d == pytest.approx(distance, abs=0.04)
    assert {side for _, side in got} == {1.0, -1.0}


def test_the_seed_gives_the_phase_and_the_sides():
    a = Crossing(0.5, 1.2, 0.5, seed=1, kp=3.0)
    b = Crossing(0.5, 1.2, 0.5, seed=1, kp=3.0)
    c = Crossing(0.5, 1.2, 0.5, seed=2, kp=3.0)
    sides = [a.side(k) for k in range(40)]
    assert sides == [b.side(k) for k in range(40)] and a.u0 == b.u0
    assert sides != [c.side(k) for k in range(40)] and a.u0 != c.u0
    assert 10 <= sides.count(1.0) <= 30             # about half ahead (p = 0.5: 40 passes)


def test_on_a_circle_the_passes_stay_near_the_distance():
    """A target on a circle of 0.8 m at 0.6 m/s (it turns at 0.75 rad/s, below the
    look-alike's heading rate): the passes come within 0.15 m of the chosen 0.5 m (measured
    0.46-0.53), never nearer than 0.35 m."""
    w = 0.6 / 0.8

    def circle(t):
        return (np.array([0.8 * math.cos(w * t), 0.8 * math.sin(w * t), 0.3]),
                np.array([-0.6 * math.sin(w * t), 0.6 * math.cos(w * t), 0.0]))
    crossing = Crossing(0.5, 1.2, 0.5, seed=0, kp=3.0)
    mine, theirs = fly(crossing, circle)
    d = np.linalg.norm(mine - theirs, axis=1)
    # each pass's closest approach: local minima of the distance
    minima = [d[i] for i in range(200, len(d) - 1) if d[i] <= d[i - 1] and d[i] <= d[i + 1]]
    passes = [m for m in minima if m < 1.0]      # the others: side changes, span (1.2) out
    assert len(passes) >= 6
    assert all(abs(m - 0.5) < 0.15 for m in passes), passes
    assert min(d[200:]) > 0.35


def corners(speed=1.0, side=2.0, accel=0.5, lag=0.33):
    """A target on a square of ``side`` m at ``speed``, braking into each corner at
    ``accel`` and turning there at once, its velocity ``lag`` s behind that (the testbed's
    target: a vehicle like the look-alike), precomputed at 100 Hz -> target(t)."""
    dt, pts, vs = 0.01, [], []
    pos, vel = np.array([0.0, 0.0]), np.zeros(2)
    heading, s_leg = 0, 0.0
    for _ in range(int(70.0 / dt)):
        left = side - s_leg
        v_ref = min(speed, math.sqrt(2.0 * accel * max(left, 0.0)) + 0.05)
        d = np.array([[1, 0], [0, 1], [-1, 0], [0, -1]][heading % 4], dtype=float)
        s_leg += v_ref * dt
        if s_leg >= side:
            heading, s_leg = heading + 1, 0.0
        vel = vel + (v_ref * d - vel) * (dt / lag)
        pos = pos + vel * dt
        pts.append(pos.copy())
        vs.append(vel.copy())
    pts, vs = np.array(pts), np.array(vs)

    def target(t):
        i = min(int(t / dt), len(pts) - 1)
        return np.array([pts[i, 0], pts[i, 1], 0.3]), np.array([vs[i, 0], vs[i, 1], 0.0])
    return target


@pytest.mark.parametrize('distance', [0.5, 1.0])
@pytest.mark.parametrize('seed', [0, 1, 2])
def test_a_lagging_vehicle_never_comes_nearer_than_the_distance(distance, seed):
    """The look-alike as the testbed flies it (its velocity 1/3 s behind its command, the
    lag fed forward) beside a target that brakes into square corners and swings round:
    never nearer than 0.9 ``distance`` (the keep-out; without it and the lag fed forward,
    0.36-0.7 of it on the closed-loop runs' target paths), and its passes' median within
    15 % of ``distance``."""
    target = corners()
    crossing = Crossing(distance, max(1.2, distance), 0.5, seed=seed, kp=3.0, lag=0.33)
    mine, theirs = fly(crossing, target, lag=0.33)
    d = np.linalg.norm(mine - theirs, axis=1)[250:]          # after the first approach
    assert d.min() > 0.9 * distance, d.min()
    minima = [d[i] for i in range(1, len(d) - 1) if d[i] <= d[i - 1] and d[i] <= d[i + 1]
              and d[i] < 1.5 * distance]
    assert len(minima) >= 6
    assert abs(np.median(minima) / distance - 1.0) < 0.15, np.median(minima)


def test_without_the_keep_out_a_lagging_vehicle_comes_nearer():
    """The test above can fail: with neither the keep-out nor the lag fed forward, the same
    look-alike comes well inside the distance."""
    crossing = Crossing(0.5, 1.2, 0.5, seed=0, kp=3.0, lag=0.0, keep_out_gain=0.0)
    mine, theirs = fly(crossing, corners(), lag=0.33)
    assert np.linalg.norm(mine - theirs, axis=1)[250:].min() < 0.4


def test_the_target_driver_crosses_only_with_a_target_to_cross():
    drv = TargetDriver(path='crossing', start_delay=0.0)
    assert drv.step(1.0, [0.0, -1.0, 0.3], 0.0) is None and drv.state == 'waiting'
    cmd = drv.step(1.0, [0.0, -1.0, 0.3], 0.0, target=(np.array([0.0, 0.0, 0.3]),
                                                        np.array([0.5, 0.0, 0.0])))
    assert cmd is not None and drv.state == 'running'
    assert all(math.isfinite(v) for v in cmd)


def test_the_look_alike_sets_off_when_the_target_does():
    """Not while the tracker is finding the target: it waits ``start_delay`` as the target's
    driver does."""
    target = (np.array([0.0, 0.0, 0.3]), np.array([0.0, 0.0, 0.0]))
    drv = TargetDriver(path='crossing', start_delay=2.0)
    assert drv.step(1.9, [-3.0, 0.6, 0.3], 0.0, target=target) is None
    assert drv.state == 'waiting'
    assert drv.step(2.0, [-3.0, 0.6, 0.3], 0.0, target=target) is not None


def test_a_span_shorter_than_the_distance_is_refused():
    from vision_tracking.config import ConfigError
    with pytest.raises(ConfigError, match='crossing/span'):
        Crossing(1.0, 0.5, 0.5, seed=0, kp=3.0)
