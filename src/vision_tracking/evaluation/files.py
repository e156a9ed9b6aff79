"""A run's files: metrics.json, the summary table, TUM trajectories (evo reads them)."""
import json
import math
import os

import numpy as np

from vision_tracking.evaluation.figures import plot_2d, plot_3d


def write_tum(path, traj, quats=None):
    """A TUM trajectory file: 't x y z qx qy qz qw' per line (evo reads it)."""
    traj = np.asarray(traj, dtype=float).reshape(-1, 4)
    q = np.tile([0.0, 0.0, 0.0, 1.0], (len(traj), 1)) if quats is None else \
        np.asarray(quats, dtype=float).reshape(-1, 4)
    np.savetxt(path, np.hstack([traj[:, :4], q]), fmt=['%.6f'] * 4 + ['%.7f'] * 4)


def save_metrics(path, metrics):
    def clean(v):              # NaN and inf, at any depth, as null: strict JSON
        if isinstance(v, float) and not math.isfinite(v):
            return None
        if isinstance(v, (list, tuple)):
            return [clean(x) for x in v]
        return v
    with open(path, 'w') as f:
        json.dump({k: clean(v) for k, v in metrics.items()}, f, indent=2, sort_keys=True)


def summary_table(metrics):
    """The metrics as an aligned text table."""
    keys = ['success', 'mode', 'path', 'transform', 'path_rmse_m', 'path_coverage',
            'tracking_rmse_m', 'tracked_fraction', 'acquisition_delay_s', 'following_rmse_m',
            'slam_ate_m', 'target_estimate_rmse_m', 'waypoints_reached',
            'waypoints_reached_truth', 'waypoints_total', 'sim_duration_s', 'wall_duration_s',
            'real_time_factor']
    lines = ['%-30s %s' % ('metric', 'value'), '-' * 46]
    for k in keys + sorted(set(metrics) - set(keys)):
        if k not in metrics:
            continue
        v = metrics[k]
        if isinstance(v, float):
            v = 'n/a' if not math.isfinite(v) else '%.4f' % v
        lines.append('%-30s %s' % (k, v))
    return '\n'.join(lines)


def write_results(out, series, metrics, quats=None, title=''):
    """What a run leaves in the folder ``out`` but its figures: metrics.json, summary.txt
    (the table, returned) and the TUM files (tracker/target ground truth and estimates, and
    each look-alike's ground truth: <ns>_ground_truth.tum).
    ``quats``: {'tracker', 'target', 'estimate'} -> [(x, y, z, w)] per sample. The figures
    are write_figures', apart, so that a broken plotting library loses no metric."""
    quats = quats or {}
    os.makedirs(out, exist_ok=True)
    save_metrics(os.path.join(out, 'metrics.json'), metrics)
    s = series
    for name, traj, q in (('tracker_ground_truth', s.tracker, quats.get('tracker')),
                          ('target_ground_truth', s.target, quats.get('target')),
                          ('tracker_estimate', s.estimate, quats.get('estimate')),
                          ('target_estimate', s.target_estimates, None)):
        write_tum(os.path.join(out, name + '.tum'), traj,
                  q[:len(traj)] if q is not None else None)
    for name, traj in sorted(s.lookalikes.items()):    # 'lookalike:<ns>' -> <ns>_ground_truth
        write_tum(os.path.join(out, name.split(':')[-1] + '_ground_truth.tum'), traj)
    table = summary_table(metrics)
    with open(os.path.join(out, 'summary.txt'), 'w') as f:
        f.write(table + '\n')
    return table


def write_figures(out, series, metrics, title=''):
    """The run's two figures in ``out``: trajectories_3d.png (the paper's Fig. 7) and
    trajectories_2d.png (Fig. 8). Raises what the plotting library raises."""
    s = series
    paper = metrics.get('mode') == 'paper'
    tpos = s.target_estimates
    desired = s.waypoints if paper else \
        (np.column_stack([tpos[:, 1:3], np.full(len(tpos), np.nan)]) if len(tpos) else None)
    plot_3d(os.path.join(out, 'trajectories_3d.png'), s.target, s.tracker,
            s.waypoints if paper else None, title)
    plot_2d(os.path.join(out, 'trajectories_2d.png'), s.target, s.tracker, desired, title)


def add_cost(path, evaluation_s):
    """Add what the evaluation cost to the metrics file ``path``: ``evaluation_s`` (s) and
    ``evaluator_peak_rss_mb`` (this process's peak resident memory); the metrics (dict)."""
    import resource
    with open(path) as f:
        m = json.load(f)
    m['evaluation_s'] = float(evaluation_s)
    m['evaluator_peak_rss_mb'] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    with open(path, 'w') as f:
        json.dump(m, f, indent=2, sort_keys=True)
    return m
