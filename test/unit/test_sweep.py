"""The sweep tool without roslaunch: the spec, the grid's expansion, resume, failures and
hangs recorded, the outputs, on a Dask LocalCluster with a stand-in for demo.launch."""
import csv
import math
import os
import sys
import time

import pytest

from vision_tracking import sweep as sw
from vision_tracking.config import ConfigError

SPEC = {'base': {'mode': 'live', 'path': 'rectangle'},
        'grid': {'tracker_z': [1.6, 2.2], 'target_speed': [0.2, 0.4, 0.6]}, 'seeds': [0, 1]}


def test_the_grid_is_the_cartesian_product_times_the_seeds():
    runs = sw.expand(sw.load_spec(SPEC))
    assert len(runs) == 2 * 3 * 2
    assert len({r['id'] for r in runs}) == 12                 # distinct folders
    first = runs[0]
    assert first['args'] == {'mode': 'live', 'path': 'rectangle', 'target_speed': 0.2,
                             'tracker_z': 1.6, 'seed': 0}
    again = sw.expand(sw.load_spec(SPEC))
    assert [r['id'] for r in again] == [r['id'] for r in runs]   # stable: resume finds them
    assert sw.expand(sw.load_spec({'base': {'mode': 'paper'}}))[0]['args'] == \
        {'mode': 'paper', 'seed': 0}


@pytest.mark.parametrize('spec, words', [
    ({'grid': {'tracker_z': []}}, 'grid.tracker_z'),
    ({'grid': {'tracker_z': 2.2}}, 'grid.tracker_z'),
    ({'base': {'seed': 3}}, 'seeds'),
    ({'seeds': [0.5]}, 'seeds'),
    ({'base': {'a': 1}, 'grid': {'a': [1]}}, 'both'),
    ({'runs': 3}, 'unknown'),
    ({'base': {'output_dir': '/x'}}, 'output_dir'),
    ({'timeout': 0}, 'timeout'),
])
def test_a_bad_spec_is_named(spec, words):
    with pytest.raises(ConfigError) as e:
        sw.load_spec(spec)
    assert words in str(e.value)


FAKE = r'''
import json, os, sys, time
args = dict(a.split(':=', 1) for a in sys.argv[1:] if ':=' in a)
out = args['output_dir']
with open(os.environ['FAKE_CALLS'], 'a') as f:
    f.write(os.path.basename(out) + '\n')
speed = float(args['target_speed'])
if speed == 0.6:
    sys.exit(3)                                  # a run that fails
if speed == 0.4 and args['tracker_z'] == '2.2' and args['seed'] == '1':
    time.sleep(60)                               # a run that hangs
json.dump({'success': speed < 0.4, 'tracking_rmse_m': 0.05 + 0.1 * speed,
           'path_rmse_m': 0.02, 'mode': 'live'}, open(os.path.join(out, 'metrics.json'), 'w'))
'''


def _fake_command(script):
    def command(args, run_dir, port):
        return [sys.executable, script, 'output_dir:=%s' % run_dir] + \
            ['%s:=%s' % (k, sw._text(v)) for k, v in sorted(args.items())]
    return command


def test_a_sweep_records_failures_and_hangs_and_a_rerun_skips_what_is_done(tmp_path):
    script = tmp_path / 'fake_demo.py'
    script.write_text(FAKE)
    calls = tmp_path / 'calls.log'
    os.environ['FAKE_CALLS'] = str(calls)
    command = _fake_command(str(script))

    def runner(run, out, timeout):          # runs on a Dask worker (a copy of this)
        return sw.run_one(run, out, timeout, command=command)
    out = str(tmp_path / 'sweep')
    spec = dict(SPEC, timeout=3)
    table = sw.sweep(spec, out, workers=2, runner=runner, progress=lambda s: None)
    assert len(table) == 12 and len(calls.read_text().split()) == 12
    by = {(r['tracker_z'], r['target_speed'], r['seed']): r for r in table}
    assert by[(1.6, 0.2, 0)]['status'] == 'ok' and by[(1.6, 0.2, 0)]['success'] is True
    assert by[(1.6, 0.6, 1)]['status'] == 'failed' and 'exit status 3' in \
        by[(1.6, 0.6, 1)]['reason']
    assert 'timed out' in by[(2.2, 0.4, 1)]['reason']
    assert sum(r['status'] == 'ok' for r in table) == 12 - 4 - 1
    rows = list(csv.DictReader(open(os.path.join(out, 'runs.csv'))))
    assert len(rows) == 12 and {'tracker_z', 'target_speed', 'seed', 'status', 'reason',
                                'run_dir', 'tracking_rmse_m'} <= set(rows[0])
    summary = open(os.path.join(out, 'summary.md')).read()
    assert '12 runs, 7 ok, 5 failed' in summary
    assert '| 0.2 | 1.6 | 2 | 2 | 1.000 |' in summary      # target_speed, tracker_z, ...
    assert '| 0.6 | 1.6 | 2 | 0 | 0.000 |' in summary
    assert os.path.exists(os.path.join(out, 'tracking_vs_speed.png'))
    assert os.path.exists(os.path.join(out, 'success_map.png'))
    # a rerun: the 7 runs with metrics are skipped, the 5 failed ones run again
    said = []
    table2 = sw.sweep(spec, out, workers=2, runner=runner, progress=said.append)
    assert len(table2) == 12 and len(calls.read_text().split()) == 12 + 5
    assert sum('skipped' in s for s in said) == 7
    # cells per hour count the 5 runs made again (in at least the hung run's 3 s timeout),
    # not the 7 skipped
    line = [s for s in said if 'cells per hour' in s][0]
    assert 'cells per hour' in open(os.path.join(out, 'summary.md')).read()
    # and the summary says that its table is not all of this sweep's making
    assert '5 of the 12 runs made by this sweep' in open(os.path.join(out, 'summary.md')).read()
    per_hour = float(line.split('sweep: ')[1].split(' cells')[0])
    assert 0 < per_hour <= 3600.0 * 5 / 3.0, line


def test_throughput_counts_the_runs_made_and_the_time_outside_the_run():
    table = [{'run_wall_s': 30.0, 'wall_duration_s': 21.0},      # 9 s outside its run
             {'run_wall_s': 10.0, 'wall_duration_s': 9.0},       # 1 s
             {'run_wall_s': 12.0, 'wall_duration_s': None},      # failed: no metrics
             {'run_wall_s': None, 'wall_duration_s': 20.0}]      # skipped: had its metrics
    per_hour, outside = sw.throughput(table, 36.0)
    assert per_hour == pytest.approx(3 * 100.0)                  # 3 runs in 36 s
    assert outside == pytest.approx(10.0 / 40.0)
    assert sw.throughput([{'run_wall_s': None}], 10.0) == (None, None)
    assert sw.throughput(table, 0.0)[0] is None


def test_quantiles_and_cells():
    assert sw._quantile([1, 2, 3, 4, 5], 0.5) == 3 and sw._quantile([1, 2], 0.9) == \
        pytest.approx(1.9)
    # a failed run's metric (NaN, None, a string from the csv) is left out, not sorted in
    nan = float('nan')
    assert math.isnan(sw._quantile([nan, None], 0.5))
    assert sw._quantile([3.0, nan, 1.0, None, 'x', 2.0], 0.5) == 2.0
    assert sw._quantile([nan, 4.0, nan, 1.0], 0.9) == pytest.approx(3.7)


def test_the_summary_counts_successes_not_finished_runs():
    """Four runs in two cells: three finished (two of them successful, one not: a run that
    finishes is not a success), one failed (no metrics)."""
    spec = {'base': {'mode': 'live'}, 'grid': {'path': ['circle', 'rectangle']},
            'seeds': [0, 1]}
    table = [
        {'path': 'circle', 'seed': 0, 'status': 'ok', 'success': True, 'tracking_rmse_m': 0.03,
         'path_rmse_m': 0.02},
        {'path': 'circle', 'seed': 1, 'status': 'ok', 'success': 'False',
         'tracking_rmse_m': 0.2, 'path_rmse_m': 0.1},
        {'path': 'rectangle', 'seed': 0, 'status': 'ok', 'success': 'True',
         'tracking_rmse_m': 0.05, 'path_rmse_m': 0.04},
        {'path': 'rectangle', 'seed': 1, 'status': 'failed', 'reason': 'hung'},
    ]
    text = sw.summary_markdown(spec, table)
    assert '4 runs, 3 ok, 1 failed; success 2/4 (50 %)' in text, text
    cells = {c[0]['path']: c for c in sw.cells(spec, table)}
    assert cells['circle'][1:4] == (2, 2, 0.5)
    assert cells['circle'][4] == pytest.approx(0.115)          # median of 0.03, 0.2
    assert cells['rectangle'][1:4] == (2, 1, 0.5)
    assert cells['rectangle'][4] == pytest.approx(0.05)       # the failed run left out


def test_a_sweep_without_dask_says_how_to_install_it(monkeypatch):
    """Dask is the sweeps' own requirement (no rosdep key): missing, the sweep stops with
    what to install, not an ImportError from inside."""
    for m in ('dask', 'dask.distributed'):
        monkeypatch.setitem(sys.modules, m, None)
    with pytest.raises(ConfigError) as e:
        sw.dask_distributed()
    assert 'requirements-sweep.txt' in str(e.value)


def test_every_sweep_spec_loads_and_names_demo_launch_args():
    """config/sweeps/*.yaml: each loads, and every arg it sets is one demo.launch has (a
    misspelt one would run the default silently)."""
    import glob
    import xml.etree.ElementTree as ET
    root = os.path.join(os.path.dirname(__file__), '..', '..')
    declared = {a.get('name') for a in ET.parse(os.path.join(root, 'launch', 'demo.launch'))
                .getroot().iter('arg')}
    specs = sorted(glob.glob(os.path.join(root, 'config', 'sweeps', '*.yaml')))
    assert len(specs) >= 6
    for path in specs:
        spec = sw.load_spec(path)
        unknown = (set(spec['base']) | set(spec['grid']) | set(sw.case_args(spec))) - \
            declared - ({'case'} if spec['cases'] else set())
        assert not unknown, '%s sets args demo.launch does not have: %s' % (path, unknown)
        assert sw.expand(spec)


CASES = {'base': {'mode': 'live', 'target_speed': 0.6},
         'grid': {'path': ['circle', 'rectangle']},
         'cases': {'ideal': {}, 'delay': {'camera_delay': 0.2, 'camera_drop': 0.1},
                   'fast': {'target_speed': 1.5}},
         'seeds': [0, 1]}


def test_cases_are_named_conditions_times_the_grid_and_the_seeds():
    spec = sw.load_spec(CASES)
    assert spec['grid']['case'] == ['ideal', 'delay', 'fast']       # the spec's order
    runs = sw.expand(spec)
    assert len(runs) == 3 * 2 * 2 and len({r['id'] for r in runs}) == 12
    by = {(r['cell']['case'], r['cell']['path'], r['seed']): r['args'] for r in runs}
    assert by[('ideal', 'circle', 0)] == {'mode': 'live', 'target_speed': 0.6,
                                          'path': 'circle', 'seed': 0}
    assert by[('delay', 'rectangle', 1)] == {'mode': 'live', 'target_speed': 0.6,
                                             'path': 'rectangle', 'camera_delay': 0.2,
                                             'camera_drop': 0.1, 'seed': 1}
    assert by[('fast', 'circle', 0)]['target_speed'] == 1.5        # a case overrides base
    assert all('case' not in a for a in by.values())               # not a launch arg
    # the rows name the case and every arg a case sets
    results = [{'metrics': {'success': True, 'tracking_rmse_m': 0.05}, 'status': 'ok',
                'reason': '', 'run_dir': 'x'} for _ in runs]
    rows = sw.rows(spec, runs, results)
    assert {r['case'] for r in rows} == {'ideal', 'delay', 'fast'}
    assert all('camera_delay' in r for r in rows)


@pytest.mark.parametrize('spec, words', [
    ({'cases': ['a']}, 'cases must map'),
    ({'cases': {'a': {'path': 'circle'}}, 'grid': {'path': ['star']}}, 'grid varies'),
    ({'cases': {'a': {'seed': 3}}}, 'seed'),
    ({'cases': {'a': {}}, 'base': {'case': 'x'}}, 'column'),
])
def test_a_bad_case_is_named(spec, words):
    with pytest.raises(ConfigError, match=words):
        sw.load_spec(spec)


def test_the_case_table_gives_the_spread_and_what_went_wrong(tmp_path):
    """Per case over its grid and seeds: success, tracking p10/median/p90, the lost
    episodes and identity switches summed, the worst re-acquisition; and cases.png."""
    spec = sw.load_spec(CASES)
    table = []
    for i, r in enumerate(sw.expand(spec)):
        case = r['cell']['case']
        e = {'ideal': 0.03, 'delay': 0.06, 'fast': 0.3}[case] + 0.01 * (i % 4)
        table.append(dict(r['cell'], seed=r['seed'], status='ok',
                          success=e < 0.15, tracking_rmse_m=e, tracked_fraction=0.9,
                          lost_s=0.5 if case == 'delay' else 0.0,
                          lost_episodes=1 if case == 'delay' else 0,
                          reacquisition_delay_max_s=0.2 * (i % 4) if case == 'delay' else '',
                          identity_switches=2 if case == 'fast' else 0))
    got = {name: (n, n_ok, rate, cols) for name, n, n_ok, rate, cols in sw.case_rows(spec, table)}
    assert got['ideal'][:3] == (4, 4, 1.0) and got['fast'][2] == 0.0
    d = got['delay'][3]
    assert d['tracking median'] == pytest.approx(0.075) and d['tracking p10'] < d[
        'tracking p90']
    assert d['lost episodes'] == 4 and d['re-acq. max s'] == pytest.approx(0.6)
    assert got['fast'][3]['id switches'] == 8 and got['ideal'][3]['id switches'] == 0
    assert math.isnan(got['ideal'][3]['re-acq. max s'])
    text = sw.summary_markdown(spec, table)
    assert '## Per case' in text and '| delay | camera_delay 0.2, camera_drop 0.1 | 4 | 4 |' \
        in text, text
    written = sw.plots(spec, table, str(tmp_path))
    assert os.path.join(str(tmp_path), 'cases.png') in written
    assert os.path.getsize(os.path.join(str(tmp_path), 'cases.png')) > 5000


ENDS = r'''
import json, os, subprocess, sys, time
args = dict(a.split(':=', 1) for a in sys.argv[1:] if ':=' in a)
out = args['output_dir']
# a node in a session of its own, as roslaunch starts them, that outlives the run
node = subprocess.Popen([sys.executable, '-c', 'import time; time.sleep(60)'],
                        start_new_session=True)
with open(os.path.join(out, 'node.pid'), 'w') as f:
    f.write(str(node.pid))
json.dump({'success': True, 'tracking_rmse_m': 0.02}, open(os.path.join(out, 'metrics.json'), 'w'))
print('[evaluator-9] process has finished cleanly')
print('REQUIRED process [evaluator-9] has died!', flush=True)
time.sleep(60)                                   # roslaunch's orderly shutdown, slowed down
'''


@pytest.mark.parametrize('record', [False, True])
def test_a_run_ends_when_its_evaluator_has_ended_and_its_nodes_with_it(tmp_path, record):
    """Once roslaunch says the (required) evaluator ended, the run's processes are killed,
    those in sessions of their own too, not shut down for another 1.3-1.9 s; but not while
    a bag is recorded (rosbag must close it): then the run waits for roslaunch."""
    script = tmp_path / 'ends.py'
    script.write_text(ENDS)
    command = _fake_command(str(script))
    run = {'id': 'r', 'args': {'mode': 'live', 'record': record}}
    t0 = time.time()
    result = sw.run_one(run, str(tmp_path), 4.0, command=command)
    took = time.time() - t0
    node = int((tmp_path / 'runs' / 'r' / 'node.pid').read_text())

    def alive():                                 # a SIGKILL lands within moments
        for _ in range(20):
            try:
                with open('/proc/%d/stat' % node) as f:
                    if f.read().rsplit(')', 1)[1].split()[0] in 'ZX':
                        return False
            except OSError:
                return False
            time.sleep(0.05)
        return True
    if record:                                   # waited for roslaunch: to the timeout
        assert took >= 4.0 and alive()
        os.kill(node, 9)
    else:
        assert result['status'] == 'ok' and result['reason'] == '' and took < 3.0, \
            (result, took)
        assert not alive()


DIES = r'''
import sys, time
print('[sim_bridge-2] process has died [pid 4242, exit code 1, cmd /opt/x/sim_bridge '
      '__name:=sim_bridge].', flush=True)
print('log file: /tmp/sim_bridge-2*.log', flush=True)
time.sleep(60)                                   # the nodes wait for a clock that never comes
'''


def test_a_run_whose_simulator_dies_ends_at_once_and_says_why(tmp_path):
    """The simulator is not required in demo.launch (the evaluator writes the metrics after
    its ~duration), but with it dead no clock moves: the run ends at once, failed, with
    roslaunch's line as its reason, not at its timeout."""
    script = tmp_path / 'dies.py'
    script.write_text(DIES)
    run = {'id': 'd', 'args': {'mode': 'live'}}
    t0 = time.time()
    result = sw.run_one(run, str(tmp_path), 20.0, command=_fake_command(str(script)))
    took = time.time() - t0
    assert result['status'] == 'failed' and took < 5.0, (result, took)
    assert result['reason'] == ('the clock source died: [sim_bridge-2] process has died '
                                '[pid 4242, exit code 1]'), result['reason']
    assert not sw.CLOCK_DIED.search('[sim_bridge-2] process has finished cleanly\n')
    assert sw.CLOCK_DIED.search('[tracker/replay_player-3] process has died [pid 1, exit '
                                'code -11, cmd x].\n').group(1) == 'tracker/replay_player-3'
