"""A run's metrics, as a pure function of its recorded series (no ROS).

Trajectories are arrays (N, 4) of (t, x, y, z): t in s, positions in the world/map frame
(m; map = world in this package's launch files). Path distances are geometric (to the
nearest point of the other path's polyline), tracking errors are time-aligned.

Metrics that see failure: a path error both ways (a tracker that stays still, or flies
one side only, is far from most of the target's path), the share of the target's path
the tracker covered, live tracking over the whole time the target moves (a late
acquisition counts against it), waypoints judged on ground truth, and ``success``.
"""
import math

import numpy as np

from vision_tracking import params as P
from vision_tracking.control.states import FollowerState as S
from vision_tracking.params import configure

SCHEMA = P.Schema('evaluation', [
    P.choice('mode', 'paper', ('paper', 'live'), 'what the run was (a label, and which '
             'metrics apply)'),
    P.text('path', 'rectangle', "the target's path (a label)"),
    P.text('transform', 'scale', 'the transform (a label)'),
    P.pos('acquire_radius', 0.25, 'live: the tracker has the target when this close to it; '
          'tracked_fraction counts the time within it', 'm'),
    P.pos('max_acquisition_delay', 5.0, "live: acquired means within this long of the "
          "target's start of motion (later, the approach counts in tracking_rmse_m)", 's'),
    P.pos('lost_gap', 0.5, 'live: a gap between target estimates longer than this counts in '
          'lost_s (the follower\'s live/timeout)', 's'),
    P.pos('coverage_radius', 0.1, "paper: the target's path is covered where the tracker's "
          'path passes within this (the tolerant radius)', 'm'),
    P.pos('waypoint_radius', 0.15, 'paper: a waypoint is reached on ground truth when the '
          'tracker passes within this (tolerant radius + margin for the next point)', 'm'),
    P.pos('success_path_rmse', 0.10, 'paper: success needs path_rmse_m at most this', 'm'),
    P.num('success_coverage', 0.8, 'paper: success needs path_coverage at least this', '-',
          0.0, 1.0),
    P.pos('success_tracking_rmse', 0.15, 'live: success needs tracking_rmse_m at most this',
          'm'),
    P.num('success_tracked_fraction', 0.8, 'live: success needs tracked_fraction at least '
          'this', '-', 0.0, 1.0),
    P.vector('follow_offset', [0.0, 0.0], 2, 'live: where the tracker should be relative to '
             'the target (x, y in map; a formation of several trackers), the goal of every '
             'tracking metric', 'm'),
])

EMPTY = np.zeros((0, 4))


class Series(object):
    """What a run recorded; every trajectory (N, 4) of (t, x, y, z), world/map, m.
    lookalikes: {name: trajectory} of other vehicles of the target's look.
    occluders: footprints (cx, cy, half_x, half_y, yaw) (m, rad; world) of things the
    target passes under and the camera cannot see through.

    tracker, target: ground truth; estimate: the tracker's pose estimate;
    target_estimates: the target positions the pipeline gave; waypoints (W, 3): the
    follower's N frames (paper; the first is the start); reached: the follower's own
    count; follow: (start, done) of the follower's ``following`` (s, None if never);
    run: (running, done) of the target driver (s); end: the time the run ended (s).
    """

    def __init__(self, tracker=EMPTY, target=EMPTY, estimate=EMPTY, target_estimates=EMPTY,
                 waypoints=None, reached=0, follow=(None, None), run=(None, None), end=0.0,
                 lookalikes=None, occluders=None):
        def arr(a):
            a = np.asarray(a, dtype=float)
            return a.reshape(-1, 4) if a.size else EMPTY
        #: {name: (N, 4)} the ground truth of vehicles of the target's look (#36)
        self.lookalikes = {k: arr(v) for k, v in (lookalikes or {}).items()}
        #: [(cx, cy, half_x, half_y, yaw)] footprints of occluders (#37)
        self.occluders = [tuple(float(v) for v in o) for o in (occluders or [])]
        self.tracker, self.target = arr(tracker), arr(target)
        self.estimate, self.target_estimates = arr(estimate), arr(target_estimates)
        self.waypoints = None if waypoints is None else np.asarray(waypoints, dtype=float)
        self.reached = int(reached)
        self.follow = tuple(follow)
        self.run = tuple(run)
        self.end = float(end)


#: when a run is over (the evaluator's ~params)
WINDOWS = P.Schema('run_windows', [
    P.pos('settle', 1.0, 'the run ends this long after the follower (paper) or the target '
          '(live) is done', 's'),
    P.pos('max_duration', 400.0, 'sim time after which the run is cut (completed: false)',
          's'),
])


class RunWindows(object):
    """When a run's phases began and ended, from the follower's and the driver's states.

    ``follow``: (first ``following``, first ``done``) of the follower; ``run``: (first
    ``running``, first ``done``) of the target driver (s). The run is over ``settle`` s
    after the follower is done (paper) or the target is (live): ``over(t)``; or at
    ``max_duration`` (``timed_out(t)``).
    """

    def __init__(self, mode, settle, max_duration):
        self.mode, self.settle, self.max_duration = mode, float(settle), float(max_duration)
        self.follow = [None, None]
        self.run = [None, None]
        self.end_at = None

    @staticmethod
    def _mark(window, state, t, start, end='done'):
        if state == start and window[0] is None:
            window[0] = t
        elif state == end and window[1] is None:
            window[1] = t
            return True
        return False

    def follower_state(self, state, t):
        if self._mark(self.follow, state, t, S.FOLLOWING, S.DONE) and self.mode == 'paper':
            self.end_at = t + self.settle

    def driver_state(self, state, t):
        if self._mark(self.run, state, t, 'running') and self.mode == 'live':
            self.end_at = t + self.settle

    def timed_out(self, t):
        return t >= self.max_duration

    def over(self, t):
        return (self.end_at is not None and t >= self.end_at) or self.timed_out(t)


def _brute_point_to_polyline(P, A, AB, den, chunk=1 << 21):
    """Distance (N,) from each point (N, 2) to the segments A -> A + AB, every pair
    (memory bounded: blocks of at most ``chunk`` point-segment pairs)."""
    best = np.full(len(P), np.inf)
    seg_block = max(1, min(len(A), chunk // 64))
    pt_block = max(1, chunk // seg_block)
    for j in range(0, len(A), seg_block):
        a, ab, dn = A[j:j + seg_block], AB[j:j + seg_block], den[j:j + seg_block]
        for k in range(0, len(P), pt_block):
            p = P[k:k + pt_block, None, :]
            t = np.clip(np.sum((p - a) * ab, axis=2) / dn, 0.0, 1.0)
            d = np.linalg.norm(p - (a + t[..., None] * ab), axis=2)
            best[k:k + pt_block] = np.minimum(best[k:k + pt_block], d.min(axis=1))
    return best


#: spacing of the resampled path (m): a distance is at most half of it over the exact one
PATH_SPACING = 0.001
#: the resampled path has at most this many points (a longer path gets a wider spacing)
MAX_PATH_POINTS = 5000000


def point_to_polyline(points, polyline, spacing=PATH_SPACING):
    """Distance (N,) from each 2D point (N, 2) to the polyline (M, 2), from the polyline
    resampled every ``spacing`` m along its length (every vertex kept) in a k-d tree: one
    nearest-neighbour query per point, O((N + L / spacing) log) time and memory linear in
    the run. It is never below the exact distance d and at most sqrt(d^2 + spacing^2 / 4),
    i.e. at most ``spacing`` / 2 (0.5 mm) over it, however many times the path passes the
    same place."""
    from scipy.spatial import cKDTree
    P = np.asarray(points, dtype=float).reshape(-1, 2)[:, :2] if np.size(points) else \
        np.zeros((0, 2))
    L = np.asarray(polyline, dtype=float)[:, :2]
    if len(L) == 1 or not len(P):
        return np.linalg.norm(P - L[0], axis=1)
    A, B = L[:-1], L[1:]
    seg = np.linalg.norm(B - A, axis=1)
    spacing = max(spacing, float(seg.sum()) / MAX_PATH_POINTS, 1e-12)
    n = np.maximum(1, np.ceil(seg / spacing)).astype(int)
    idx = np.repeat(np.arange(len(A)), n)
    frac = (np.arange(len(idx)) - np.repeat(np.cumsum(n) - n, n)) / n[idx]
    dense = np.concatenate([A[idx] + (B - A)[idx] * frac[:, None], L[-1:]])
    return cKDTree(dense).query(P, k=1)[0]


def rms(values):
    v = np.asarray(values, dtype=float)
    return float(np.sqrt(np.mean(v * v))) if len(v) else float('nan')


def path_rmse(tracker_xy, target_xy, offset=(0.0, 0.0)):
    """RMS distance from the tracker's path to the target's path shifted by ``offset``
    (one way: a tracker on any part of the target's path scores 0)."""
    return rms(point_to_polyline(tracker_xy, np.asarray(target_xy)[:, :2] + offset))


def path_errors(tracker_xy, target_xy, offset=(0.0, 0.0), radius=0.1):
    """Both ways between two paths: (tracker -> target RMS, target -> tracker RMS,
    symmetric RMS, coverage: the share of the target's path points within ``radius``
    of the tracker's path). NaNs when either path is empty."""
    trk = np.asarray(tracker_xy, dtype=float).reshape(-1, 2)
    tgt = np.asarray(target_xy, dtype=float).reshape(-1, 2) + np.asarray(offset)
    if not len(trk) or not len(tgt):
        return float('nan'), float('nan'), float('nan'), 0.0
    d_ab = point_to_polyline(trk, tgt)
    d_ba = point_to_polyline(tgt, trk)
    sym = math.sqrt(0.5 * (rms(d_ab) ** 2 + rms(d_ba) ** 2))
    return rms(d_ab), rms(d_ba), sym, float(np.mean(d_ba <= radius))


def interpolate(traj, times):
    """Positions (len(times), 3) of ``traj`` (N, 4) at ``times`` (linear)."""
    traj = np.asarray(traj, dtype=float)
    return np.stack([np.interp(times, traj[:, 0], traj[:, k]) for k in (1, 2, 3)], axis=1)


def distances(tracker, target, t0=-np.inf, t1=np.inf):
    """(times, xy distance) tracker -> target, time-aligned at the tracker's samples in
    [t0, t1]."""
    tracker = np.asarray(tracker, dtype=float)
    if not len(tracker) or len(target) < 1:
        return np.zeros(0), np.zeros(0)
    sel = (tracker[:, 0] >= t0) & (tracker[:, 0] <= t1)
    tt = interpolate(target, tracker[sel, 0])
    return tracker[sel, 0], np.linalg.norm(tracker[sel, 1:3] - tt[:, :2], axis=1)


def under(xy, footprints):
    """(N,) bool: which of the points ``xy`` (N, 2) m lie in one of the ``footprints``
    [(cx, cy, half_x, half_y, yaw)] (m, rad)."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    out = np.zeros(len(xy), bool)
    for cx, cy, hx, hy, yaw in footprints:
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = xy[:, 0] - cx, xy[:, 1] - cy
        out |= (np.abs(c * dx + s * dy) <= hx) & (np.abs(-s * dx + c * dy) <= hy)
    return out


def occlusions(tracker, target, goal, footprints, t0, t1, min_length, radius):
    """The stretches in [t0, t1] s, longer than ``min_length`` s, in which the target's
    ground truth (``target`` (N, 4)) is under one of the ``footprints`` (:func:`under`),
    and how long after each the tracker took to be within ``radius`` m of the ``goal``
    (N, 4) again. {'occlusions': their count, 'occluded_s': their total,
    'occlusion_reacquisition_max_s' and '_median_s': from each stretch's end (the target
    out again) to the tracker within ``radius`` (0 when it was there; to t1 when it never
    came back; NaN without stretches), 'occlusion_episodes_s': [[start, length, delay],
    ...] (one still open at t1: delay NaN, not counted in the max)}."""
    out = {'occlusions': 0, 'occluded_s': 0.0, 'occlusion_reacquisition_max_s': float('nan'),
           'occlusion_reacquisition_median_s': float('nan'), 'occlusion_episodes_s': []}
    tgt = window(target, t0, t1)
    if not footprints or len(tgt) < 2:
        return out
    hidden = under(tgt[:, 1:3], footprints).astype(int)
    edges = np.diff(np.concatenate([[0], hidden, [0]]))
    starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]
    t, d = distances(tracker, goal, t0, t1)
    episodes, delays = [], []
    for a, b in zip(starts, ends):
        start = float(tgt[a, 0])
        end = float(tgt[b, 0]) if b < len(tgt) else float(tgt[-1, 0])
        if end - start <= min_length:
            continue
        if b >= len(tgt):                      # hidden still when the run ended
            episodes.append([start, end - start, float('nan')])
            continue
        back = np.nonzero((t >= end) & (d <= radius))[0]
        delay = float(t[back[0]] - end) if len(back) else float(t1 - end)
        episodes.append([start, end - start, delay])
        delays.append(delay)
    out['occlusions'] = len(episodes)
    out['occluded_s'] = float(sum(e[1] for e in episodes))
    out['occlusion_episodes_s'] = episodes
    if delays:
        out['occlusion_reacquisition_max_s'] = float(max(delays))
        out['occlusion_reacquisition_median_s'] = float(np.median(delays))
    return out


def _whom(points, target, lookalikes, radius):
    """(who (N,), others): at each of ``points`` (N, 4) the index of the nearest of the
    target (0) and the ``lookalikes`` (1..) within ``radius`` m (xy), -1 for nobody; and
    their trajectories at the points' times."""
    t = points[:, 0]
    others = [interpolate(target, t)] + [interpolate(v, t) for _, v in sorted(
        lookalikes.items()) if len(v)]
    d = np.stack([np.linalg.norm(points[:, 1:3] - o[:, :2], axis=1) for o in others], axis=1)
    near = np.argmin(d, axis=1)
    return np.where(d[np.arange(len(t)), near] <= radius, near, -1), others


def _switches(who):
    """How often ``who`` changes from one vehicle to another (nobody between keeps the
    last)."""
    seen = who[who >= 0]
    return int(np.count_nonzero(np.diff(seen))) if len(seen) else 0


def identity(tracker, target, lookalikes, radius, t0=-np.inf, t1=np.inf):
    """Whom the tracker followed, from ground truth: at each tracker sample in [t0, t1] s,
    the nearest of the target and the ``lookalikes`` ({name: (N, 4)}) if within
    ``radius`` m (xy), else nobody. {'lookalike_time_s': the time spent on a look-alike,
    'identity_switches': how often whom it followed changed from one vehicle to another
    (a stretch on nobody between keeps the last), 'lookalike_min_distance_m': the
    closest a look-alike came to the target}."""
    trk = window(np.asarray(tracker, dtype=float), t0, t1)
    out = {'lookalike_time_s': 0.0, 'identity_switches': 0,
           'lookalike_min_distance_m': float('nan')}
    if len(trk) < 2 or len(target) < 1 or not lookalikes:
        return out
    t = trk[:, 0]
    who, others = _whom(trk, target, lookalikes, radius)
    dt = np.diff(t, append=t[-1])
    out['lookalike_time_s'] = float(np.sum(dt[who > 0]))
    out['identity_switches'] = _switches(who)
    gaps = [np.linalg.norm(others[0][:, :2] - o[:, :2], axis=1) for o in others[1:]]
    out['lookalike_min_distance_m'] = float(min(g.min() for g in gaps)) if gaps else \
        float('nan')
    return out


def estimate_identity(estimates, target, lookalikes, radius, t0=-np.inf, t1=np.inf):
    """Whom the pipeline's target estimates (``estimates`` (N, 4)) were on, from ground
    truth: at each estimate in [t0, t1] s the nearest of the target and the ``lookalikes``
    if within ``radius`` m, else nobody. {'estimate_identity_switches': how often that
    changed from one vehicle to another (nobody between keeps the last),
    'estimate_lookalike_share': the share of the estimates on a look-alike}. Unlike
    :func:`identity` (the tracker's position), a tracker flying over a look-alike on its
    way to the target does not count: what it took for the target does."""
    est = window(np.asarray(estimates, dtype=float).reshape(-1, 4), t0, t1)
    out = {'estimate_identity_switches': 0, 'estimate_lookalike_share': 0.0}
    if not len(est) or len(target) < 1 or not lookalikes:
        return out
    who, _ = _whom(est, target, lookalikes, radius)
    out['estimate_identity_switches'] = _switches(who)
    out['estimate_lookalike_share'] = float(np.mean(who > 0))
    return out


def lost_episodes(tracker, goal, stamps, t0, t1, gap, radius):
    """The stretches in [t0, t1] s with no target estimate for longer than ``gap`` s
    (``stamps``: the estimates' times), and how long the tracker then took to be back on
    the goal (``tracker``, ``goal`` (N, 4): within ``radius`` m, xy). {'lost_episodes':
    their count, 'lost_episode_max_s': the longest, 'reacquisition_delay_max_s' and
    '_median_s': from each episode's first new estimate to the tracker within ``radius``
    (0 when it never left; NaN without episodes; to t1 when it never came back),
    'reacquired_all': every episode ended and the tracker came back, 'lost_episodes_s':
    [[start, length, reacquisition delay], ...] (a stretch still open at t1: its
    reacquisition is NaN)}."""
    ts = np.asarray(stamps, dtype=float)
    ts = np.sort(ts[(ts >= t0) & (ts <= t1)])
    out = {'lost_episodes': 0, 'lost_episode_max_s': 0.0,
           'reacquisition_delay_max_s': float('nan'),
           'reacquisition_delay_median_s': float('nan'), 'reacquired_all': True,
           'lost_episodes_s': []}
    if t1 <= t0:
        return out
    edges = np.concatenate([[t0], ts, [t1]])
    lengths = np.diff(edges)
    t, d = distances(tracker, goal, t0, t1)
    episodes, delays = [], []
    for i in np.nonzero(lengths > gap)[0]:
        start, end = float(edges[i]), float(edges[i + 1])
        if i + 1 == len(edges) - 1:           # open at the end: never seen again
            episodes.append([start, end - start, float('nan')])
            out['reacquired_all'] = False
            continue
        back = np.nonzero((t >= end) & (d <= radius))[0]
        delay = float(t[back[0]] - end) if len(back) else float(t1 - end)
        out['reacquired_all'] &= bool(len(back))
        episodes.append([start, end - start, delay])
        delays.append(delay)
    out['lost_episodes'] = len(episodes)
    out['lost_episodes_s'] = episodes
    if episodes:
        out['lost_episode_max_s'] = float(max(e[1] for e in episodes))
    if delays:
        out['reacquisition_delay_max_s'] = float(max(delays))
        out['reacquisition_delay_median_s'] = float(np.median(delays))
    return out


def command_delays(estimates, references):
    """Capture to command, s of sim time: for each follower reference (``references``
    (M, 2): its stamp, the clock when the evaluator had it) stamped with a target
    estimate's stamp (``estimates``: their stamps; the follower stamps a reference made on
    an estimate with the estimate's, which is the image's capture), the clock minus the
    stamp. {'capture_to_command_p50_s', '_p95_s', '_max_s', 'commands_on_estimates'};
    NaN without such references."""
    est = np.round(np.asarray(estimates, dtype=float) * 1e6)
    ref = np.asarray(references, dtype=float).reshape(-1, 2)
    on = np.isin(np.round(ref[:, 0] * 1e6), est) if len(ref) and len(est) else \
        np.zeros(len(ref), bool)
    lag = np.maximum(0.0, ref[on, 1] - ref[on, 0])
    nan = float('nan')
    return {'capture_to_command_p50_s': float(np.percentile(lag, 50)) if len(lag) else nan,
            'capture_to_command_p95_s': float(np.percentile(lag, 95)) if len(lag) else nan,
            'capture_to_command_max_s': float(lag.max()) if len(lag) else nan,
            'commands_on_estimates': int(len(lag))}


def wind_met(report):
    """The wind the tracker met, from the simulator's report (sim.wind.Wind.report: mean
    [vx, vy], std [of vx, of vy], max_speed; m/s; None off the testbed: NaN):
    {'wind_mean_speed_mps', 'wind_gust_std_mps' (RMS of the two axes' deviations),
    'wind_max_speed_mps'}."""
    try:
        mean = [float(v) for v in report['mean']]
        std = [float(v) for v in report['std']]
        return {'wind_mean_speed_mps': math.hypot(*mean[:2]),
                'wind_gust_std_mps': math.sqrt((std[0] ** 2 + std[1] ** 2) / 2.0),
                'wind_max_speed_mps': float(report['max_speed'])}
    except (TypeError, KeyError, ValueError, IndexError):
        return {k: float('nan') for k in ('wind_mean_speed_mps', 'wind_gust_std_mps',
                                          'wind_max_speed_mps')}


def tracking_rmse(tracker, target, t_from, t_to=np.inf):
    """Time-aligned xy distance tracker-target from ``t_from`` to ``t_to`` (s), RMS."""
    return rms(distances(tracker, target, t_from, t_to)[1])


def matched_error(estimate, truth):
    """RMS xy error of ``estimate`` (N, 4) against ``truth`` interpolated at its times
    (estimates outside the truth's time span are skipped)."""
    est = np.asarray(estimate, dtype=float)
    tru = np.asarray(truth, dtype=float)
    if len(est) == 0 or len(tru) < 2:
        return float('nan')
    sel = (est[:, 0] >= tru[0, 0]) & (est[:, 0] <= tru[-1, 0])
    if not sel.any():
        return float('nan')
    p = interpolate(tru, est[sel, 0])
    return rms(np.linalg.norm(est[sel, 1:3] - p[:, :2], axis=1))


def waypoints_reached(tracker_xy, waypoints_xy, radius):
    """How many of ``waypoints_xy`` (W, 2) the tracker's path (N, 2) passed within
    ``radius`` (m) of, in order: a waypoint counts only if the tracker passes it after the
    one before it; the count stops at the first one it missed."""
    trk = np.asarray(tracker_xy, dtype=float).reshape(-1, 2)
    i, n = 0, 0
    for w in np.asarray(waypoints_xy, dtype=float).reshape(-1, 2):
        d = np.linalg.norm(trk[i:] - w, axis=1)
        hit = np.nonzero(d <= radius)[0]
        if not len(hit):
            return n
        i += int(hit[0])
        n += 1
    return n


def window(traj, t0, t1):
    """The samples of ``traj`` (N, 4) with t0 <= t <= t1 (None: unbounded)."""
    if not len(traj):
        return traj
    sel = np.ones(len(traj), bool)
    if t0 is not None:
        sel &= traj[:, 0] >= t0
    if t1 is not None:
        sel &= traj[:, 0] <= t1
    return traj[sel]


def evaluate(series, params=None, **overrides):
    """The metrics dict of a run (:class:`Series`); params :data:`SCHEMA`. NaN where a
    metric cannot be computed (saved as null); ``success`` says whether the run did what
    it was for."""
    p = configure(SCHEMA, params, overrides)
    s = series
    end = s.end
    m = {'mode': p.mode, 'path': p.path, 'transform': p.transform,
         'sim_duration_s': float(end)}
    run0 = s.run[0] if s.run[0] is not None else 0.0
    run1 = s.run[1] if s.run[1] is not None else end
    tgt_run = window(s.target, run0, run1)
    if p.mode == 'paper':
        m.update(_paper(s, p, run0, run1, tgt_run))
    else:
        m.update(_live(s, p, run0, run1, tgt_run))
    m['slam_ate_m'] = matched_error(s.estimate, s.tracker) if len(s.tracker) > 1 else \
        float('nan')
    m.update(altitude_errors(s.tracker, run0, end))
    # Eq. (1) knows nothing of the tracker's motion: in paper mode the estimate is
    # judged while the tracker is static (the target's lap)
    tp = window(s.target_estimates, run0, run1) if p.mode == 'paper' else s.target_estimates
    m['target_estimate_rmse_m'] = matched_error(tp, s.target) if len(s.target) > 1 else \
        float('nan')
    m['target_detections'] = int(len(s.target_estimates))
    return m


def altitude_errors(tracker, t0, t1):
    """{'altitude_rmse_m', 'altitude_error_max_m'}: the tracker's true altitude (N, 4)
    (t, x, y, z) in [t0, t1] s against the altitude it started at (its first sample: the
    follower holds the altitude of its first pose); NaN without samples. A search climbs
    on purpose: there it measures the climb."""
    w = window(tracker, t0, t1)
    if not len(tracker) or not len(w):
        return {'altitude_rmse_m': float('nan'), 'altitude_error_max_m': float('nan')}
    e = w[:, 3] - tracker[0, 3]
    return {'altitude_rmse_m': rms(e), 'altitude_error_max_m': float(np.max(np.abs(e)))}


def _paper(s, p, run0, run1, tgt_run):
    m = {}
    f0 = s.follow[0]
    f1 = s.follow[1] if s.follow[1] is not None else s.end
    trk = window(s.tracker, f0, f1) if f0 is not None else EMPTY
    offset = np.zeros(2)
    if len(s.tracker) and len(s.target):
        offset = interpolate(s.tracker, [run0])[0][:2] - interpolate(s.target, [run0])[0][:2]
    m['initial_offset_m'] = [float(offset[0]), float(offset[1])]
    a, b, sym, cov = path_errors(trk[:, 1:3], tgt_run[:, 1:3], offset, p.coverage_radius)
    if not len(trk) and len(s.tracker) and len(tgt_run):
        # never followed: judge where the tracker was during the run
        a, b, sym, cov = path_errors(window(s.tracker, run0, s.end)[:, 1:3],
                                     tgt_run[:, 1:3], offset, p.coverage_radius)
    m['path_rmse_tracker_to_target_m'] = a
    m['path_rmse_target_to_tracker_m'] = b
    m['path_rmse_m'] = sym
    m['path_coverage'] = cov
    m['tracking_rmse_m'] = float('nan')
    wp = s.waypoints
    m['following_rmse_m'] = rms(point_to_polyline(trk[:, 1:3], wp[:, :2])) \
        if len(trk) and wp is not None and len(wp) else float('nan')
    total = int(len(wp) - 1) if wp is not None and len(wp) else 0
    m['waypoints_total'] = total
    m['waypoints_reached'] = int(s.reached)
    m['waypoints_reached_truth'] = waypoints_reached(trk[:, 1:3], wp[1:, :2],
                                                     p.waypoint_radius) if total else 0
    m['success'] = bool(total > 0 and m['waypoints_reached_truth'] == total and
                        s.reached == total and math.isfinite(sym) and
                        sym <= p.success_path_rmse and cov >= p.success_coverage)
    return m


def shifted(traj, offset):
    """``traj`` (N, 4) moved by ``offset`` (dx, dy) m."""
    traj = np.array(traj, dtype=float)
    if len(traj) and any(offset):
        traj[:, 1:3] += np.asarray(offset, dtype=float)
    return traj


def _live(s, p, run0, run1, tgt_run):
    m = {}
    # the tracker's goal: above the target, or at its formation offset from it
    goal, tgt_run = shifted(s.target, p.follow_offset), shifted(tgt_run, p.follow_offset)
    tpos = shifted(s.target_estimates, p.follow_offset)
    t_det = float(tpos[0, 0]) if len(tpos) else float('nan')
    # acquisition: after the first detection, the first time the tracker is within
    # acquire_radius of the target
    t_acq = float('nan')
    if len(tpos):
        t, d = distances(s.tracker, goal, t_det, run1)
        close = np.nonzero(d < p.acquire_radius)[0]
        if len(close):
            t_acq = float(t[close[0]])
    acquired = math.isfinite(t_acq)
    # from the target's start of motion (0: it had the target before the target moved)
    delay = max(0.0, t_acq - run0) if acquired else float('inf')
    m['first_detection_s'] = t_det
    m['acquisition_s'] = t_acq
    m['acquisition_delay_s'] = delay if acquired else float('nan')
    m['acquired'] = bool(acquired and delay <= p.max_acquisition_delay)
    # lost: the time without a target estimate after acquisition (gaps over lost_gap)
    lost = float('nan')
    if acquired:
        ts = tpos[(tpos[:, 0] >= t_acq) & (tpos[:, 0] <= run1), 0]
        gaps = np.diff(np.concatenate([[t_acq], ts, [run1]])) if len(ts) else \
            np.array([run1 - t_acq])
        lost = float(np.sum(gaps[gaps > p.lost_gap]))
    m['lost_s'] = lost
    m.update(lost_episodes(s.tracker, goal, tpos[:, 0], t_acq, run1, p.lost_gap,
                           p.acquire_radius) if acquired else lost_episodes(
                               EMPTY, EMPTY, [], 0.0, 0.0, p.lost_gap, p.acquire_radius))
    # tracking: the whole time the target moves; only an approach within the bound is
    # left out (reported apart)
    t_from = run0
    if m['acquired']:
        t_from = max(run0, t_acq)
    else:
        t_from = run0 + p.max_acquisition_delay
    m['tracking_rmse_m'] = tracking_rmse(s.tracker, goal, t_from, run1) \
        if len(goal) else float('nan')
    if not math.isfinite(m['tracking_rmse_m']) and len(goal):
        m['tracking_rmse_m'] = tracking_rmse(s.tracker, goal, run0, run1)
    m['approach_rmse_m'] = tracking_rmse(s.tracker, goal, t_det, t_acq) \
        if acquired else float('nan')
    _, d_run = distances(s.tracker, goal, run0, run1)
    m['tracked_fraction'] = float(np.mean(d_run < p.acquire_radius)) if len(d_run) else 0.0
    trk = window(s.tracker, t_from, run1)
    a, b, sym, cov = path_errors(trk[:, 1:3], tgt_run[:, 1:3], radius=p.acquire_radius)
    m['path_rmse_tracker_to_target_m'] = a
    m['path_rmse_target_to_tracker_m'] = b
    m['path_rmse_m'] = sym
    m['path_coverage'] = cov
    # the desired path of live mode is the target estimate itself
    m['following_rmse_m'] = tracking_rmse(trk, tpos, t_from, run1) if len(tpos) > 1 else \
        float('nan')
    m['waypoints_total'] = 0
    m['waypoints_reached'] = 0
    if s.occluders:              # hidden under something: how soon it was back after
        m.update(occlusions(s.tracker, s.target, goal, s.occluders, run0, run1, p.lost_gap,
                            p.acquire_radius))
    if s.lookalikes:             # whom it followed: the target, or one of its look-alikes
        m.update(identity(s.tracker, goal, {k: shifted(v, p.follow_offset)
                                            for k, v in s.lookalikes.items()},
                          p.acquire_radius, run0, run1))
        m.update(estimate_identity(tpos, goal, {k: shifted(v, p.follow_offset)
                                                for k, v in s.lookalikes.items()},
                                   p.acquire_radius, run0, run1))
    m['success'] = bool(m['acquired'] and math.isfinite(m['tracking_rmse_m']) and
                        m['tracking_rmse_m'] <= p.success_tracking_rmse and
                        m['tracked_fraction'] >= p.success_tracked_fraction)
    return m
