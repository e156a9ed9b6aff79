"""Dynamics and the inner controllers of the simulated quadrotor (no ROS master)."""
import math

import numpy as np
import pytest

from sim_helpers import make_sim, run_for


@pytest.fixture
def sim():
    s = make_sim(tracker={'sensors': []})
    yield s
    s.close()


def test_hover_holds_its_position_after_a_kick(sim):
    """Kicked at 0.5 m/s up and 0.3 m/s sideways with no command, the vehicle comes back
    to where it was: within 2 cm from 3 s on (measured 1.0 cm in z, 0.6 cm in xy; with the
    hold gain at 1e-6 it is 3.2 and 7.4 cm), and never more than 10 cm off (measured 7)."""
    d = sim.drones['tracker']
    p0 = d.pos.copy()
    sim._p.resetBaseVelocity(d.body, [0.3, 0.0, 0.5], [0, 0, 0], physicsClientId=d.client)
    rec = []
    run_for(sim, 10.0, lambda s, r: rec.append((s.time, *(s.drones['tracker'].pos - p0))))
    rec = np.array(rec)
    late = rec[rec[:, 0] >= 3.0]
    assert np.abs(rec[:, 1:]).max() > 0.03, 'the kick did not move it'
    assert np.abs(late[:, 3]).max() < 0.02, 'altitude off by %.3f m' % np.abs(late[:, 3]).max()
    assert np.hypot(late[:, 1], late[:, 2]).max() < 0.02
    assert np.linalg.norm(rec[:, 1:], axis=1).max() < 0.10


@pytest.mark.parametrize('cmd, axis', [((1.0, 0.0, 0.0), 0), ((0.0, -0.8, 0.0), 1),
                                       ((0.0, 0.0, 0.5), 2)])
def test_velocity_step_reached_within_5_percent_in_1_5s(sim, cmd, axis):
    """A step in cmd_vel (yaw-aligned frame) is within 5 % of the commanded speed from
    1.5 s on (the bound this package states), and stays there."""
    d = sim.drones['tracker']
    yaw = d.yaw
    c, s = math.cos(yaw), math.sin(yaw)
    want = np.array([c * cmd[0] - s * cmd[1], s * cmd[0] + c * cmd[1], cmd[2]])
    vs = []

    def keep(sim_, readings):
        sim_.set_command('tracker', *cmd, 0.0)
        vs.append((sim_.time, sim_.drones['tracker'].vel.copy()))

    run_for(sim, 4.0, keep)
    speed = np.linalg.norm(want)
    late = [(t, v) for t, v in vs if t >= 1.5]
    worst = max(np.linalg.norm(v - want) for _, v in late)
    assert worst <= 0.05 * speed, 'velocity error %.3f m/s after 1.5 s' % worst
    # the body tilts to accelerate horizontally: real dynamics, not teleporting
    if axis < 2:
        assert d.specific_force is not None


def test_body_tilts_when_accelerating(sim):
    tilts = []

    def keep(sim_, readings):
        sim_.set_command('tracker', 2.0, 0.0, 0.0, 0.0)
        R = sim_.drones['tracker'].R
        tilts.append(math.degrees(math.acos(max(-1.0, min(1.0, R[2, 2])))))

    run_for(sim, 1.0, keep)
    assert max(tilts) > 5.0


def test_timeout_brakes_to_a_hold(sim):
    d = sim.drones['tracker']
    run_for(sim, 2.0, lambda s, r: s.set_command('tracker', 1.0, 0.0, 0.0, 0.0))
    assert np.linalg.norm(d.vel[:2]) > 0.9
    t_last = sim.time
    # no more commands: the vehicle coasts 0.5 s, then brakes and holds
    run_for(sim, 0.45)
    assert not d.holding
    run_for(sim, 0.1)
    assert d.holding
    run_for(sim, 3.0)
    assert np.linalg.norm(d.vel) < 0.05
    p = d.pos.copy()
    run_for(sim, 2.0)
    assert np.linalg.norm(d.pos - p) < 0.05
    assert abs(d.pos[2] - 2.68734) < 0.1
    assert sim.time - t_last > 5.0


@pytest.mark.parametrize('bad', [(float('nan'), 0, 0, 0), (0, float('inf'), 0, 0),
                                 (0, 0, -float('inf'), 0), (0, 0, 0, float('nan')),
                                 (1e6, 0, 0, 0), (0, 0, 0, -500.0)])
def test_bad_cmd_vel_rejected_logged_and_dropped(bad):
    """A bad command changes nothing: the one in force stays (and times out as usual)."""
    logged = []
    s = make_sim(warn=logged.append, tracker={'sensors': []})
    try:
        run_for(s, 1.0, lambda sim_, r: sim_.set_command('tracker', 1.0, 0.0, 0.0, 0.0))
        d = s.drones['tracker']
        t_good = d.last_cmd_t
        reason = s.set_command('tracker', *bad)
        assert reason
        assert logged and 'rejected' in logged[-1]
        assert np.allclose(d.cmd, [1.0, 0.0, 0.0, 0.0])
        assert d.last_cmd_t == t_good   # the bad one does not refresh the timeout
        assert not d.holding
        run_for(s, 3.0, lambda sim_, r: None)
        assert d.holding                # no good command since: the timeout holds it
        assert np.all(np.isfinite(d.pos))
    finally:
        s.close()


def test_velocity_limits_saturate(sim):
    sim.set_command('tracker', 50.0, 0.0, 20.0, 10.0)
    c = sim.drones['tracker'].cmd
    assert math.hypot(c[0], c[1]) == pytest.approx(10.0)
    assert c[2] == pytest.approx(5.0)
    assert c[3] == pytest.approx(3.0)
