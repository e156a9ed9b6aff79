"""tools/loaded.py's verdict: idle and loaded runs equal within the tolerances, or not."""
from tools import loaded


def result(status='ok', **metrics):
    return {'id': 'r', 'status': status, 'reason': '' if status == 'ok' else 'hung',
            'metrics': metrics, 'wall_s': 30.0}


def test_equal_within_noise_and_what_is_not():
    assert loaded.differs('tracking_rmse_m', 0.050, 0.054) == ''          # 8 %
    assert loaded.differs('tracking_rmse_m', 0.050, 0.060) != ''          # 20 %
    assert loaded.differs('tracking_rmse_m', 0.010, 0.014) == ''          # 4 mm
    assert loaded.differs('path_rmse_m', 0.056, 0.058) == ''              # the paper's
    assert loaded.differs('path_rmse_m', 0.056, 0.070) != ''
    assert loaded.differs('success', True, False) != ''
    assert loaded.differs('identity_switches', 0, 1) != ''
    assert loaded.differs('capture_to_command_p50_s', None, None) == ''
    assert loaded.differs('lost_s', None, 0.3) != ''
    runs = [{'cell': {'case': 'a'}, 'seed': 0}, {'cell': {'case': 'a'}, 'seed': 1}]
    same = result(success=True, tracking_rmse_m=0.05, tracked_fraction=0.95)
    lines, problems = loaded.compare(runs, [same, same], [same, same])
    assert not problems and len(lines) == 4 and lines[-1].endswith('equal |')
    worse = result(success=False, tracking_rmse_m=0.2, tracked_fraction=0.5)
    _, problems = loaded.compare(runs, [same, same], [same, worse])
    assert len(problems) == 3 and all(p.startswith('a seed 1') for p in problems)
    _, problems = loaded.compare(runs, [same, same], [result('failed'), same])
    assert problems == ['a seed 0: r: hung']
