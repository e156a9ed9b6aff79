"""tools/uncapped.py's verdict: a capped and an uncapped sweep give the same results at
twice the cells per hour, or not."""
import os

from tools import uncapped

SPEC = {'base': {}, 'grid': {'path': ['circle', 'figure8']}, 'seeds': [0, 1]}


def table(rmse, success=True, wall=30.0):
    """Four runs (two cells x two seeds), each with ``wall`` s of its own wall time."""
    return [{'path': p, 'seed': s, 'status': 'ok', 'success': success if p == 'circle' else True,
             'tracking_rmse_m': rmse, 'run_wall_s': wall, 'wall_duration_s': wall - 5}
            for p in ('circle', 'figure8') for s in (0, 1)]


def test_the_same_results_at_twice_the_rate_pass_and_what_does_not():
    _, problems = uncapped.compare(SPEC, table(0.030), table(0.031), 100.0, 50.0)
    assert problems == []                                  # 3 % apart, 2x the rate
    _, problems = uncapped.compare(SPEC, table(0.030), table(0.033), 100.0, 50.0)
    assert len(problems) == 1 and 'median' in problems[0]  # 10 % apart
    _, problems = uncapped.compare(SPEC, table(0.030), table(0.030), 100.0, 60.0)
    assert len(problems) == 1 and '1.67x' in problems[0]   # not fast enough
    _, problems = uncapped.compare(SPEC, table(0.030), table(0.030, success=False), 100.0,
                                   50.0)
    assert len(problems) == 1 and problems[0].startswith('path circle: success 1.00 / 0.00')


def test_a_sweep_read_back_from_its_folder(tmp_path):
    d = tmp_path / 'capped'
    d.mkdir()
    (d / 'runs.csv').write_text('path,seed,status,success,tracking_rmse_m,run_wall_s,'
                                'wall_duration_s,reason,run_dir\n'
                                'circle,0,ok,True,0.03,30.0,25.0,,x\n')
    (d / 'summary.md').write_text('base: x\n\nwall time 120 s with 2 workers\n')
    t, wall = uncapped.read_table(str(d))
    assert wall == 120.0 and t[0]['tracking_rmse_m'] == 0.03 and t[0]['success'] == 'True'
    assert os.path.basename(str(d)) == 'capped'
