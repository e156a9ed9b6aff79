"""The localizer: scans synchronised with the IMU, the matcher and the altitude filter
together (what scan_matcher runs), on synthetic inputs (no master)."""
import math

import numpy as np
import pytest

from scan_helpers import ANGLES, cast, room
from vision_tracking.estimation.tracker_pose import Localizer
from vision_tracking.geometry import Transform, rpy_to_quat

LEVEL = Transform()                       # laser frame = base frame


def _loc(**kw):
    warnings, resets = [], []
    loc = Localizer(initial_pose=(0.0, 0.0, 2.5, 0.0), warn=warnings.append,
                    on_reset=lambda: resets.append(1), **kw)
    return loc, warnings, resets


def _scan(loc, t, pose=(0.0, 0.0, 0.0)):
    return loc.scan(t, ANGLES, cast(pose, room()), 0.1, 30.0, LEVEL, stamp=('stamp', t))


def test_a_scan_waits_for_the_imu_and_is_levelled_at_its_stamp():
    loc, _, _ = _loc()
    assert loc.imu(0.00, rpy_to_quat(0.0, 0.0, 0.0), 1e-4) == []
    assert _scan(loc, 0.05) == []                  # the IMU has not reached 0.05 yet
    out = loc.imu(0.10, rpy_to_quat(0.02, -0.04, 0.0), 1e-4)
    assert len(out) == 1 and out[0].stamp == ('stamp', 0.05)
    roll, pitch, _ = out[0].rpy
    assert roll == pytest.approx(0.01, abs=1e-6) and pitch == pytest.approx(-0.02, abs=1e-6)


def test_a_scan_waits_at_most_sync_depth_scans():
    loc, warnings, _ = _loc(sync_depth=3)
    loc.imu(0.0, rpy_to_quat(0, 0, 0), 1e-4)       # and then the IMU stalls
    assert _scan(loc, 0.025) == [] and _scan(loc, 0.05) == []
    out = _scan(loc, 0.075)                        # the third releases the first
    assert [e.stamp[1] for e in out] == [0.025]
    assert any('IMU is behind' in w for w in warnings)
    now, _, _ = _loc(sync_depth=1)
    now.imu(0.0, rpy_to_quat(0, 0, 0), 1e-4)
    assert len(_scan(now, 0.025)) == 1             # depth 1: nothing waits


def test_without_imu_required_and_no_imu_scans_are_matched_at_once():
    loc, _, _ = _loc(imu_required=False)
    out = _scan(loc, 0.0)
    assert len(out) == 1 and out[0].result.ok and out[0].rpy[:2] == (0.0, 0.0)


def test_no_scan_is_matched_without_an_imu_attitude_near_its_stamp():
    """No IMU yet: a scan waits sync_depth scans, then is not matched (localization lost,
    the pose held, the map untouched) rather than levelled as if level."""
    loc, warnings, _ = _loc(sync_depth=3)
    assert _scan(loc, 0.025) == [] and _scan(loc, 0.05) == []
    out = _scan(loc, 0.075, (0.1, 0.0, 0.0))
    assert [e.stamp[1] for e in out] == [0.025]
    assert not out[0].result.ok and 'no IMU attitude' in out[0].result.reason
    assert out[0].xyz[:2] == (0.0, 0.0) and len(loc.matcher.map) == 0
    assert any('none yet' in w for w in warnings)
    # the IMU comes: the waiting scans are matched at their stamps, ok again
    out = loc.imu(0.08, rpy_to_quat(0.0, 0.0, 0.0), 1e-4)
    assert [e.stamp[1] for e in out] == [0.05, 0.075] and all(e.result.ok for e in out)
    assert out[-1].xyz[0] == pytest.approx(0.1, abs=0.005)


def test_a_stalled_imu_stops_the_matching_after_max_attitude_age():
    loc, warnings, _ = _loc(sync_depth=2, max_attitude_age=0.1)
    loc.imu(0.0, rpy_to_quat(0, 0, 0), 1e-4)                  # and then the IMU stalls
    got = []
    for k in range(1, 9):                                     # scans at 25 ms
        got += _scan(loc, 0.025 * k)
    ok = {round(e.stamp[1], 3): e.result.ok for e in got}
    assert ok == {0.025: True, 0.05: True, 0.075: True, 0.1: True,    # within 0.1 s
                  0.125: False, 0.15: False, 0.175: False}
    assert any('the nearest 0.12 s away' in w for w in warnings)


def test_the_pose_follows_a_motion_and_z_comes_from_the_altitude_filter():
    rng = np.random.default_rng(1)
    loc, _, _ = _loc(imu_required=False)
    for k in range(20):                            # the barometer: 2.5 m + a 1.3 m bias
        loc.baro(0.1 * k, 2.5 + 1.3 + rng.normal(0, 0.05))
    est = []
    for k in range(40):                            # 1 s at 40 Hz, 0.3 m/s along x
        t = 2.0 + 0.025 * k
        est += _scan(loc, t, (0.3 * (t - 2.0), 0.0, 0.0))
    x, y, z = est[-1].xyz
    assert est[-1].result.ok
    assert x == pytest.approx(0.3 * 0.975, abs=0.005) and abs(y) < 0.005
    assert z == pytest.approx(2.5, abs=0.05)


def test_a_bad_imu_sample_is_dropped():
    loc, warnings, _ = _loc()
    assert loc.imu(0.0, (0.0, 0.0, 0.0, 0.5), 1e-4) == []
    assert loc.imu(0.0, (float('nan'), 0.0, 0.0, 1.0), 1e-4) == []
    assert len(loc.attitude) == 0 and len(warnings) == 2


def test_time_going_back_resets():
    loc, warnings, resets = _loc(imu_required=False)
    _scan(loc, 10.0, (0.0, 0.0, 0.0))
    _scan(loc, 10.025, (0.2, 0.0, 0.0))
    out = _scan(loc, 1.0, (0.0, 0.0, 0.0))         # a bag looped
    assert resets == [1] and any('backwards' in w for w in warnings)
    assert out[0].xyz[0] == pytest.approx(0.0, abs=0.005)     # back at the initial pose
    assert math.isfinite(out[0].z_var)


def test_a_late_barometer_reading_is_dropped_not_a_reset():
    """A starved callback hands a barometer reading 0.53 s older than the last scan: it
    is dropped; the map and the pose stay (in a soak such a reset put the scan matcher
    back at its initial pose, 0.47 m off for the rest of the run)."""
    loc, warnings, resets = _loc(imu_required=False)
    for k in range(5):
        _scan(loc, 10.0 + 0.025 * k, (0.01 * k, 0.0, 0.0))
    n = len(loc.matcher.map)
    assert loc.baro(9.575, 2.5) is False
    assert resets == [] and any('older than the last scan' in w for w in warnings)
    out = _scan(loc, 10.125, (0.05, 0.0, 0.0))
    assert len(loc.matcher.map) >= n and out[0].xyz[0] == pytest.approx(0.05, abs=0.005)


def test_set_pose_starts_again_there():
    loc, _, _ = _loc(imu_required=False)
    _scan(loc, 0.0, (0.0, 0.0, 0.0))
    loc.set_pose(0.5, 0.2, 0.1)                     # rviz's 2D Pose Estimate
    out = _scan(loc, 0.025, (0.5, 0.2, 0.1))
    assert out[0].xyz[:2] == pytest.approx((0.5, 0.2), abs=1e-6)
    assert out[0].rpy[2] == pytest.approx(0.1, abs=1e-6)


def test_the_pose_memory_keeps_matched_poses_at_its_rate():
    from vision_tracking.estimation.tracker_pose import PoseMemory
    loc, _, _ = _loc(imu_required=False)
    memory = PoseMemory(2.0)                                # every 0.5 s at most
    kept = []
    for i in range(41):                                     # 1 s of scans at 40 Hz
        t = 0.025 * i
        for e in _scan(loc, t, (0.01 * i, 0.0, 0.0)):
            v = memory.offer(t, e)
            if v is not None:
                kept.append((t, v))
    assert [t for t, _ in kept] == [0.0, 0.5, 1.0]
    t, (x, y, z, yaw) = kept[-1]
    assert abs(x - 0.4) < 0.02 and abs(y) < 0.02 and abs(z - 2.5) < 0.05 and abs(yaw) < 0.02
    e = _scan(loc, 2.0, (0.4, 0.0, 0.0))[0]
    lost = e._replace(result=e.result._replace(ok=False))
    assert memory.offer(2.0, lost) is None                 # a pose predicted while lost
    assert memory.offer(0.5, e) is not None                # time went back: kept at once
    assert PoseMemory(0.0).offer(2.0, e) is None           # rate 0: never
    assert memory.offer(0.6, e) is None and memory.latest is not None  # latest: kept or not
    memory.offer(2.0, lost)
    assert memory.latest[:2] == pytest.approx([0.4, 0.0], abs=0.02)  # the last matched


def test_the_map_is_kept_when_it_changed_at_most_every_period():
    from vision_tracking.estimation.tracker_pose import PoseMemory
    memory = PoseMemory(1.0, map_period=5.0)
    assert memory.map_due(0.0, 100)                        # the first map
    assert not memory.map_due(1.0, 120)                    # changed, but too soon
    assert not memory.map_due(6.0, 100)                    # not changed since kept
    assert memory.map_due(6.0, 130)
    assert memory.map_due(1.0, 140)                        # time went back: at once
    assert not PoseMemory(1.0).map_due(0.0, 100)           # map_period 0: never


@pytest.mark.parametrize('min_return_height, ok', [(0.6, True), (10.0, False)])
def test_a_tilted_scan_high_up_keeps_the_far_walls(min_return_height, ok):
    """The indoor world at 2.68 m, the tracker tilted 16 deg braking along x (the soak's
    degenerate scans, 35 in 30 min): the beams that go down hit the far west wall 1.3 m
    below the base. Dropped by a 1 m band alone (min_return_height 10 m: the band only),
    x is fixed by nothing and the match is degenerate; kept down to 0.6 m above the floor,
    it holds."""
    from sim_helpers import make_sim
    from vision_tracking.geometry import rpy_to_matrix
    sim = make_sim()
    cfg, rng = sim.cfg, np.random.default_rng(0)
    lid, mount = cfg.lidar, cfg.lidar_mount
    angles = lid.angle_min + lid.increment * np.arange(lid.beams)
    x0, y0, z0, yaw = -1.9, -0.98, 2.68, math.pi / 2
    loc = Localizer(initial_pose=(x0, y0, z0, yaw), min_return_height=min_return_height)
    res = []
    for k, roll in enumerate((0.0, 0.0, -0.28, -0.28)):
        t = 0.025 * k
        T = Transform(rpy_to_matrix(roll, 0.0, yaw), np.array([x0, y0, z0])) * mount
        r = lid.scan(sim._p, sim.client, T, sim._mask('tracker'), rng)
        loc.imu(t, rpy_to_quat(roll, 0.0, yaw), 1e-6)
        res += [e.result for e in loc.scan(t, angles, r, lid.range_min, lid.range_max,
                                           mount)]
        loc.imu(t + 0.01, rpy_to_quat(roll, 0.0, yaw), 1e-6)
    assert len(res) >= 3 and all(r.ok for r in res[:2])
    tilted = res[2:]
    assert all(r.ok for r in tilted) == ok, [(r.reason, r.degeneracy) for r in tilted]
    if ok:
        assert min(r.degeneracy for r in tilted) > 0.05
        assert np.hypot(tilted[-1].pose[0] - x0, tilted[-1].pose[1] - y0) < 0.02


def _arrivals(order):
    """A localizer fed 2 s of IMU (100 Hz), barometer (10 Hz), sonar (20 Hz, half of its
    ranges at the barometer's instants) and scans (40 Hz) of a tracker climbing at 0.4
    m/s; at each
    instant the sensors' messages come in ``order`` (each on its own connection: any
    order can happen). Returns the altitudes of the scans' estimates."""
    rng = np.random.default_rng(3)
    loc, _, _ = _loc()
    noise = {k: rng.normal(0, 0.05, 400) for k in ('baro', 'sonar')}
    out = []
    for k in range(400):                           # 5 ms steps
        t = round(0.005 * k, 3)
        z = 2.5 + 0.4 * t
        msgs = {}
        if k % 2 == 0:
            msgs['imu'] = lambda t=t: loc.imu(t, rpy_to_quat(0.0, 0.0, 0.0), 1e-4)
        if k % 20 == 0:
            msgs['baro'] = lambda t=t, z=z, k=k: loc.baro(t, z + 1.3 + noise['baro'][k])
        if k % 20 in (0, 10):                      # at the barometer's instants too
            msgs['sonar'] = lambda t=t, z=z, k=k: loc.sonar(t, z + 0.1 * noise['sonar'][k],
                                                             0.03, 5.0)
        if k % 5 == 0:
            msgs['scan'] = lambda t=t: _scan(loc, t)
        for name in order:
            if name in msgs:
                got = msgs[name]()
                if name in ('imu', 'scan') and got:
                    out += [(e.stamp[1], e.xyz[2]) for e in got]
    return out


def test_a_scan_s_altitude_is_that_of_the_readings_before_it_whichever_came_first():
    """The barometer's and the sonar's readings of a scan's instant come before that
    scan's IMU sample or after it (their own connections): each scan gets the altitude of
    the readings stamped before it, the same in either order (fused as they came, the
    scans' altitudes differed with the order, and with them the run)."""
    a = _arrivals(('baro', 'sonar', 'imu', 'scan'))
    b = _arrivals(('scan', 'imu', 'sonar', 'baro'))
    assert len(a) == len(b) > 70
    assert [s for s, _ in a] == [s for s, _ in b]
    assert [z for _, z in a] == [z for _, z in b]      # to the bit
    z = dict(a)
    assert z[1.975] > z[0.0] + 0.05                # the climb is followed


def test_readings_of_one_instant_are_fused_barometer_first_whichever_came_first():
    """Equal stamps (the testbed's barometer and sonar at 10 Hz, in phase): fused in arrival
    order, the altitude filter's gates and the two updates did not commute (one run's z
    0.3 mm off the other's from there on)."""
    def fused(order):
        loc, _, _ = _loc()
        calls = []
        baro, sonar = loc.alt.baro, loc.alt.sonar
        loc.alt.baro = lambda t, *a: calls.append(('baro', t)) or baro(t, *a)
        loc.alt.sonar = lambda t, *a: calls.append(('sonar', t)) or sonar(t, *a)
        loc.imu(0.0, rpy_to_quat(0.0, 0.0, 0.0), 1e-4)
        for name in order:
            if name == 'baro':
                loc.baro(0.1, 2.5 + 1.3)
            else:
                loc.sonar(0.1, 2.5, 0.03, 5.0)
        loc.imu(0.15, rpy_to_quat(0.0, 0.0, 0.0), 1e-4)
        _scan(loc, 0.125)
        return calls
    assert fused(('baro', 'sonar')) == fused(('sonar', 'baro')) == [('baro', 0.1), ('sonar', 0.1)]
