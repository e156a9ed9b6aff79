"""Metrics on hand-made trajectories with known answers."""
import math

import numpy as np
import pytest

from vision_tracking import evaluation as ev
from vision_tracking.evaluation import metrics
from vision_tracking.control.states import FollowerState as S


def _traj(xy, t0=0.0, dt=0.1, z=0.0):
    xy = np.asarray(xy, dtype=float)
    t = t0 + dt * np.arange(len(xy))
    return np.column_stack([t, xy, np.full(len(xy), z)])


def test_point_to_polyline():
    line = [[0, 0], [10, 0]]
    d = ev.point_to_polyline([[5, 3], [-4, 3], [12, 0], [3, 0]], line)
    assert d == pytest.approx([3.0, 5.0, 2.0, 0.0])


def test_path_rmse_with_offset():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], float)
    # the tracker flies the same square 0.05 m outside it everywhere, shifted by (2, 3)
    s = np.linspace(0, 1, 50)
    outer = np.concatenate([np.column_stack([s, -0.05 + 0 * s]),
                            np.column_stack([1.05 + 0 * s, s]),
                            np.column_stack([1 - s, 1.05 + 0 * s]),
                            np.column_stack([-0.05 + 0 * s, 1 - s])])
    # (the resampled path: within sqrt(d^2 + (0.5 mm)^2) - d = 2.5 um of it at 5 cm)
    assert ev.path_rmse(outer + [2, 3], square, offset=(2, 3)) == pytest.approx(0.05, abs=1e-5)
    assert ev.path_rmse(outer, square) == pytest.approx(0.05, abs=1e-5)


def test_tracking_rmse_time_aligned():
    t = np.arange(0, 10, 0.1)
    target = np.column_stack([t, 0.5 * t, 0 * t, 0 * t])
    tracker = np.column_stack([t, 0.5 * t - 0.1, 0 * t + 0.0, 0 * t + 2.7])   # 0.1 m behind
    assert ev.tracking_rmse(tracker, target, t_from=1.0) == pytest.approx(0.1)
    # the same path, 1 s late: geometric distance 0 but time-aligned error 0.5 m
    late = np.column_stack([t, 0.5 * (t - 1), 0 * t, 0 * t])
    assert ev.tracking_rmse(late, target, t_from=2.0) == pytest.approx(0.5)
    assert ev.path_rmse(late[20:, 1:3], target[:, 1:3]) == pytest.approx(0.0, abs=1e-9)


def test_matched_error():
    t = np.arange(0, 5, 0.01)
    truth = np.column_stack([t, np.cos(t), np.sin(t), 0 * t])
    est = truth[::5].copy()
    est[:, 1] += 0.03
    est[:, 2] -= 0.04
    assert ev.matched_error(est, truth) == pytest.approx(0.05, abs=1e-9)


def test_files(tmp_path):
    traj = _traj([[1, 2], [3, 4]], z=2.5)
    ev.write_tum(str(tmp_path / 'a.tum'), traj)
    rows = [line.split() for line in open(tmp_path / 'a.tum')]
    assert len(rows) == 2 and len(rows[0]) == 8 and float(rows[1][1]) == 3.0
    ev.save_metrics(str(tmp_path / 'm.json'), {'a': 1.0, 'b': float('nan')})
    import json
    assert json.load(open(tmp_path / 'm.json')) == {'a': 1.0, 'b': None}
    table = ev.summary_table({'mode': 'paper', 'path_rmse_m': 0.0312})
    assert 'path_rmse_m' in table and '0.0312' in table


# -- evaluate(): the metrics of whole runs, on hand-made series with known answers ------
def _rect_path(n=400, t0=2.0, speed=0.5, center=(0.0, 0.0), size=(2.0, 1.6)):
    """The target's rectangle (N, 4) walked at ``speed`` from ``t0`` (its lap)."""
    w, h = size
    corners = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2],
                        [-w / 2, -h / 2]]) + center
    seg = np.linalg.norm(np.diff(corners, axis=0), axis=1)
    s = np.linspace(0, seg.sum(), n)
    cum = np.concatenate([[0], np.cumsum(seg)])
    xy = np.stack([np.interp(s, cum, corners[:, k]) for k in (0, 1)], axis=1)
    return np.column_stack([t0 + s / speed, xy, np.full(n, 0.3)])


def _paper_series(tracker_xy_of, offset=(0.3, -0.4)):
    """A paper run: the target flies its lap (t 2..16.4 s) while the tracker holds at the
    start (its first point + offset); then the tracker follows from t 20 s on, at the
    positions ``tracker_xy_of(lap_xy)`` gives (M, 2); waypoints are 23 frames of the lap."""
    lap = _rect_path()
    run = (lap[0, 0], lap[-1, 0])
    start = lap[0, 1:3] + offset
    hold = np.column_stack([np.arange(0, 20, 0.1), np.tile(start, (200, 1)),
                            np.full(200, 2.7)])
    fly_xy = np.asarray(tracker_xy_of(lap[:, 1:3] + offset))
    fly = np.column_stack([20 + 0.05 * np.arange(len(fly_xy)), fly_xy,
                           np.full(len(fly_xy), 2.7)])
    tracker = np.vstack([hold, fly])
    idx = np.round(np.linspace(0, len(lap) - 1, 23)).astype(int)
    wp = np.column_stack([lap[idx, 1:3] + offset, np.full(23, 2.7)])
    follow = (20.0, fly[-1, 0])
    return ev.Series(tracker=tracker, target=np.vstack([lap[:1] * [0, 1, 1, 1], lap]),
                     estimate=tracker, target_estimates=lap, waypoints=wp, reached=22,
                     follow=follow, run=run, end=follow[1] + 1.0)


def test_paper_a_correct_tracker_passes():
    m = ev.evaluate(_paper_series(lambda xy: xy + 0.02), mode='paper')
    assert m['success'], m
    assert m['path_rmse_m'] == pytest.approx(0.02, abs=0.001)   # 2 cm off each side
    assert m['path_coverage'] == 1.0
    assert m['waypoints_reached_truth'] == 22 == m['waypoints_total']
    assert m['initial_offset_m'] == pytest.approx([0.3, -0.4])


def test_paper_a_static_tracker_fails():
    """It never moves from its start, which lies on the shifted path: the one-way error
    is 0, the other way and the coverage see it."""
    m = ev.evaluate(_paper_series(lambda xy: np.tile(xy[0], (len(xy), 1))), mode='paper')
    assert m['path_rmse_tracker_to_target_m'] == pytest.approx(0.0, abs=1e-9)
    assert m['path_rmse_target_to_tracker_m'] > 0.8
    assert m['path_coverage'] < 0.05 and m['waypoints_reached_truth'] == 0
    assert not m['success']


def test_paper_a_tracker_that_flies_one_side_only_fails():
    m = ev.evaluate(_paper_series(lambda xy: xy[:len(xy) * 2 // 7]), mode='paper')
    assert m['path_rmse_tracker_to_target_m'] < 1e-6
    assert m['path_rmse_m'] > 0.4 and m['path_coverage'] < 0.35
    assert 0 < m['waypoints_reached_truth'] < 22 and not m['success']


def test_paper_identical_frames_all_reached_by_the_follower_fail():
    """A detector locked on a static blob: 23 identical frames the follower "reaches" at
    once; the run is judged on ground truth and on the target's path."""
    s = _paper_series(lambda xy: np.tile(xy[0], (40, 1)))
    s.waypoints = np.tile(s.waypoints[:1], (23, 1))
    m = ev.evaluate(s, mode='paper')
    assert m['waypoints_reached'] == 22 and m['waypoints_reached_truth'] == 22
    assert m['path_coverage'] < 0.05 and not m['success']


def _live_series(tracker_of, t_det=0.2):
    """A live run: the target flies its lap from t 2 s; the tracker's positions at the
    target's sample times are ``tracker_of(t, target_xy)``; detections from ``t_det``."""
    lap = _rect_path()
    t = np.arange(0.0, lap[-1, 0] + 1.0, 0.05)
    still = np.array([[0.0, lap[0, 1], lap[0, 2], 0.3]])
    target = np.vstack([still, lap])
    txy = ev.interpolate(target, t)[:, :2]
    trk_xy = np.array([tracker_of(ti, p) for ti, p in zip(t, txy)])
    tracker = np.column_stack([t, trk_xy, np.full(len(t), 2.7)])
    det = t >= t_det
    tpos = np.column_stack([t[det], txy[det], np.full(det.sum(), 0.3)])
    return ev.Series(tracker=tracker, target=target, estimate=tracker,
                     target_estimates=tpos, run=(lap[0, 0], lap[-1, 0]), end=t[-1])


def test_live_a_correct_tracker_passes():
    start = np.array([-1.0, -1.8])              # 1.1 m from the target's start

    def tracker(t, p):                          # closes in over 1.5 s, then 3 cm behind
        return start + (p - start) * (t / 1.5) if t < 1.5 else p + [0.03, 0.0]
    m = ev.evaluate(_live_series(tracker), mode='live')
    assert m['success'], m
    # |e| < 0.25 at 1.16 s, before the target moves (2 s): no delay from its start
    assert m['acquisition_s'] == pytest.approx(1.15, abs=0.06)
    assert m['acquisition_delay_s'] == 0.0
    assert m['tracking_rmse_m'] == pytest.approx(0.03, abs=1e-6)
    assert m['tracked_fraction'] == 1.0 and m['approach_rmse_m'] > 0.2
    assert m['lost_s'] == 0.0


def test_live_acquisition_delay_counts_from_the_targets_start_and_lost_s_the_gaps():
    start = np.array([-1.0, -1.8])

    def slow(t, p):                             # closes in over 4 s: acquired at ~3.1 s
        return start + (p - start) * (t / 4.0) if t < 4.0 else p
    series = _live_series(slow)
    m = ev.evaluate(series, mode='live')
    assert m['acquired'] and m['acquisition_delay_s'] == pytest.approx(1.1, abs=0.15)
    # no target estimates after 5.95 s until 8.05 s: lost for 2.1 s
    keep = (series.target_estimates[:, 0] < 6.0) | (series.target_estimates[:, 0] > 8.0)
    series.target_estimates = series.target_estimates[keep]
    assert ev.evaluate(series, mode='live')['lost_s'] == pytest.approx(2.1, abs=1e-6)
    # acquired only after max_acquisition_delay (5 s) from the target's start: not acquired
    late = ev.evaluate(_live_series(lambda t, p: start + (p - start) * (t / 12.0)
                                    if t < 12.0 else p), mode='live')
    assert late['acquisition_delay_s'] > 5.0 and not late['acquired'] and not late['success']


def test_live_a_tracker_that_closes_in_only_at_the_end_fails():
    """0.5 m behind for the whole lap, on the target only in the last second: it used to
    score 0.05 from its "acquisition"."""
    t_end = _rect_path()[-1, 0]
    m = ev.evaluate(_live_series(lambda t, p: p if t > t_end - 1.0 else p + [0.5, 0.0]),
                    mode='live')
    assert m['acquisition_delay_s'] > 10 and not m['acquired']
    assert m['tracking_rmse_m'] > 0.4 and m['tracked_fraction'] < 0.15
    assert not m['success']


def test_live_a_run_that_never_acquires_fails_with_metrics_that_say_so():
    m = ev.evaluate(_live_series(lambda t, p: np.array([-1.0, -1.8])), mode='live')
    assert not m['acquired'] and not m['success']
    assert m['tracked_fraction'] == 0.0 and m['tracking_rmse_m'] > 0.5
    assert math.isnan(m['acquisition_delay_s'])
    none = ev.evaluate(_live_series(lambda t, p: np.array([-1.0, -1.8]), t_det=1e9),
                       mode='live')                       # not even a detection
    assert none['target_detections'] == 0 and not none['success']
    assert none['tracking_rmse_m'] > 0.5 and none['tracked_fraction'] == 0.0


def test_live_a_static_tracker_fails():
    m = ev.evaluate(_live_series(lambda t, p: np.array([0.9, -0.8])), mode='live')
    assert not m['success'] and m['tracking_rmse_m'] > 0.5 and m['path_coverage'] < 0.2


def test_run_windows():
    w = ev.RunWindows('paper', settle=1.0, max_duration=100.0)
    w.driver_state('waiting', 0.0)
    w.driver_state('running', 2.0)
    w.follower_state(S.CAPTURING, 0.0)
    w.driver_state('done', 16.0)
    assert w.run == [2.0, 16.0] and w.end_at is None and not w.over(50.0)
    w.follower_state(S.FOLLOWING, 17.0)
    w.follower_state(S.HOLDING, 18.0)
    w.follower_state(S.FOLLOWING, 19.0)                    # a second start: the first kept
    w.follower_state(S.DONE, 60.0)
    assert w.follow == [17.0, 60.0] and w.end_at == 61.0
    assert not w.over(60.5) and w.over(61.0) and not w.timed_out(61.0)
    live = ev.RunWindows('live', settle=1.0, max_duration=30.0)
    live.driver_state('running', 2.0)
    live.driver_state('done', 20.0)
    assert live.end_at == 21.0 and live.over(21.0)
    stuck = ev.RunWindows('live', 1.0, 30.0)
    assert not stuck.over(29.9) and stuck.over(30.0) and stuck.timed_out(30.0)


def test_paper_window_and_offset():
    """The tracker is judged over the follow window, against the target's path shifted by
    the tracker's position minus the target's at the start of the target's run."""
    s = _paper_series(lambda xy: xy)
    m = ev.evaluate(s, mode='paper')
    assert m['path_rmse_m'] < 1e-6 and m['success']
    late = _paper_series(lambda xy: xy)
    late.follow = (late.follow[0] + 5.0, late.follow[1])    # a window that starts late
    m2 = ev.evaluate(late, mode='paper')
    assert m2['path_coverage'] < 0.8 and not m2['success']
    moved = _paper_series(lambda xy: xy)
    moved.run = (moved.run[0] + 3.0, moved.run[1])          # the offset taken mid-lap
    m3 = ev.evaluate(moved, mode='paper')
    assert m3['initial_offset_m'] != pytest.approx([0.3, -0.4], abs=0.1)
    assert not m3['success']


def test_point_to_polyline_spacing():
    """A coarser resampling is within its own bound: half its spacing."""
    rng = np.random.default_rng(0)
    pts = rng.uniform(-3, 3, (3000, 2))
    line = np.cumsum(rng.normal(0, 0.05, (5000, 2)), axis=0)
    a = ev.point_to_polyline(pts, line)
    b = ev.point_to_polyline(pts, line, spacing=0.02)
    assert np.all(b >= a - 0.0005) and np.all(b <= a + 0.01 + 1e-9)


def test_live_a_tracker_that_loses_the_target_mid_run_fails():
    """On the target but 0.4 m off for 4 s in the middle of the lap: the whole run counts,
    not just its end."""
    start = np.array([-1.0, -1.8])

    def tracker(t, p):
        if t < 1.5:
            return start + (p - start) * (t / 1.5)
        return p + [0.4, 0.0] if 6.0 <= t <= 10.0 else p + [0.03, 0.0]
    m = ev.evaluate(_live_series(tracker), mode='live')
    assert m['acquired'] and m['tracking_rmse_m'] > 0.2
    assert 0.6 < m['tracked_fraction'] < 0.8 and not m['success']


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_the_indexed_path_distance_is_within_half_a_millimetre_of_the_exact_one(seed):
    """point_to_polyline (a resampled path in a k-d tree) against every point-segment
    pair: random walks at 100 Hz with a few long jumps and stops (repeated points), forty
    laps of one loop, and points near and far."""
    rng = np.random.default_rng(seed)
    steps = rng.normal(0, 0.005, (3000, 2))
    steps[rng.integers(0, 3000, 5)] *= 400            # a few segments of about 2 m
    steps[1000:1300] = 0.0                           # hovering: zero-length segments
    line = np.cumsum(steps, axis=0)
    if seed == 2:                                    # forty laps of the same loop
        u = np.linspace(0, 80 * np.pi, 8000)
        line = np.stack([np.cos(u), np.sin(u)], axis=1) + rng.normal(0, 0.003, (8000, 2))
    pts = np.concatenate([line[::7] + rng.normal(0, 0.05, (len(line[::7]), 2)),
                          rng.uniform(line.min(0) - 3, line.max(0) + 3, (300, 2))])
    fast = ev.point_to_polyline(pts, line)
    A, B = line[:-1], line[1:]
    AB = B - A
    brute = metrics._brute_point_to_polyline(pts, A, AB, np.maximum((AB * AB).sum(1), 1e-18))
    # never below the exact distance, at most half the resampling spacing over it
    assert np.all(fast >= brute - 1e-12)
    assert np.all(fast <= np.sqrt(brute ** 2 + (metrics.PATH_SPACING / 2) ** 2) + 1e-12)



def test_altitude_errors_against_the_starting_altitude_over_the_run():
    t = np.arange(0.0, 10.0, 0.1)
    z = np.full_like(t, 2.0)
    z[(t >= 4.0) & (t < 5.0)] = 2.3              # a 0.3 m bump for 1 s of the run
    z[t < 1.0] = 2.6                             # before the run: not counted
    z[0] = 2.0                                   # the start
    trk = np.stack([t, 0 * t, 0 * t, z], 1)
    e = metrics.altitude_errors(trk, 1.0, 9.0)
    assert e['altitude_error_max_m'] == pytest.approx(0.3)
    n = np.sum((t >= 1.0) & (t <= 9.0))
    assert e['altitude_rmse_m'] == pytest.approx(math.sqrt(10 * 0.09 / n))
    assert math.isnan(metrics.altitude_errors(trk, 20.0, 30.0)['altitude_rmse_m'])
    m = ev.evaluate(ev.Series(tracker=trk, target=trk, run=(1.0, 9.0), end=10.0), mode='live')
    assert m['altitude_error_max_m'] == pytest.approx(0.3)


def test_waypoints_count_only_in_order():
    wp = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    # A, then C, then back to B: B comes after A, C not after B
    path = np.vstack([np.linspace([0.0, 0.0], [2.0, 0.0], 41),
                      np.linspace([2.0, 0.0], [1.0, 0.0], 21)])
    path[10:30, 1] += 0.5                        # B not passed on the way out
    assert metrics.waypoints_reached(path, wp, 0.1) == 2
    assert metrics.waypoints_reached(path[::-1], wp, 0.1) == 1   # B, C, then A last
    assert metrics.waypoints_reached(np.linspace([0.0, 0.0], [2.0, 0.0], 41), wp, 0.1) == 3


def test_live_tracking_counts_from_the_acquisition_after_the_target_starts():
    """Acquired 1.1 s after the target started (within max_acquisition_delay): the approach
    until then is approach_rmse_m, not tracking_rmse_m (3 cm behind from then on)."""
    start = np.array([-1.0, -1.8])

    def slow(t, p):
        return start + (p - start) * (t / 4.0) if t < 4.0 else p + [0.03, 0.0]
    m = ev.evaluate(_live_series(slow), mode='live')
    assert m['acquired'] and m['acquisition_delay_s'] > 0.8
    assert m['approach_rmse_m'] > 0.2
    # from the acquisition: within 0.25 m on its way in, then 3 cm behind
    assert m['tracking_rmse_m'] < 0.06


def test_live_success_needs_the_tracked_fraction():
    """Acquired late but allowed to (max_acquisition_delay 20 s): tracking from then on is
    good, but the tracker was near the target for only half of the run: no success."""
    start = np.array([-1.0, -1.8])
    t_half = 0.5 * _rect_path()[-1, 0]

    def late(t, p):
        return start + (p - start) * (t / t_half) if t < t_half else p + [0.03, 0.0]
    m = ev.evaluate(_live_series(late), mode='live', max_acquisition_delay=20.0)
    assert m['acquired'] and m['tracking_rmse_m'] < 0.06
    assert m['tracked_fraction'] < 0.7
    assert not m['success']


def test_paper_success_needs_the_followers_own_count():
    """The ground truth passed every waypoint, but the follower says it reached 21 of 22
    (it is still on its way, or it lost count): no success."""
    s = _paper_series(lambda xy: xy + 0.02)
    s.reached = 21
    m = ev.evaluate(s, mode='paper')
    assert m['waypoints_reached_truth'] == 22 and m['waypoints_reached'] == 21
    assert not m['success']


def test_the_recorder_keeps_series_in_flat_arrays_and_refuses_the_impossible():
    from vision_tracking.evaluation.recorder import Recorder
    r = Recorder(max_abs_position=100.0)
    assert r.check([1.0, 2.0, 3.0]) is None and 'farther' in r.check([0.0, 101.0, 0.0])
    assert r.distance('tracker') is None and r.last_stamp('tracker') == 0.0
    r.add('target', 1.0, (3.0, 4.0, 0.3), (0, 0, 0, 1))
    r.add('tracker', 1.5, (0.0, 0.0, 2.5), (0, 0, 0, 1))
    r.add('target_estimates', 1.6, (3.0, 3.0, 0.3))
    assert r.distance('tracker') == pytest.approx(5.0)
    assert r.distance('target_estimates') == pytest.approx(1.0)
    assert r.last_stamp('tracker') == 1.5 and r.counts()['target'] == 1
    rows, quats = r.arrays()
    assert rows['tracker'].tolist() == [[1.5, 0.0, 0.0, 2.5]]
    assert quats['target'].tolist() == [[0, 0, 0, 1]] and rows['estimate'].shape == (0, 4)


def test_the_recorder_counts_how_late_the_pipelines_outputs_come():
    """Lag = the clock at arrival - the stamp, per output stream, in fixed memory: the
    percentiles within a bin (1 ms) of numpy's, the maximum exact, early stamps as 0,
    ground truth not counted."""
    from vision_tracking.evaluation.recorder import Lags, Recorder
    rng = np.random.default_rng(3)
    lags = rng.gamma(2.0, 0.02, 5000)             # s: a long tail, like a starved node
    r = Recorder(max_abs_position=100.0)
    for i, lag in enumerate(lags):
        r.add('target_estimates', 0.05 * i, (0.0, 0.0, 0.3), now=0.05 * i + lag)
        r.add('tracker', 0.05 * i, (0.0, 0.0, 2.5), now=0.05 * i + 9.0)
    r.add('estimate', 1.0, (0.0, 0.0, 2.5), now=0.99)   # the clock behind the stamp
    figs = r.lags.figures()
    assert set(figs) == {'target_position', 'pose'}
    p50, p95, top = figs['target_position']
    assert abs(p50 - np.percentile(lags, 50)) < 1.5e-3
    assert abs(p95 - np.percentile(lags, 95)) < 1.5e-3
    assert top == pytest.approx(lags.max())
    assert figs['pose'] == (0.0, 0.0, 0.0)
    big = Lags(top=0.5)
    for lag in (0.1, 7.0, float('nan'), float('inf')):
        big.add('s', lag)
    assert big.figures()['s'][2] == 7.0 and big.hist['s'].sum() == 2
    assert len(big.hist['s']) == 501                 # fixed memory, whatever the run


def test_run_metrics_give_the_share_of_the_clock_held_and_the_lags():
    from vision_tracking.evaluation.recorder import Recorder
    import time
    r = Recorder(max_abs_position=100.0)
    r.add('target_estimates', 1.0, (0.0, 0.0, 0.3), now=1.2)
    m = r.run_metrics({'success': True}, time.time() - 10.0, 30.0, False,
                      {'sim_s': 30.0, 'wall_s': 10.0, 'held_s': 2.5})
    assert m['clock_held_share'] == pytest.approx(0.25)
    assert m['real_time_factor'] == pytest.approx(3.0, rel=0.01) and m['success']
    assert m['target_position_lag_max_s'] == pytest.approx(0.2)
    assert m['target_position_lag_p50_s'] == pytest.approx(0.2, abs=1e-3)
    off = r.run_metrics({'success': True}, None, 30.0, True, None)
    assert math.isnan(off['clock_held_share']) and not off['success'] and not off['completed']


def test_identity_counts_the_time_on_a_lookalike_and_the_switches():
    """A target along +x at 0.5 m/s and a look-alike along +y crossing its path at t = 4 s
    (x = 2): a tracker that follows the target to the crossing, then the look-alike for
    3 s, then the target again (it flew back: 2 switches, 3 s on the look-alike); a
    tracker that stays on the target: none. The closest approach is 0 (they cross)."""
    t = np.arange(0.0, 10.0, 0.01)
    target = np.column_stack([t, 0.5 * t, np.zeros_like(t), np.zeros_like(t)])
    other = np.column_stack([t, np.full_like(t, 2.0), 0.5 * (t - 4.0), np.zeros_like(t)])
    wrong = target.copy()
    on = (t >= 4.0) & (t < 7.0)
    wrong[on] = other[on]
    m = ev.identity(wrong, target, {'lookalike': other}, 0.25)
    assert m['lookalike_time_s'] == pytest.approx(3.0, abs=0.02)
    assert m['identity_switches'] == 2
    assert m['lookalike_min_distance_m'] == pytest.approx(0.0, abs=0.01)
    right = ev.identity(target, target, {'lookalike': other}, 0.25)
    assert right['lookalike_time_s'] < 0.6 and right['identity_switches'] == 0
    empty = ev.identity(target, target, {}, 0.25)
    assert empty['lookalike_time_s'] == 0.0 and empty['identity_switches'] == 0
    assert math.isnan(empty['lookalike_min_distance_m'])
    # in the run's metrics (live), from the recorded series
    s = ev.Series(tracker=wrong, target=target, estimate=wrong, target_estimates=target,
                  run=(0.0, 10.0), end=10.0, lookalikes={'lookalike': other})
    got = ev.evaluate(s, mode='live')
    assert got['identity_switches'] == 2 and got['lookalike_time_s'] == pytest.approx(3.0,
                                                                                     abs=0.02)
    assert 'identity_switches' not in ev.evaluate(ev.Series(
        tracker=wrong, target=target, estimate=wrong, target_estimates=target,
        run=(0.0, 10.0), end=10.0), mode='live')


def test_estimate_identity_counts_what_was_taken_for_the_target():
    """The crossing of the test above: estimates at 10 Hz on the target but for 4-7 s on the
    look-alike: 2 switches, 0.3 of them on it; all on the target: none, even though a
    tracker on the target passes within 0.25 m of the look-alike at the crossing (which
    identity counts); estimates off everyone keep the last."""
    t = np.arange(0.0, 10.0, 0.01)
    target = np.column_stack([t, 0.5 * t, np.zeros_like(t), np.zeros_like(t)])
    other = np.column_stack([t, np.full_like(t, 2.0), 0.5 * (t - 4.0), np.zeros_like(t)])
    est = target[::10].copy()
    on = (est[:, 0] >= 4.0) & (est[:, 0] < 7.0)
    est[on] = other[::10][on]
    m = ev.estimate_identity(est, target, {'lookalike': other}, 0.25)
    assert m['estimate_identity_switches'] == 2
    assert m['estimate_lookalike_share'] == pytest.approx(0.3, abs=0.011)
    right = ev.estimate_identity(target[::10], target, {'lookalike': other}, 0.25)
    assert right['estimate_identity_switches'] == 0, right
    off = est.copy()
    off[(est[:, 0] >= 7.0) & (est[:, 0] < 8.0), 2] += 5.0      # nobody, then the target
    assert ev.estimate_identity(off, target, {'lookalike': other},
                                0.25)['estimate_identity_switches'] == 2
    s = ev.Series(tracker=target, target=target, estimate=target, target_estimates=est,
                  run=(0.0, 10.0), end=10.0, lookalikes={'lookalike': other})
    assert ev.evaluate(s, mode='live')['estimate_identity_switches'] == 2


def test_lost_episodes_give_each_gap_and_the_time_back_on_the_target():
    """A target along +x at 0.5 m/s, estimates at 10 Hz but for two gaps (2-4 s, 6-7 s);
    the tracker on the target but for 4-4.8 s, when it is 1 m off (it flew on after the
    gap): the first episode's re-acquisition takes 0.8 s, the second none. A gap open at
    the end is never re-acquired."""
    t = np.arange(0.0, 10.0, 0.01)
    target = np.column_stack([t, 0.5 * t, np.zeros_like(t), np.zeros_like(t)])
    tracker = target.copy()
    off = (t >= 4.0) & (t < 4.8)
    tracker[off, 2] += 1.0
    stamps = np.arange(0.0, 10.0001, 0.1)
    stamps = stamps[~(((stamps > 2.0) & (stamps < 4.0)) | ((stamps > 6.0) & (stamps < 7.0)))]
    m = ev.lost_episodes(tracker, target, stamps, 0.0, 10.0, 0.5, 0.25)
    assert m['lost_episodes'] == 2 and m['reacquired_all']
    (s1, g1, r1), (s2, g2, r2) = m['lost_episodes_s']
    assert (s1, g1) == pytest.approx((2.0, 2.0), abs=1e-6)
    assert (s2, g2) == pytest.approx((6.0, 1.0), abs=1e-6)
    assert r1 == pytest.approx(0.8, abs=0.02) and r2 == 0.0
    assert m['lost_episode_max_s'] == pytest.approx(2.0, abs=1e-6)
    assert m['reacquisition_delay_max_s'] == pytest.approx(0.8, abs=0.02)
    assert m['reacquisition_delay_median_s'] == pytest.approx(0.4, abs=0.02)
    # the gap longer than the threshold only; none: no episode, NaN delays
    assert ev.lost_episodes(tracker, target, stamps, 0.0, 10.0, 2.5, 0.25)['lost_episodes'] == 0
    none = ev.lost_episodes(tracker, target, np.arange(0.0, 10.0001, 0.1), 0.0, 10.0, 0.5, 0.25)
    assert none['lost_episodes'] == 0 and math.isnan(none['reacquisition_delay_max_s'])
    # lost from 8 s to the end: counted, not re-acquired
    end = ev.lost_episodes(tracker, target, stamps[stamps <= 8.0], 0.0, 10.0, 0.5, 0.25)
    assert end['lost_episodes'] == 3 and not end['reacquired_all']
    assert end['lost_episodes_s'][-1][:2] == pytest.approx([8.0, 2.0], abs=1e-6)
    assert math.isnan(end['lost_episodes_s'][-1][2])
    # a tracker that never comes back after the first gap: its delay runs to the end
    gone = tracker.copy()
    gone[t >= 4.0, 2] += 1.0
    g = ev.lost_episodes(gone, target, stamps, 0.0, 10.0, 0.5, 0.25)
    assert not g['reacquired_all']
    assert g['reacquisition_delay_max_s'] == pytest.approx(6.0, abs=0.02)
    # in the run's metrics (live)
    s = ev.Series(tracker=tracker, target=target, estimate=tracker,
                  target_estimates=np.column_stack([stamps, 0.5 * stamps,
                                                    np.zeros((len(stamps), 2))]),
                  run=(0.0, 10.0), end=10.0)
    got = ev.evaluate(s, mode='live')
    assert got['lost_episodes'] == 2 and got['reacquisition_delay_max_s'] == pytest.approx(
        0.8, abs=0.02)


def test_command_delays_match_the_references_made_on_estimates():
    """References stamped with an estimate's stamp (capture) count, their arrival minus
    the stamp; those of the timer's ticks (stamped with their own time) do not."""
    est = np.arange(0.0, 5.0, 0.1)
    refs = [(s, s + 0.2 + 0.01 * (i % 3)) for i, s in enumerate(est)]
    refs += [(s + 0.05, s + 0.05) for s in est]          # ticks between estimates
    m = ev.command_delays(est, refs)
    assert m['commands_on_estimates'] == len(est)
    assert m['capture_to_command_p50_s'] == pytest.approx(0.21, abs=1e-6)
    assert m['capture_to_command_max_s'] == pytest.approx(0.22, abs=1e-6)
    assert m['capture_to_command_p95_s'] == pytest.approx(0.22, abs=1e-6)
    none = ev.command_delays(est, [])
    assert none['commands_on_estimates'] == 0 and math.isnan(none['capture_to_command_p50_s'])


def test_wind_met_from_the_simulators_report():
    from vision_tracking.sim.wind import Wind
    w = Wind(3.0, 0.0, 1.5, 2.0, np.random.default_rng(3))
    for _ in range(200000):                              # 2000 s at 100 Hz
        w.step(0.01)
    m = ev.wind_met(w.report())
    assert m['wind_mean_speed_mps'] == pytest.approx(3.0, abs=0.25)
    assert m['wind_gust_std_mps'] == pytest.approx(1.5, rel=0.15)
    assert m['wind_max_speed_mps'] > 3.0 + 1.5
    still = ev.wind_met(Wind(0.0, 0.0, 0.0, 2.0).report())
    assert still == {'wind_mean_speed_mps': 0.0, 'wind_gust_std_mps': 0.0,
                     'wind_max_speed_mps': 0.0}
    assert all(math.isnan(v) for v in ev.wind_met(None).values())


def test_metrics_json_is_strict_json_with_nan_in_lists(tmp_path):
    import json
    path = str(tmp_path / 'm.json')
    ev.save_metrics(path, {'a': float('nan'), 'b': [[1.0, float('nan')], [float('inf')]]})
    with open(path) as f:
        got = json.loads(f.read(), parse_constant=lambda c: pytest.fail('not strict: ' + c))
    assert got == {'a': None, 'b': [[1.0, None], [None]]}


def test_live_metrics_at_the_edges_of_a_run():
    """The target lost at the end of the run (no estimate in its last 2 s) is lost time and
    an episode still open; found only 3 s after the target started (a late detection) is
    acquisition delay, not lost time, and no episode."""
    on = _live_series(lambda t, p: p)
    run1 = on.run[1]
    end = ev.evaluate(on, mode='live')
    assert end['lost_s'] == 0.0 and end['lost_episodes'] == 0
    keep = on.target_estimates[:, 0] <= run1 - 2.0
    on.target_estimates = on.target_estimates[keep]
    end = ev.evaluate(on, mode='live')
    last = on.target_estimates[-1, 0]
    assert end['lost_s'] == pytest.approx(run1 - last, abs=1e-6)       # 2 s (measured 2.0)
    assert end['lost_episodes'] == 1 and not end['reacquired_all']
    assert end['lost_episodes_s'][-1][:2] == pytest.approx([last, run1 - last], abs=1e-6)
    assert math.isnan(end['lost_episodes_s'][-1][2])
    # found late: the target moves from 2 s, its first estimate at 5 s
    late = ev.evaluate(_live_series(lambda t, p: p, t_det=5.0), mode='live')
    assert late['first_detection_s'] == pytest.approx(5.0, abs=0.051)
    assert late['acquisition_delay_s'] == pytest.approx(3.0, abs=0.06)   # measured 3.0
    assert late['lost_s'] == 0.0 and late['lost_episodes'] == 0


def test_live_metrics_judge_a_formation_tracker_at_its_offset():
    """A tracker 1 m to the target's +x on purpose (tracker.launch's offset): judged at its
    follow_offset it tracks (rmse 0.03: its 3 cm lag), judged above the target it is 1 m
    off; the other way round for a tracker right above the target."""
    beside = _live_series(lambda t, p: p + [1.03, 0.0])
    m = ev.evaluate(beside, mode='live', follow_offset=[1.0, 0.0])
    assert m['success'] and m['tracking_rmse_m'] == pytest.approx(0.03, abs=1e-6)
    assert m['tracked_fraction'] == 1.0
    above = ev.evaluate(beside, mode='live')
    assert not above['success'] and above['tracking_rmse_m'] == pytest.approx(1.03, abs=1e-6)
    on = ev.evaluate(_live_series(lambda t, p: p), mode='live', follow_offset=[1.0, 0.0])
    assert not on['success'] and on['tracking_rmse_m'] == pytest.approx(1.0, abs=1e-6)


def test_under_takes_a_footprints_yaw():
    fp = [(1.0, 0.0, 1.0, 0.1, math.pi / 2)]           # 2 m along y, 0.2 m along x
    inside = metrics.under([[1.0, 0.9], [1.05, -0.9], [1.9, 0.0], [1.0, 1.2]], fp)
    assert inside.tolist() == [True, True, False, False]


def test_occlusions_time_the_tracker_back_on_the_target_after_each():
    """A target along +x at 0.5 m/s (0-10 s) under a footprint of x in [1, 2] (2-4 s) and
    one of x in [3.9, 4.1] (0.4 s: under min_length 0.5, not counted); the tracker on it but
    1 m off from 2 to 5 s: back 1.0 s after the target came out. A tracker that never left
    it: 0. A run ending with the target hidden: the stretch open, its delay NaN."""
    t = np.arange(0.0, 10.0, 0.05)
    target = np.stack([t, 0.5 * t, 0 * t, 0 * t], axis=1)
    off = target.copy()
    off[(t >= 2.0) & (t < 5.0), 2] += 1.0
    fps = [(1.5, 0.0, 0.5, 0.5, 0.0), (4.0, 0.0, 0.1, 0.5, 0.0)]
    m = metrics.occlusions(off, target, target, fps, 0.0, 9.95, 0.5, 0.25)
    assert m['occlusions'] == 1 and abs(m['occluded_s'] - 2.0) < 0.11, m
    assert abs(m['occlusion_reacquisition_max_s'] - 1.0) < 0.06, m
    on = metrics.occlusions(target, target, target, fps, 0.0, 9.95, 0.5, 0.25)
    assert on['occlusion_reacquisition_max_s'] == 0.0, on
    end = metrics.occlusions(off, target, target, [(4.5, 0.0, 0.5, 0.5, 0.0)], 0.0, 9.95,
                             0.5, 0.25)
    assert end['occlusions'] == 1 and math.isnan(end['occlusion_episodes_s'][0][2]), end
    assert math.isnan(end['occlusion_reacquisition_max_s'])
    none = metrics.occlusions(off, target, target, [], 0.0, 9.95, 0.5, 0.25)
    assert none['occlusions'] == 0 and math.isnan(none['occlusion_reacquisition_max_s'])


def test_a_worlds_overhead_boxes_are_its_occluders():
    """config/worlds/occluders.yaml: its shelf top and canopy pass over the target (0.3 m),
    their posts and wall and the indoor furniture do not."""
    from vision_tracking.resources import data_path
    from vision_tracking.sim.world import load_world
    occ = load_world(data_path('config', 'worlds', 'occluders.yaml')).overhead(0.3)
    assert sorted((round(o[0], 2), round(o[1], 2)) for o in occ) == [(-2.4, -1.0),
                                                                      (-1.4, 0.0)], occ
    assert load_world(data_path('config', 'worlds', 'indoor.yaml')).overhead(0.3) == []


def test_a_runs_files_hold_each_lookalikes_ground_truth(tmp_path):
    """write_results: the TUM files of the tracker, the target and each look-alike
    (lookalike1_ground_truth.tum), their samples as recorded."""
    t = np.arange(0.0, 2.0, 0.1)
    traj = np.stack([t, t, 0 * t, 0 * t + 0.3], axis=1)
    other = traj + np.array([0.0, 0.0, 0.5, 0.0])
    s = metrics.Series(tracker=traj, target=traj, lookalikes={'lookalike:lookalike1': other},
                       end=2.0)
    m = ev.evaluate(s, mode='live')
    ev.write_results(str(tmp_path), s, m)
    got = np.loadtxt(str(tmp_path / 'lookalike1_ground_truth.tum'))
    assert got.shape == (len(t), 8) and np.allclose(got[:, 1:4], other[:, 1:4])
    assert (tmp_path / 'target_ground_truth.tum').exists()
