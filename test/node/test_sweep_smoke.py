"""make test's smoke test of the sweep: config/sweeps/smoke.yaml (two short live runs of
demo.launch) end to end on a Dask LocalCluster of two workers."""
import csv
import os
import re
import subprocess

from conftest import ROOT


def test_a_two_run_sweep_end_to_end(tmp_path):
    out = tmp_path / 'sweep'
    r = subprocess.run(['rosrun', 'vision_tracking', 'sweep',
                        os.path.join(ROOT, 'config', 'sweeps', 'smoke.yaml'), '--out', str(out),
                        '--workers', '2'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:]
    rows = list(csv.DictReader(open(out / 'runs.csv')))
    assert len(rows) == 2, rows
    assert {row['target_speed'] for row in rows} == {'0.3', '0.5'}
    for row in rows:
        assert row['status'] == 'ok', row
        assert os.path.exists(os.path.join(row['run_dir'], 'metrics.json'))
        assert float(row['tracking_rmse_m']) < 0.2     # the runs tracked (about 0.05)
    assert '2 runs, 2 ok, 0 failed' in (out / 'summary.md').read_text()
    assert 'sweep: 2/2 done' in r.stdout
    # each run's own wall time: its simulated run (the evaluator's wall_duration_s) and
    # the rest (start-up, evaluation, shutdown), a share the sweep prints
    for row in rows:
        assert float(row['run_wall_s']) > float(row['wall_duration_s']) > 0, row
    m = re.search(r'sweep: (\d+) cells per hour; (\d+) % of the runs', r.stdout)
    assert m, r.stdout[-2000:]
    print('smoke sweep: %s cells per hour, %s %% outside the runs' % m.groups())
    assert int(m.group(1)) > 0 and 0 < int(m.group(2)) < 100
