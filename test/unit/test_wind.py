"""The testbed's wind (vision_tracking.sim.wind): the gusts' statistics with a seed (mean,
standard deviation, correlation time), still air by default, a bad wind refused; and in
the simulator, the drag on the air-relative velocity: a hovering tracker is pushed
downwind and its velocity loop's integral brings it back, the target is not pushed."""
import math

import numpy as np
import pytest

from sim_helpers import make_sim, run_for
from vision_tracking.config import ConfigError
from vision_tracking.sim.wind import Wind


def series(wind, seconds, dt=0.0025):
    return np.array([wind.step(dt) for _ in range(int(round(seconds / dt)))])


def test_still_air_by_default():
    w = Wind(0.0, 0.0, 0.0, 1.0)
    assert not w.active
    assert w.step(0.0025) == (0.0, 0.0, 0.0)


@pytest.mark.parametrize('seed', [0, 7])
def test_gust_statistics(seed):
    """600 s at 400 Hz of a 3 m/s wind towards +y with 1.5 m/s gusts, tau 2 s: the mean
    within 0.25 m/s (about 2.5 sigma of a 300-tau mean), the standard deviation within 15 %,
    the autocorrelation at one tau within 0.1 of 1/e, none vertical."""
    tau, std = 2.0, 1.5
    w = Wind(3.0, math.pi / 2, std, tau, np.random.default_rng(seed))
    assert w.active
    a = series(w, 600.0)
    assert abs(a[:, 0].mean()) < 0.25 and abs(a[:, 1].mean() - 3.0) < 0.25
    assert np.all(a[:, 2] == 0.0)
    for k in (0, 1):
        g = a[:, k] - a[:, k].mean()
        assert abs(g.std() / std - 1.0) < 0.15, g.std()
        lag = int(round(tau / 0.0025))
        rho = np.dot(g[:-lag], g[lag:]) / np.dot(g, g)
        assert abs(rho - math.exp(-1.0)) < 0.1, rho


def test_the_same_seed_gives_the_same_wind():
    a = series(Wind(2.0, 0.3, 1.0, 1.0, np.random.default_rng(3)), 5.0)
    b = series(Wind(2.0, 0.3, 1.0, 1.0, np.random.default_rng(3)), 5.0)
    c = series(Wind(2.0, 0.3, 1.0, 1.0, np.random.default_rng(4)), 5.0)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_a_scripted_mean_and_a_bad_one():
    w = Wind(0.0, 0.0, 0.0, 1.0)
    w.set_mean(1.0, -2.0)
    assert w.active and w.step(0.01) == (1.0, -2.0, 0.0)
    for bad in ((float('nan'), 0.0), (float('inf'), 0.0), (50.0, 0.0)):
        with pytest.raises(ValueError):
            w.set_mean(*bad)
    assert w.mean == (1.0, -2.0, 0.0)


def _hover(**params):
    """Tracker positions (N, 3) over 40 s of hovering (no cmd_vel: the position hold) and
    the target's, from a simulator with ``params``."""
    sim = make_sim(tracker={'sensors': []}, target={'sensors': []}, **params)
    rec = []
    try:
        run_for(sim, 40.0, lambda s, r: rec.append(np.concatenate(
            [s.drones['tracker'].pos, s.drones['target'].pos])))
    finally:
        sim.close()
    return np.array(rec)


def test_a_steady_wind_pushes_the_tracker_downwind_and_its_integral_brings_it_back():
    """3 m/s towards +x from the start: 1.08 N of drag on the hovering tracker (0.12
    N/(m/s)^2). It is pushed more than 10 cm downwind (measured 14.7 cm at 1.7 s), and the
    velocity loop's integral brings it back: within 1 cm from 35 s on (3.1 mm at 40 s); the
    target (not in ~wind/vehicles) does not move; still air moves nobody."""
    still = _hover()
    windy = _hover(wind={'speed': 3.0, 'direction_deg': 0.0})
    t = np.arange(1, len(still) + 1) / 400.0
    d = windy[:, :3] - windy[0, :3]
    assert 0.10 < d[:, 0].max() < 0.30, d[:, 0].max()
    assert abs(d[:, 1]).max() < 0.01
    late = t >= 35.0
    assert np.abs(d[late, 0]).max() < 0.01, np.abs(d[late, 0]).max()
    assert np.allclose(windy[:, 3:], still[:, 3:], atol=1e-9)
    assert np.abs(still[:, :3] - still[0, :3]).max() < 0.005


def test_a_wind_on_no_vehicle_is_refused():
    with pytest.raises(ConfigError) as e:
        make_sim(wind={'speed': 1.0, 'vehicles': ['tracker', 'balloon']})
    assert '~wind/vehicles' in str(e.value) and 'balloon' in str(e.value)
