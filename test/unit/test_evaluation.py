"""Metrics on hand-made trajectories with known answers."""
import math

import numpy as np
import pytest

from vision_tracking import evaluation as ev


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
    assert ev.path_rmse(outer + [2, 3], square, offset=(2, 3)) == pytest.approx(0.05, abs=1e-9)
    assert ev.path_rmse(outer, square) == pytest.approx(0.05, abs=1e-9)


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


def test_tum_and_metrics_files(tmp_path):
    traj = _traj([[1, 2], [3, 4]], z=2.5)
    ev.write_tum(str(tmp_path / 'a.tum'), traj)
    rows = [l.split() for l in open(tmp_path / 'a.tum')]
    assert len(rows) == 2 and len(rows[0]) == 8 and float(rows[1][1]) == 3.0
    ev.save_metrics(str(tmp_path / 'm.json'), {'a': 1.0, 'b': float('nan')})
    import json
    assert json.load(open(tmp_path / 'm.json')) == {'a': 1.0, 'b': None}
    table = ev.summary_table({'mode': 'paper', 'path_rmse_m': 0.0312})
    assert 'path_rmse_m' in table and '0.0312' in table
