"""pose_fusion's core: a 2D pose made full by the altitude filter and the IMU; the
testbed's 2D SLAM stand-in; the occupancy grid; a world's interior (the geofence)."""
import math

import numpy as np
import pytest

from vision_tracking.config import ConfigError
from vision_tracking.estimation.grid import OccupancyGrid
from vision_tracking.estimation.pose_fusion import PoseFusion
from vision_tracking.geometry import rpy_to_quat
from vision_tracking.sim.slam_stand_in import SlamStandIn
from vision_tracking.sim.world import load_world, parse_world



def fed(z=2.0, baro_bias=5.0, n=12, roll=0.05, pitch=-0.03):
    """A PoseFusion at ``z`` with ``n`` barometer readings (bias ``baro_bias``) and IMU
    samples every 10 ms over the first second."""
    f = PoseFusion(initial_z=z)
    for i in range(n):
        f.baro(0.1 * i, z + baro_bias)
    for i in range(101):
        f.imu(0.01 * i, rpy_to_quat(roll, pitch, 0.7), 1e-4)
    return f


def one(fused):
    assert len(fused) == 1, fused
    return fused[0]


def test_a_2d_pose_gets_the_altitude_and_the_attitude_at_its_stamp():
    f = fed()
    # hector_mapping's 2D pose: z = 0, level; its yaw kept, its z and tilt ignored
    out = one(f.pose2d(0.5, (1.0, -2.0, 0.0), rpy_to_quat(0.0, 0.0, 1.2)))
    assert out.ok, out.reason
    assert out.xyz[:2] == (1.0, -2.0)
    assert out.xyz[2] == pytest.approx(2.0, abs=0.01)      # the filter's, not the 2D pose's 0
    assert out.rpy == pytest.approx((0.05, -0.03, 1.2), abs=1e-6)
    C = np.array(out.cov).reshape(6, 6)
    assert C[0, 0] == C[1, 1] == pytest.approx(1e-4) and C[2, 2] < 0.01 and C[3, 3] == 1e-4


def test_a_sonar_is_fused_within_its_own_range_limits_only():
    """Another sonar than the testbed's (a MaxBotix: 0.2-7.6 m): fused at 5 m, where the
    testbed's 3 m one would not reach; a reading at its min_range or max_range (what an
    out-of-range echo reports) or outside them is not."""
    f = fed(z=5.0)
    level = math.cos(0.05) * math.cos(-0.03)
    r = (5.0 - 0.07) / level                        # the sonar sits 7 cm above the base
    assert f.sonar(1.0, r, 0.2, 7.6)
    assert f.alt.x[0] == pytest.approx(5.0, abs=0.01)
    # a short sonar (0.02-2.0 m) at 2.05 m: its max_range echo, 2.0 m, would be consistent
    # with the estimate (within the gate) and pull it 2 cm down; it is not taken
    g = fed(z=2.05)
    for r, lo, hi in ((2.0, 0.02, 2.0), (2.5, 0.02, 2.0), (0.02, 0.02, 2.0),
                      (float('inf'), 0.02, 2.0), (float('nan'), 0.02, 2.0)):
        assert not g.sonar(1.0, r, lo, hi), r
    assert g.sonar(1.0, (2.05 - 0.07) / level, 0.02, 2.1)


def test_the_barometer_climb_moves_z_and_poseupdate_sets_the_covariance():
    f = fed(z=2.0, baro_bias=5.0)
    for i in range(12, 40):
        f.baro(0.1 * i, 2.5 + 5.0)          # climbed 0.5 m
    assert f.covariance(3.9, [0.04 if i in (0, 7) else 0.01 if i == 35 else 0.0
                              for i in range(36)])
    for i in range(101, 400):
        f.imu(0.01 * i, rpy_to_quat(0.0, 0.0, 0.0), 1e-4)
    out = one(f.pose2d(3.95, (0.0, 0.0, 0.0), (0, 0, 0, 1)))
    assert out.ok and 2.2 < out.xyz[2] < 2.55
    C = np.array(out.cov).reshape(6, 6)
    assert (C[0, 0], C[1, 1], C[5, 5]) == (0.04, 0.04, 0.01)
    assert not f.covariance(4.0, [float('nan')] * 36)
    assert not f.covariance(4.0, [-1.0] + [0.0] * 35)


def test_no_imu_near_the_stamp_is_not_ok_and_what_cannot_be_true_is_dropped():
    warned = []
    f = PoseFusion(initial_z=2.0, warn=warned.append, sync_depth=1)
    out = one(f.pose2d(0.1, (0.0, 0.0), (0, 0, 0, 1)))
    assert not out.ok and 'none yet' in out.reason
    f.imu(0.2, (0, 0, 0, 1), 1e-4)
    out = one(f.pose2d(0.5, (0.0, 0.0), (0, 0, 0, 1)))
    assert not out.ok and 'the nearest 0.30 s away' in out.reason
    assert f.pose2d(0.25, (0.0, 0.0), (0, 0, 0, 1)) == []      # before the last: dropped
    f.imu(0.6, (0, 0, 0, 1), 1e-4)
    assert one(f.pose2d(0.62, (0.0, 0.0), (0, 0, 0, 1))).ok
    n = f.count
    assert f.pose2d(0.7, (float('nan'), 0.0), (0, 0, 0, 1)) == []
    assert f.pose2d(0.7, (2000.0, 0.0), (0, 0, 0, 1)) == []
    assert f.pose2d(0.7, (0.0, 0.0), (0, 0, 0, 2.0)) == []
    assert f.count == n and len(warned) >= 3
    assert f.imu(0.7, (0, 0, 0, 3.0), 1e-4) is None


def test_a_2d_pose_waits_for_the_imu_at_its_stamp():
    """The 2D pose comes before the IMU sample of its stamp (the tracker pitching): it is
    fused once that sample is in, with the attitude interpolated at its stamp, not the
    sample 10 ms before."""
    f = PoseFusion(initial_z=2.0)
    for i in range(11):                                   # pitch at 1 rad/s, up to 0.10 s
        f.imu(0.01 * i, rpy_to_quat(0.0, 0.01 * i, 0.0), 1e-4)
    assert f.pose2d(0.105, (0.0, 0.0), (0, 0, 0, 1)) == []          # waits
    out = one(f.imu(0.11, rpy_to_quat(0.0, 0.11, 0.0), 1e-4))
    assert out.ok and out.rpy[1] == pytest.approx(0.105, abs=1e-6)    # not 0.10
    # the IMU stops: at most sync_depth 2D poses wait, the oldest then goes with the
    # nearest attitude (within max_attitude_age), and later ones are not ok
    assert f.pose2d(0.13, (0.0, 0.0), (0, 0, 0, 1)) == []
    assert f.pose2d(0.15, (0.0, 0.0), (0, 0, 0, 1)) == []
    out = one(f.pose2d(0.17, (0.0, 0.0), (0, 0, 0, 1)))
    assert out.stamp == 0.13 and out.ok and out.rpy[1] == pytest.approx(0.11)
    assert [o.stamp for o in f.pose2d(0.3, (0.0, 0.0), (0, 0, 0, 1))] == [0.15]
    late = f.pose2d(0.32, (0.0, 0.0), (0, 0, 0, 1))
    assert [(o.stamp, o.ok) for o in late] == [(0.17, True)]
    late = f.pose2d(0.34, (0.0, 0.0), (0, 0, 0, 1))
    assert [(o.stamp, o.ok) for o in late] == [(0.3, False)]


def test_a_stale_2d_pose_is_localization_lost():
    f = fed()
    assert f.status(0.0) == (False, 'no 2D pose yet')
    one(f.pose2d(0.5, (0.0, 0.0), (0, 0, 0, 1)))
    assert f.status(0.7)[0]
    ok, why = f.status(0.81)
    assert not ok and 'no 2D pose for 0.31 s' in why


def test_time_going_back_resets():
    f = fed()
    assert one(f.pose2d(0.9, (0.0, 0.0), (0, 0, 0, 1))).ok
    out = one(f.pose2d(0.1, (0.0, 0.0), (0, 0, 0, 1)))
    assert not out.ok                            # the IMU history went with the reset
    assert f.alt.x is None                       # the altitude filter starts again


def test_the_stand_in_publishes_at_its_rate_with_its_seeded_errors():
    a, b = SlamStandIn(seed=3), SlamStandIn(seed=3)
    out = [a.pose(0.0025 * i, 1.0, 2.0, 3.1) for i in range(400)]     # 400 Hz for 1 s
    got = [o for o in out if o is not None]
    assert len(got) == 40
    assert got == [o for o in (b.pose(0.0025 * i, 1.0, 2.0, 3.1) for i in range(400))
                   if o is not None]
    xy = np.array([g[:2] for g in got])
    assert np.all(np.abs(xy - (1.0, 2.0)) < 0.06)
    # the jitter: pose to pose about sqrt(2) * 2 mm; the offset wanders slowly
    step = np.diff(xy, axis=0)
    assert 0.0015 < step.std() < 0.005
    assert all(-math.pi <= g[2] <= math.pi for g in got)
    # over a long run the offset's spread is drift_xy (1 cm), its steps small
    c = SlamStandIn(seed=1, xy_noise=0.0, yaw_noise=0.0)
    long = np.array([c.pose(0.025 * i, 0.0, 0.0, 0.0)[:2] for i in range(40 * 600)])
    assert 0.006 < long.std() < 0.014
    assert np.diff(long, axis=0).std() < 0.0015         # 1 cm * sqrt(2 * 0.025 / 5)
    # time going back (a bag looped): due at once
    assert a.pose(0.0, 1.0, 2.0, 0.0) is not None
    C = a.covariance()
    assert C[0] == C[7] == pytest.approx(0.002 ** 2 + 0.01 ** 2)
    assert C[35] == pytest.approx(0.001 ** 2 + 0.002 ** 2)


def test_the_grid_sees_walls_occupied_and_the_beams_free():
    g = OccupancyGrid(0.05, 10.0, (0.0, 0.0))
    ang = np.linspace(-math.pi, math.pi, 720, endpoint=False)
    # a 6 x 4 m room around the origin: each beam's end on a wall
    r = np.minimum(3.0 / np.maximum(np.abs(np.cos(ang)), 1e-9),
                   2.0 / np.maximum(np.abs(np.sin(ang)), 1e-9))
    pts = np.column_stack([r * np.cos(ang), r * np.sin(ang)])
    g.insert((0.0, 0.0), pts)
    v = g.values().reshape(g.n, g.n)
    cells = g.cells(pts)
    assert (v[cells[:, 1], cells[:, 0]] == 100).mean() > 0.95
    occ_rows, occ_cols = np.nonzero(v == 100)
    x = g.origin[0] + (occ_cols + 0.5) * g.resolution
    y = g.origin[1] + (occ_rows + 0.5) * g.resolution
    wall = np.minimum(np.abs(np.abs(x) - 3.0), np.abs(np.abs(y) - 2.0))
    assert wall.max() <= 2 * g.resolution
    inside = g.cells([[0.5, 0.5], [-2.5, 1.5], [2.0, -1.0]])
    assert all(v[c[1], c[0]] == 0 for c in inside)
    outside = g.cells([[4.0, 0.0], [0.0, 3.0]])
    assert all(v[c[1], c[0]] == -1 for c in outside)
    g.insert((0.0, 0.0), [[float('nan'), 0.0]])                 # refused whole
    assert g.inserts == 1
    g.reset()
    assert (g.values() == -1).all()


def test_a_subscriber_that_connects_late_gets_the_whole_grid_at_once():
    """The scan matcher's map (GridMaker, its node publishes every grid_period): keyframes
    made while nobody listened are in the grid a late subscriber gets in its first period
    (a hovering tracker makes no new keyframe that would send it), nothing is sent while
    nobody listens, and nothing again until the grid changes or somebody new comes."""
    from vision_tracking.estimation.grid import GridMaker
    g = GridMaker(0.05, 12.0, (0.0, 0.0))
    walls = {'east': [[3.0, y] for y in np.linspace(-1.0, 1.0, 41)],
             'north': [[x, 2.0] for x in np.linspace(-1.0, 1.0, 41)]}
    g.keyframe((0.0, 0.0, 0.0), np.array(walls['east']))
    assert not g.update(0, g.take())                         # nobody listens: not sent
    g.keyframe((0.0, 0.0, 0.3), np.array(walls['north']))
    assert not g.update(0, g.take())
    assert g.update(1, g.take())                             # late, no new keyframe: sent
    v = g.grid.values().reshape(g.grid.n, g.grid.n)
    for name, pts in walls.items():
        c = g.grid.cells(pts)
        assert (v[c[:, 1], c[:, 0]] == 100).mean() > 0.95, name
    assert not g.update(1, g.take())                         # unchanged: not again
    assert g.update(2, g.take())                             # a second subscriber: sent
    g.keyframe((0.0, 0.0, 0.0), np.array(walls['east']))
    assert g.update(2, g.take())                             # changed: sent


def test_a_worlds_interior_is_inside_its_outer_walls():
    for name in ('indoor', 'hall'):
        w = load_world('config/worlds/%s.yaml' % name)
        assert w.interior(0.2) == pytest.approx((-8.8, -2.0, 6.8, 7.6))
    box = {'center': [0, 0, 1], 'size': [0.2, 6.0, 2], 'yaw': 0.0}
    w = parse_world({'boxes': [
        dict(box, name='w', center=[-2.1, 0, 1]), dict(box, name='e', center=[2.1, 0, 1]),
        dict(box, name='s', center=[0, -3.1, 1], size=[4.4, 0.2, 2]),
        dict(box, name='n', center=[0, 3.1, 1], size=[4.4, 0.2, 2]),
        dict(box, name='pillar', center=[1.0, 1.0, 1], size=[0.3, 0.3, 2])]})
    assert w.interior(0.5) == pytest.approx((-1.5, -2.5, 1.5, 2.5))
    # the south and north walls run on past the east one (an edited world): the room is
    # still what the walls enclose around the seed
    w = parse_world({'boxes': [
        dict(box, name='w', center=[-2.1, 0, 1]), dict(box, name='e', center=[2.1, 0, 1]),
        dict(box, name='s', center=[2.0, -3.1, 1], size=[8.4, 0.2, 2]),
        dict(box, name='n', center=[2.0, 3.1, 1], size=[8.4, 0.2, 2])]})
    assert w.interior(0.5, seed=(0.0, 0.0)) == pytest.approx((-1.5, -2.5, 1.5, 2.5))
    assert parse_world({}).interior() == pytest.approx((-20, -20, 20, 20))
    with pytest.raises(ConfigError):
        w.interior(3.0, seed=(0.0, 0.0))
    with pytest.raises(ConfigError):                      # the seed inside a wall
        w.interior(0.5, seed=(2.1, 0.0))


def test_the_grid_does_not_see_free_behind_a_pillars_edge():
    """Beams on a pillar 1 m ahead, the next ones on a wall 4 m ahead: the corner between
    them (behind the pillar's edge, inside the pillar's shadow) is not seen free."""
    g = OccupancyGrid(0.05, 12.0, (0.0, 0.0))
    ang = np.linspace(-0.5, 0.5, 201)
    pillar = np.abs(ang) < 0.1                        # a 0.2 m wide pillar at x = 1
    r = np.where(pillar, 1.0 / np.cos(ang), 4.0 / np.cos(ang))
    g.insert((0.0, 0.0), np.column_stack([r * np.cos(ang), r * np.sin(ang)]))
    v = g.values().reshape(g.n, g.n)

    def at(x, y):
        c = g.cells([[x, y]])[0]
        return v[c[1], c[0]]
    assert at(0.5, 0.0) == 0 and at(3.0, 0.8) == 0          # in front, beside: free
    assert at(1.0, 0.0) == 100 and at(4.0, 1.0) == 100      # the returns
    # the pillar's shadow, near its edge: unknown, not free
    assert all(at(x, 0.0) == -1 for x in (1.5, 2.5, 3.5))
    assert all(at(x, 0.09 * x) == -1 for x in (1.5, 2.5, 3.5))
