"""The crossing look-alike (control.lookalike): each pass crosses the target's path at the
chosen distance, ahead or behind as its seed says; the target driver's crossing path."""
import math

import numpy as np
import pytest

from vision_tracking.control.driver import TargetDriver
from vision_tracking.control.lookalike import Crossing


def fly(crossing, target, dt=0.02, t_end=60.0):
    """A look-alike that moves as commanded (an ideal vehicle) beside ``target(t)`` ->
    (position (3,), velocity (3,)); its positions (N, 2) and the target's (N, 2)."""
    pos = np.array(target(0.0)[0]) + np.array([0.0, -1.5, 0.0])
    mine, theirs = [], []
    for t in np.arange(0.0, t_end, dt):
        p, v = target(t)
        pos = pos + dt * crossing.step(t, pos, p, v)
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
    distance (within 3 cm: the look-alike's own lag), and there are passes on both sides."""
    mine, theirs = fly(Crossing(distance, 1.2, 0.5, seed=3, kp=3.0), straight(0.8))
    got = passes(mine, theirs)
    assert len(got) >= 8                        # 60 s, 2.4 m a pass at 0.5 m/s: <= 12
    for d, _ in got:
        assert d == pytest.approx(distance, abs=0.03)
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


def test_the_target_driver_crosses_only_with_a_target_to_cross():
    drv = TargetDriver(path='crossing', start_delay=0.0)
    assert drv.step(1.0, [0.0, -1.0, 0.3], 0.0) is None and drv.state == 'waiting'
    cmd = drv.step(1.0, [0.0, -1.0, 0.3], 0.0, target=(np.array([0.0, 0.0, 0.3]),
                                                        np.array([0.5, 0.0, 0.0])))
    assert cmd is not None and drv.state == 'running'
    assert all(math.isfinite(v) for v in cmd)


def test_a_span_shorter_than_the_distance_is_refused():
    from vision_tracking.config import ConfigError
    with pytest.raises(ConfigError, match='crossing/span'):
        Crossing(1.0, 0.5, 0.5, seed=0, kp=3.0)
