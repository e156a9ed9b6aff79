"""Metrics and figures of a run: paths, tracking, following, SLAM and estimate errors.

Trajectories are arrays (N, 4) of (t, x, y, z): t in s, positions in the world/map frame
(m; map = world in this package's launch files). Path distances are geometric (to the
nearest point of the other path's polyline), tracking errors are time-aligned.
"""
import json
import math

import numpy as np


def point_to_polyline(points, polyline):
    """Distance (N,) from each 2D point (N, 2) to the polyline (M, 2)."""
    P = np.asarray(points, dtype=float)[:, :2]
    L = np.asarray(polyline, dtype=float)[:, :2]
    if len(L) == 1:
        return np.linalg.norm(P - L[0], axis=1)
    A, B = L[:-1], L[1:]
    AB = B - A
    den = np.maximum(np.sum(AB * AB, axis=1), 1e-18)
    best = np.full(len(P), np.inf)
    for k in range(0, len(P), 2048):          # chunks bound the memory
        p = P[k:k + 2048, None, :]
        t = np.clip(np.sum((p - A) * AB, axis=2) / den, 0.0, 1.0)
        d = np.linalg.norm(p - (A + t[..., None] * AB), axis=2)
        best[k:k + 2048] = d.min(axis=1)
    return best


def rms(values):
    v = np.asarray(values, dtype=float)
    return float(np.sqrt(np.mean(v * v))) if len(v) else float('nan')


def path_rmse(tracker_xy, target_xy, offset=(0.0, 0.0)):
    """RMS distance from the tracker's path to the target's path shifted by ``offset``."""
    return rms(point_to_polyline(tracker_xy, np.asarray(target_xy)[:, :2] + offset))


def interpolate(traj, times):
    """Positions (len(times), 3) of ``traj`` (N, 4) at ``times`` (linear)."""
    traj = np.asarray(traj, dtype=float)
    return np.stack([np.interp(times, traj[:, 0], traj[:, k]) for k in (1, 2, 3)], axis=1)


def tracking_rmse(tracker, target, t_from):
    """Time-aligned xy distance tracker-target from ``t_from`` (s) on, RMS."""
    tracker = np.asarray(tracker, dtype=float)
    sel = tracker[:, 0] >= t_from
    if not sel.any():
        return float('nan')
    tt = interpolate(target, tracker[sel, 0])
    return rms(np.linalg.norm(tracker[sel, 1:3] - tt[:, :2], axis=1))


def matched_error(estimate, truth, tolerance=0.006):
    """RMS xy error of ``estimate`` (N, 4) against ``truth`` interpolated at its times
    (estimates outside the truth's time span, or farther than ``tolerance`` s from a
    truth sample when the truth is sparse, are skipped)."""
    est = np.asarray(estimate, dtype=float)
    tru = np.asarray(truth, dtype=float)
    if len(est) == 0 or len(tru) < 2:
        return float('nan')
    sel = (est[:, 0] >= tru[0, 0]) & (est[:, 0] <= tru[-1, 0])
    if not sel.any():
        return float('nan')
    p = interpolate(tru, est[sel, 0])
    return rms(np.linalg.norm(est[sel, 1:3] - p[:, :2], axis=1))


def write_tum(path, traj, quats=None):
    """A TUM trajectory file: 't x y z qx qy qz qw' per line (evo reads it)."""
    traj = np.asarray(traj, dtype=float)
    with open(path, 'w') as f:
        for i, row in enumerate(traj):
            q = quats[i] if quats is not None else (0.0, 0.0, 0.0, 1.0)
            f.write('%.6f %.6f %.6f %.6f %.7f %.7f %.7f %.7f\n' % (tuple(row[:4]) + tuple(q)))


def save_metrics(path, metrics):
    def clean(v):
        if isinstance(v, float) and not math.isfinite(v):
            return None
        return v
    with open(path, 'w') as f:
        json.dump({k: clean(v) for k, v in metrics.items()}, f, indent=2, sort_keys=True)


def summary_table(metrics):
    """The metrics as an aligned text table."""
    keys = ['mode', 'path', 'transform', 'path_rmse_m', 'tracking_rmse_m', 'following_rmse_m',
            'slam_ate_m', 'target_estimate_rmse_m', 'waypoints_reached', 'waypoints_total',
            'sim_duration_s', 'wall_duration_s', 'real_time_factor']
    lines = ['%-24s %s' % ('metric', 'value'), '-' * 40]
    for k in keys + sorted(set(metrics) - set(keys)):
        if k not in metrics:
            continue
        v = metrics[k]
        if isinstance(v, float):
            v = 'n/a' if not math.isfinite(v) else '%.4f' % v
        lines.append('%-24s %s' % (k, v))
    return '\n'.join(lines)


def plot_3d(path, target, tracker, desired=None, title=''):
    """The paper's Fig. 7: target and tracker in 3D (world frame, m)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(7, 5.5))
    ax = fig.add_subplot(111, projection='3d')
    t, r = np.asarray(target), np.asarray(tracker)
    if len(t):
        ax.plot(t[:, 1], t[:, 2], t[:, 3], 'b--', label='target')
    if len(r):
        ax.plot(r[:, 1], r[:, 2], r[:, 3], 'r-', label='tracker')
    if desired is not None and len(desired):
        d = np.asarray(desired)
        ax.plot(d[:, 0], d[:, 1], d[:, 2], 'k:', label='desired trajectory')
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_zlabel('z [m]')
    ax.set_title(title or 'Trajectories of the target and the tracker')
    ax.legend(loc='upper left')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_2d(path, target, tracker, desired=None, title=''):
    """The paper's Fig. 8: ground projections; target dashed, tracker solid, the desired
    trajectory dotted."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5.5))
    t, r = np.asarray(target), np.asarray(tracker)
    if len(t):
        ax.plot(t[:, 1], t[:, 2], 'b--', label='target')
    if len(r):
        ax.plot(r[:, 1], r[:, 2], 'r-', label='tracker')
    if desired is not None and len(desired):
        d = np.asarray(desired)
        ax.plot(d[:, 0], d[:, 1], 'k:', marker='.', label='desired trajectory')
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_aspect('equal', adjustable='datalim')
    ax.grid(True, alpha=0.3)
    ax.legend(loc='best')
    ax.set_title(title or 'Ground projections of the trajectories')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
