"""The scan matcher on synthetic scans (no ROS master)."""
import math

import numpy as np
import pytest

from scan_helpers import ANGLES, cast, corridor, points, room
from vision_tracking.config import ConfigError
from vision_tracking.estimation.altitude import altitude_filter
from vision_tracking.estimation.scan_matcher import (SCHEMA, ScanMatcher,
                                                       level_points, normals)
from vision_tracking.geometry import rpy_to_matrix


@pytest.mark.parametrize('motion', [(0.10, -0.05, math.radians(3)), (-0.2, 0.15, -0.05),
                                    (0.0, 0.0, math.radians(8)), (0.25, 0.0, 0.0)])
@pytest.mark.parametrize('noise', [0.0, 0.005])
def test_known_rigid_motion_is_recovered(motion, noise):
    rng = np.random.default_rng(1)
    p0 = np.array([0.3, -0.4, 0.7])
    p1 = p0 + np.array(motion)
    m = ScanMatcher(None, initial_pose=p0)
    r0 = m.process(0.0, points(cast(p0, room(), noise=noise, rng=rng)))
    assert r0.ok
    r1 = m.process(0.025, points(cast(p1, room(), noise=noise, rng=rng)))
    assert r1.ok, r1.reason
    err = np.hypot(r1.pose[0] - p1[0], r1.pose[1] - p1[1])
    yaw_err = abs(math.degrees(r1.pose[2] - p1[2]))
    assert err < 0.005 and yaw_err < 0.2, (err, yaw_err)
    # a real covariance: small, positive definite, about sigma^2 / N
    w = np.linalg.eigvalsh(r1.cov)
    assert np.all(w > 0) and w.max() < 1e-4


def test_a_trajectory_does_not_drift():
    rng = np.random.default_rng(2)
    m = ScanMatcher(None, initial_pose=(0, 0, 0))
    errs = []
    for k in range(200):               # 5 s at 40 Hz, 0.5 m/s around and a turn
        t = k * 0.025
        pose = np.array([1.5 * math.sin(0.3 * t), 1.0 - math.cos(0.3 * t), 0.4 * t])
        r = m.process(t, points(cast(pose, room(), noise=0.005, rng=rng)))
        assert r.ok, (k, r.reason)
        errs.append(np.hypot(r.pose[0] - pose[0], r.pose[1] - pose[1]))
    assert max(errs) < 0.02 and np.sqrt(np.mean(np.square(errs))) < 0.01
    assert abs(math.degrees(r.pose[2] - pose[2])) < 0.5


def test_all_inf_scan_is_a_failure_and_the_pose_is_held():
    m = ScanMatcher(None, initial_pose=(0.5, 0.5, 0.0))
    assert m.process(0.0, points(cast((0.5, 0.5, 0.0), room()))).ok
    r = m.process(0.025, points(np.full(1081, np.inf)))
    assert not r.ok and 'too few' in r.reason
    assert r.pose == pytest.approx((0.5, 0.5, 0.0), abs=1e-3)
    # recovers when the scans are good again
    r = m.process(0.05, points(cast((0.52, 0.5, 0.0), room())))
    assert r.ok and abs(r.pose[0] - 0.52) < 0.005


def test_all_inf_first_scan_is_a_failure():
    m = ScanMatcher(None, initial_pose=(0, 0, 0))
    assert not m.process(0.0, points(np.full(1081, np.inf))).ok


def test_corridor_is_degenerate():
    m = ScanMatcher(None, initial_pose=(0.0, 0.0, 0.0))
    # the first scan builds the map at the given pose: nothing to match yet, so it is ok
    first = m.process(0.0, points(cast((0.0, 0.0, 0.0), corridor(), r_max=8.0)))
    assert first.ok and first.keyframe and len(m.map) > 100
    r = m.process(0.025, points(cast((0.3, 0.05, 0.0), corridor(), r_max=8.0)))
    assert not r.ok and 'degenerate' in r.reason
    # the observable direction (across the corridor) is still tracked
    assert abs(r.pose[1] - 0.05) < 0.01
    # and no jump along it: x stays where it was predicted (held)
    assert abs(r.pose[0] - 0.0) < 0.05


def test_room_is_not_degenerate():
    m = ScanMatcher(None, initial_pose=(0.0, 0.0, 0.0))
    m.process(0.0, points(cast((0.0, 0.0, 0.0), room())))
    r = m.process(0.025, points(cast((0.01, 0.0, 0.0), room())))
    assert r.ok and r.degeneracy > 0.1


def test_levelling_removes_tilt():
    """A tilted laser sees a wall farther along its beam; levelling puts it back."""
    roll, pitch = math.radians(8), math.radians(-6)
    R_body = rpy_to_matrix(roll, pitch, 0.0)
    R_bl = rpy_to_matrix(math.pi, 0, 0)                 # upside down, like hector's
    t_bl = np.array([0.0, 0.0, -0.097])
    wall = 3.0
    # beam directions in the laser frame, their world directions through the tilted body
    d_laser = np.stack([np.cos(ANGLES), np.sin(ANGLES), 0 * ANGLES], 1)
    d_world = d_laser @ (R_body @ R_bl).T
    o_world = R_body @ t_bl
    with np.errstate(divide='ignore'):
        r = (wall - o_world[0]) / d_world[:, 0]
    r[(d_world[:, 0] <= 0.2)] = np.inf
    pts = level_points(ANGLES, r, 0.1, 30.0, R_bl, t_bl, roll, pitch)
    assert np.allclose(pts[:, 0], wall, atol=1e-9)


def test_nan_ranges_are_dropped():
    r = cast((0.0, 0.0, 0.0), room())
    r[::7] = np.nan
    pts = level_points(ANGLES, r, 0.1, 30.0, np.eye(3), np.zeros(3))
    assert np.all(np.isfinite(pts)) and len(pts) == np.isfinite(r).sum()


def test_normals_of_a_wall():
    xs = np.linspace(-1, 1, 50)
    pts = np.stack([xs, np.full(50, 2.0)], 1)
    n, good = normals(pts)
    assert good[10:40].all()
    assert np.allclose(n[good], [0.0, -1.0])     # pointing to the sensor at the origin


def test_bad_params_named():
    with pytest.raises(ConfigError) as e:
        SCHEMA.resolve({'min_points': 0})
    assert '~min_points' in str(e.value)
    with pytest.raises(ConfigError):
        SCHEMA.resolve({'huber': -1})
    with pytest.raises(ConfigError):
        SCHEMA.resolve({'keyframes': 3})


def test_altitude_filter_uses_baro_relative_and_sonar():
    rng = np.random.default_rng(0)
    f = altitude_filter(None, 2.68, sonar_offset=0.0)
    bias = 1.7                                        # a per-run bias of metres
    for k in range(100):                              # 10 s at 10 Hz, hovering
        f.baro(k * 0.1, 2.68 + bias + rng.normal(0, 0.1))
    assert abs(f.z - 2.68) < 0.05
    for k in range(100, 200):                         # climb 0.2 m; sonar sees the floor
        z = 2.68 + 0.002 * (k - 100)
        f.baro(k * 0.1, z + bias + rng.normal(0, 0.1))
        assert f.sonar(k * 0.1 + 0.05, z + rng.normal(0, 0.005))
    assert abs(f.z - 2.88) < 0.02
    assert not f.sonar(20.1, 2.0)                     # an object below: gated out
    assert not f.sonar(20.1, 3.5)                     # beyond the sonar's range
    for k in range(200, 400):                         # climb 0.6 m more, barometer only
        z = min(2.88 + 0.006 * (k - 200), 3.48)
        f.baro(k * 0.1, z + bias + rng.normal(0, 0.1))
    assert abs(f.z - 3.48) < 0.1


def _hover(f, rng, bias=1.7, n=100):
    for k in range(n):
        f.baro(k * 0.1, 2.68 + bias + rng.normal(0, 0.1))


def test_altitude_filter_drops_what_cannot_be_true():
    """One absurd reading (-1e9 m) among others used to drive the altitude to -2.4e8 m for
    good: now it never enters the state."""
    rng = np.random.default_rng(1)
    f = altitude_filter(None, 2.68, sonar_offset=0.0)
    _hover(f, rng)
    for bad in (-1e9, 1e9, float('nan'), float('inf'), 2.68 + 1.7 + 3.0):
        assert not f.baro(10.0, bad)
        assert abs(f.z - 2.68) < 0.05
    assert f.rejected == 5
    assert f.baro(10.1, 2.68 + 1.7)                  # and the next good one is taken


def test_altitude_filter_follows_a_fast_climb_and_reanchors_a_jumped_barometer():
    rng = np.random.default_rng(2)
    f = altitude_filter(None, 2.68, sonar_offset=0.0)
    _hover(f, rng)
    for k in range(100, 130):                        # 1.5 m at 0.5 m/s (the max is 5)
        z = 2.68 + 0.05 * (k - 100)
        assert f.baro(k * 0.1, z + 1.7 + rng.normal(0, 0.1)), 'a real climb was gated'
    for k in range(130, 230):                        # hover at the top
        assert f.baro(k * 0.1, 4.13 + 1.7 + rng.normal(0, 0.1))
    assert abs(f.z - 4.13) < 0.1 and f.rejected == 0
    for k in range(230, 260):                        # the barometer jumps by 4 m for good
        f.baro(k * 0.1, 4.13 + 1.7 + 4.0 + rng.normal(0, 0.1))
    assert f.rejected == 20 and abs(f.z - 4.13) < 0.15          # z kept, bias re-anchored
    assert f.baro(26.1, 4.13 + 1.7 + 4.0)


@pytest.mark.parametrize('truth', [(1.5, 0.5, 0.6), (-2.0, 2.0, 2.5)])
def test_a_scan_from_elsewhere_is_a_poor_match_and_no_pose(truth):
    """The tracker is not where the prediction says (a kidnapping, a wrong initial pose):
    only 5 % of the points find a wall near where they should be. Matched anyway, they
    would give a pose 0.07-0.9 m off that is neither the truth nor the prediction."""
    m = ScanMatcher(None, initial_pose=(0.5, 0.5, 0.0))
    assert m.process(0.0, points(cast((0.5, 0.5, 0.0), room()))).ok
    r = m.process(0.025, points(cast(truth, room())))
    assert not r.ok and 'poor match' in r.reason and 'points matched' in r.reason, r.reason
    assert r.n_matched < 0.35 * r.n_valid
    assert r.pose == pytest.approx((0.5, 0.5, 0.0), abs=1e-9)      # held


def test_a_match_with_a_residual_over_max_rms_fails_and_holds_the_pose():
    """5 cm of range noise: a residual of about 0.028 m. Over ~max_rms (here 0.02 m) the
    match is a failure (the pose held), under it (0.05 m, the default) a pose."""
    rng = np.random.default_rng(1)
    noisy = cast((0.5, 0.5, 0.0), room()) + rng.normal(0.0, 0.05, 1081)
    for max_rms, ok in ((0.02, False), (0.05, True)):
        m = ScanMatcher({'max_rms': max_rms}, initial_pose=(0.5, 0.5, 0.0))
        assert m.process(0.0, points(cast((0.5, 0.5, 0.0), room()))).ok
        r = m.process(0.025, points(noisy))
        assert 0.02 < r.rms < 0.04, r.rms
        assert r.ok == ok, r.reason
        if not ok:
            assert 'residual' in r.reason and r.pose == pytest.approx((0.5, 0.5, 0.0))


def test_a_respawned_matcher_seeded_with_the_kept_map_finds_where_it_is():
    from vision_tracking.estimation.scan_matcher import PointMap
    rng = np.random.default_rng(3)
    m = ScanMatcher(None, initial_pose=(0.0, 0.0, 0.0))
    for k in range(40):                 # 1 s along x: a map
        m.process(0.025 * k, points(cast((0.02 * k, 0.0, 0.0), room(), noise=0.003, rng=rng)))
    record = m.map.record()
    pts, nrm = PointMap.from_record(record)
    assert len(pts) == len(m.map) and np.abs(pts - m.map.points).max() < 1e-3
    # a new matcher at the kept pose, 0.2 m and 3 degrees off where the vehicle now is
    truth = np.array([0.98, 0.15, 0.05])
    n = ScanMatcher(None, initial_pose=(0.78, 0.0, 0.0))
    n.seed(pts, nrm)
    r = n.process(10.0, points(cast(truth, room(), noise=0.003, rng=rng)))
    assert r.ok, r.reason
    assert np.hypot(r.pose[0] - truth[0], r.pose[1] - truth[1]) < 0.01
    # without the map it would take its first scan as true: 0.2 m off for good
    fresh = ScanMatcher(None, initial_pose=(0.78, 0.0, 0.0))
    assert fresh.process(10.0, points(cast(truth, room(), noise=0.003, rng=rng))).pose[0] == \
        pytest.approx(0.78)
    # a kept map that never matches is dropped after give_up scans: a new map from there
    far = ScanMatcher(None, initial_pose=(0.78, 0.0, 0.0))
    far.seed(pts + [3.0, 3.0], nrm, give_up=3)
    reasons = [far.process(10.0 + 0.025 * k, points(cast(truth, room(), rng=rng))).reason
               for k in range(4)]
    assert 'a new map starts here' in reasons[2] and reasons[3] == ''
    for bad in ([1.0, 2.0, 3.0], [0.0, 0.0, 2.0, 0.0], [0.0, float('nan'), 1.0, 0.0]):
        with pytest.raises(ValueError):
            PointMap.from_record(bad)


def _through_a_blackout(max_gap, gap, speed=0.8, seed=0, recovery=0.0):
    """6 s at 40 Hz on an arc of 1.6 m radius at ``speed`` m/s, no scan from 2 s for
    ``gap`` s: (the worst position error (m) after the gap, the scans that failed, the
    error at the end)."""
    rng = np.random.default_rng(seed)
    w = speed / 1.6

    def truth(t):
        return np.array([1.6 * math.sin(w * t), 1.6 * (1 - math.cos(w * t)) - 1.0, 0.0])
    m = ScanMatcher({'max_gap': max_gap, 'recovery_radius': recovery},
                    initial_pose=truth(0.0))
    errs, fails = [], 0
    for k in range(240):
        t = k * 0.025
        if 2.0 <= t < 2.0 + gap:
            continue
        r = m.process(t, points(cast(truth(t), room(), noise=0.005, rng=rng)))
        fails += not r.ok
        if t >= 2.0:
            errs.append(np.hypot(*(np.array(r.pose[:2]) - truth(t)[:2])))
    return max(errs), fails, errs[-1]


@pytest.mark.parametrize('gap', [0.5, 1.0])
def test_a_lidar_blackout_is_bridged_by_the_prediction(gap):
    """A blackout of 0.5 or 1 s (the testbed's are 0.5 s) at 0.8 m/s: the constant-velocity
    prediction over the gap (``max_gap`` 1 s) puts the first scan after it within the wide
    gate, and the match goes on (measured: every scan matched, 1 mm). Predicted over two
    scan periods only (``max_gap`` 0), the first scan is 0.4-0.8 m from where it is
    matched, the match slides to a wrong pose and stays lost (measured 2.7 m, 120-140
    failed; the recovery search off in both)."""
    for seed in (0, 1):
        err, fails, _ = _through_a_blackout(1.0, gap, seed=seed)
        assert err < 0.01 and fails == 0, (gap, seed, err, fails)
    err, fails, last = _through_a_blackout(0.0, gap)
    assert err > 0.2 and fails > 20 and last > 0.2, (err, fails, last)


@pytest.mark.parametrize('gap', [0.5, 1.0])
def test_a_lost_matcher_finds_its_pose_again_by_the_recovery_search(gap):
    """The same blackouts predicted over two scan periods only (``max_gap`` 0): the first
    scans after the gap are 0.4-0.8 m off and fail; the search around the prediction and
    the held pose (``recovery_radius`` 1 m) finds the pose again within a few scans
    (measured: 12-13 failed scans for 0.5 s, 1 for 1 s, then within 1 mm to the end);
    without it, lost to the end (the test above)."""
    for seed in (0, 1):
        err, fails, last = _through_a_blackout(0.0, gap, seed=seed, recovery=1.0)
        assert fails <= 20 and last < 0.01, (gap, seed, err, fails, last)




def test_altitude_a_climb_over_the_target_does_not_lock_onto_its_top():
    """The search test's failure (2 runs of 4): the estimate lagged the tracker's climb
    while the sonar's ray was on the target's top, 0.4 m above the floor; once the lag
    reached the gate the top's ranges fitted it, and the old filter took them for the
    floor: 0.4 m low for good (here: -0.40 m after 22 s, 217 of the top's ranges fused).
    Now the jump onto the top is an edge and none of the top's ranges is fused as the
    floor's; their changes carry z up the climb (on the barometer alone, as the filter
    before this one had it, z was within 0.2 m, the gate; now within 0.05 m at the top of
    the climb, measured 0.001-0.006 over seeds 3-5), and the floor's ranges, when the ray
    is off the top again, put it right."""
    rng = np.random.default_rng(3)
    f = altitude_filter(None, 1.1, sonar_offset=0.0)
    fused = 0
    for k in range(250):                 # 3 s at 1.1 m, a climb to 1.6 m at 1 m/s on the top
        t = 0.1 * k
        z = min(1.6, 1.1 + max(0.0, t - 3.0))
        f.baro(t, z + 1.7 + rng.normal(0, 0.1))
        took = f.sonar(t + 0.05, z - (0.4 if t >= 3.0 else 0.0) + rng.normal(0, 0.005))
        fused += took and t >= 3.0
    assert fused == 0 and f.on_top and f.edges == 1
    assert abs(f.z - 1.6) < 0.05, f.z
    for k in range(250, 260):            # the ray off the top: the floor again
        f.baro(0.1 * k, 1.6 + 1.7 + rng.normal(0, 0.1))
        f.sonar(0.1 * k + 0.05, 1.6 + rng.normal(0, 0.005))
    assert not f.on_top and abs(f.z - 1.6) < 0.03, f.z


def _descent(t, t0=3.0, z0=2.7, z1=1.6, v=1.0, a=2.0):
    """z (m) at ``t`` (s) of a descent from ``z0`` to ``z1`` starting at ``t0``: its speed
    ramped at ``a`` (m/s²) to ``v`` (m/s), held, ramped down (as a velocity loop does)."""
    tr = v / a
    tc = (z0 - z1 - v * tr) / v
    s = t - t0
    if s <= 0:
        return z0
    if s < tr:
        return z0 - 0.5 * a * s * s
    if s < tr + tc:
        return z0 - 0.5 * a * tr * tr - v * (s - tr)
    if s < 2 * tr + tc:
        u = s - tr - tc
        return z0 - 0.5 * a * tr * tr - v * tc - v * u + 0.5 * a * u * u
    return z1


@pytest.mark.parametrize('seed', [7, 8, 9])
def test_altitude_a_descent_over_the_target_is_followed(seed):
    """The search test's failure after that one (2 runs of 3): the tracker, once it had
    found the target, descended from 2.7 m to 1.6 m over it, its sonar on the target's top;
    the top's ranges not fused, z on the barometer alone stayed 0.5-0.8 m high and the
    tracker fell to 1.0 m (here: 0.70-0.71 m). Now z moves on at the vertical rate of the
    ranges, and on the top by each range's change: within 0.2 m through the descent at 1
    m/s with a range missed on the way (measured 0.107-0.129 over the three seeds), and the
    ray's edges as the target drives from under it and back do not move it."""
    rng = np.random.default_rng(seed)
    f = altitude_filter(None, 2.7, sonar_offset=0.0)
    errors = []
    for k in range(120):                 # 3 s at 2.7 m, down to 1.6 m at 1 m/s, then hold
        t = 0.1 * k
        top = 0.4 if 2.5 <= t < 7.0 or 8.0 <= t else 0.0      # the target under the ray
        f.baro(t, _descent(t) + 1.7 + rng.normal(0, 0.1))
        f.sonar(t + 0.05, float('inf') if k == 35 else
                _descent(t + 0.05) - top + rng.normal(0, 0.005))
        errors.append(abs(f.z - _descent(t + 0.05)))
    assert max(errors[20:]) < 0.2, max(errors[20:])
    assert f.edges == 2 and f.on_top and abs(f.z - 1.6) < 0.05, (f.edges, f.z)


def test_altitude_a_fast_descent_is_no_edge():
    """A descent that speeds up at 2 m/s² to 2 m/s (0.2 m between two ranges, more than
    an edge's 0.15 m): each range is judged off the vehicle's vertical rate from the
    ranges before, so no range is an edge onto a top, and z follows within 0.1 m (measured
    0.066; judged on the range's change alone, the ranges past 1.5 m/s are edges, each
    taken for a higher top, and z falls behind the descent)."""
    rng = np.random.default_rng(8)
    f = altitude_filter(None, 2.9, sonar_offset=0.0)
    errors = []
    for k in range(60):                  # 2 s at 2.9 m, then down at up to 2 m/s to 1.0 m
        t = 0.1 * k
        s = max(0.0, t - 2.0)
        z = max(1.0, 2.9 - (s * s if s < 1.0 else 1.0 + 2.0 * (s - 1.0)))
        f.baro(t, z + 1.7 + rng.normal(0, 0.1))
        f.sonar(t + 0.05, z + rng.normal(0, 0.005))
        errors.append(abs(f.z - z))
    assert f.edges == 0 and not f.on_top and max(errors) < 0.1, (f.edges, max(errors))


def test_altitude_a_descent_that_starts_unseen_is_caught_up():
    """The vehicle starts down at 1 m/s while three ranges are missed: the first range
    after them is 0.3 m below the estimate (it had no rate to move on at), beyond the fixed
    gate; the gate, grown with the time since the last fused range, takes it and the ones
    after, and z is within 0.1 m from 0.5 s into the descent (measured 0.039; with the gate
    fixed every range after was beyond it, and z 0.8 m off on the barometer alone)."""
    rng = np.random.default_rng(11)
    f = altitude_filter(None, 2.7, sonar_offset=0.0)
    errors = []
    for k in range(80):
        t = 0.1 * k
        f.baro(t, max(1.6, 2.7 - max(0.0, t - 3.0)) + 1.7 + rng.normal(0, 0.1))
        z = max(1.6, 2.7 - max(0.0, t + 0.05 - 3.0))
        if k not in (29, 30, 31):                    # ranges missed as it starts
            f.sonar(t + 0.05, z + rng.normal(0, 0.005))
        if t > 3.5:
            errors.append(abs(f.z - z))
    assert max(errors) < 0.1, max(errors)


def test_altitude_after_a_gap_the_gate_alone_decides():
    """A range 0.4 m short after 1 s without one may be the vehicle's own motion: no edge;
    the gate drops it, and a range that fits is fused."""
    rng = np.random.default_rng(5)
    f = altitude_filter(None, 2.7, sonar_offset=0.0)
    for k in range(20):
        f.baro(0.1 * k, 2.7 + 1.7 + rng.normal(0, 0.1))
        f.sonar(0.1 * k + 0.05, 2.7 + rng.normal(0, 0.005))
    for k in range(20, 40):                          # the sonar out of range for 2 s
        f.baro(0.1 * k, 2.7 + 1.7 + rng.normal(0, 0.1))
    assert not f.sonar(4.05, 2.3) and f.edges == 0 and not f.on_top
    assert f.sonar(4.15, 2.69)


def test_altitude_a_descent_that_misses_a_range_is_followed():
    """At 1 m/s a range 0.2 s after the last is 0.2 m shorter: no edge (the vehicle moved
    it), and the gate has grown with the time since, so the estimate's lag (0.06 m at 1
    m/s, 0.16 m just after a missed range) never passes it: within 0.2 m all along. With a
    fixed edge of 0.15 m the missed range was an edge, and on the barometer alone the
    estimate fell 0.75 m behind."""
    rng = np.random.default_rng(6)
    f = altitude_filter(None, 2.7, sonar_offset=0.0)
    errors = []
    for k in range(60):                  # 3 s at 2.7 m, then down to 1.6 m at 1 m/s
        t = 0.1 * k
        z = max(1.6, 2.7 - max(0.0, t - 3.0))
        f.baro(t, z + 1.7 + rng.normal(0, 0.1))
        f.sonar(t + 0.05, float('inf') if k in (33, 37) else z + rng.normal(0, 0.005))
        errors.append(abs(f.z - z))
    assert max(errors[30:]) < 0.2 and f.edges == 0 and not f.on_top, max(errors[30:])


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_altitude_a_top_after_a_top_is_no_floor(seed):
    """The occluders world's figure 8 (4 runs of 4): from a tracker holding 2.7 m the
    sonar's cone saw a shelf's edge (1 m up), then the target's top (0.4 m), the edge
    again, the floor between the target's parts. Off the edge onto the target's top is a
    jump up, not back to the floor, and the top's ranges sat 0.33 m below the estimate: the
    gate, grown with the time since the last fused range, took the third (z 0.35-0.5 m low
    for 3-8 s; here 2-6 of the top's ranges fused, z 0.39-0.41 m off). Now it grows by what
    the estimate may have missed (the time no range came), and ranges that came off it
    are a surface: none fused, z within 0.08 m (measured 0.042: the
    slow climb, below the rate's deadband, is the barometer's while on the tops)."""
    rng = np.random.default_rng(seed)
    f = altitude_filter(None, 2.7, sonar_offset=0.0)
    under = [0.0] * 20 + [1.0] * 4 + [0.4] * 3 + [1.0] * 2 + [0.4, 0.0, 0.4, 0.0, 1.0,
                                                             0.4, 0.4, 0.4, 0.4] + [0.0] * 10
    errors, fused_tops = [], 0
    for k, top in enumerate(under):
        t = 0.1 * k
        z = 2.7 + 0.05 * t                   # climbing slowly, as the tracker did
        f.baro(t, z + 1.7 + rng.normal(0, 0.1))
        fused_tops += f.sonar(t + 0.05, z + 0.05 * 0.05 - top + rng.normal(0, 0.01)) and \
            top > 0
        errors.append(abs(f.z - (z + 0.0025)))
    assert fused_tops == 0 and max(errors) < 0.08, (fused_tops, max(errors))
