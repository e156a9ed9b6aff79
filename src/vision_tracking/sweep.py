"""Sweeps: demo.launch over a grid of conditions and seeds, in parallel on Dask distributed.

  sweep SPEC.yaml --out DIR [--workers N] [--scheduler ADDR] [--timeout S]

SPEC (YAML)::

    base: {mode: live, path: rectangle}     # demo.launch args of every run
    grid: {tracker_z: [1.6, 2.2, 2.7], target_speed: [0.2, 0.4]}   # cartesian product
    cases:                                  # optional: named conditions, times the grid
      ideal: {}
      delay: {camera_delay: 0.2}            # a case's args override base's
    seeds: [0, 1]
    timeout: 600                            # wall s per run (optional)

Each run is ``roslaunch vision_tracking demo.launch`` with its own master port and
ROS_HOME, in its own folder ``DIR/runs/<id>/`` (metrics.json, figures, launch.log). The
runs go to a Dask LocalCluster (``--workers``, default the machine's cores; one run per
worker, each worker one thread: a run is a subprocess) or to an existing Dask cluster
(``--scheduler tcp://HOST:8786``). A run that fails or hangs (the per-run timeout) is
recorded with its reason and does not stop the sweep; a rerun skips the runs whose
metrics.json exists. Outputs: ``DIR/runs.csv`` (one row per run: every spec arg,
``seed``, every metric, ``status`` ok | failed, ``reason``, ``run_dir``), ``DIR/summary.md``
(per grid cell: runs, success rate, tracking and path RMSE median and p90; with cases, per
case too, with the spread and what went wrong: lost time, re-acquisition, identity
switches, capture-to-command delay, wind) and plots. ``case`` is then a grid column.

ROS-free but for the roslaunch subprocess it starts; the Dask part is in :func:`run_all`.
"""
import argparse
import csv
import hashlib
import itertools
import json
import math
import os
import re
import signal
import subprocess
import sys
import time

import yaml

from vision_tracking import launching
from vision_tracking.config import ConfigError

DEFAULT_TIMEOUT = 900.0
METRICS = ('success', 'tracking_rmse_m', 'path_rmse_m', 'path_coverage', 'tracked_fraction',
           'acquisition_delay_s', 'waypoints_reached', 'waypoints_total', 'slam_ate_m',
           'target_estimate_rmse_m', 'real_time_factor', 'sim_duration_s', 'completed')


# -- the spec -------------------------------------------------------------------------
def load_spec(path_or_dict):
    """The checked spec: {'base': {arg: value}, 'grid': {arg: [values]}, 'seeds': [int],
    'timeout': s}. A bad spec raises ConfigError naming what is wrong."""
    if isinstance(path_or_dict, dict):
        spec = path_or_dict
    else:
        try:
            with open(path_or_dict) as f:
                spec = yaml.safe_load(f)
        except OSError as e:
            raise ConfigError('sweep spec: %s' % e)
    if not isinstance(spec, dict):
        raise ConfigError('sweep spec must be a mapping with base, grid, seeds')
    unknown = set(spec) - {'base', 'grid', 'cases', 'seeds', 'timeout'}
    if unknown:
        raise ConfigError('sweep spec: unknown keys %s (known: base, grid, cases, seeds, '
                          'timeout)' % ', '.join(sorted(unknown)))
    base = spec.get('base') or {}
    grid = dict(spec.get('grid') or {})
    cases = spec.get('cases') or {}
    if not isinstance(cases, dict) or not all(
            isinstance(k, str) and isinstance(v, (dict, type(None))) for k, v in cases.items()):
        raise ConfigError('sweep spec: cases must map names to mappings of demo.launch args')
    cases = {k: dict(v or {}) for k, v in cases.items()}
    if cases:
        if 'case' in grid or 'case' in base:
            raise ConfigError('sweep spec: "case" is the cases\' column, not an arg')
        for name, args in cases.items():
            clash = set(args) & set(grid)
            if clash:
                raise ConfigError('sweep spec: case %s sets %s, which the grid varies'
                                  % (name, ', '.join(sorted(clash))))
    seeds = spec.get('seeds', [0])
    if not isinstance(base, dict) or not isinstance(grid, dict):
        raise ConfigError('sweep spec: base and grid must be mappings of demo.launch args')
    for k, v in grid.items():
        if not isinstance(v, list) or not v:
            raise ConfigError('sweep spec: grid.%s must be a non-empty list' % k)
        if k in base:
            raise ConfigError('sweep spec: %s is in both base and grid' % k)
    if 'seed' in base or 'seed' in grid:
        raise ConfigError('sweep spec: give seeds as "seeds", not as an arg')
    if not isinstance(seeds, list) or not seeds or \
            not all(isinstance(s, int) and not isinstance(s, bool) for s in seeds):
        raise ConfigError('sweep spec: seeds must be a non-empty list of integers')
    timeout = spec.get('timeout', DEFAULT_TIMEOUT)
    if not isinstance(timeout, (int, float)) or not timeout > 0:
        raise ConfigError('sweep spec: timeout must be a number of seconds > 0')
    for k in list(base) + list(grid) + [k for v in cases.values() for k in v]:
        if not isinstance(k, str) or not k or ':' in k or k in ('output_dir', 'seed'):
            raise ConfigError('sweep spec: %r is not an arg a run may set' % (k,))
    grid = {k: list(v) for k, v in grid.items()}
    if cases:
        grid['case'] = list(cases)
    return {'base': dict(base), 'grid': grid, 'cases': cases, 'seeds': list(seeds),
            'timeout': float(timeout)}


def case_args(spec):
    """The args any case sets (sorted)."""
    return sorted(set(k for v in spec.get('cases', {}).values() for k in v))


def _text(v):
    if isinstance(v, bool):
        return 'true' if v else 'false'
    return str(v)


def run_id(args):
    """A run's folder name from its args (stable: a rerun finds it again)."""
    parts = ['%s=%s' % (k, _text(args[k])) for k in sorted(args)]
    readable = '_'.join(p.replace('/', '-') for p in parts)
    digest = hashlib.sha1('\n'.join(parts).encode()).hexdigest()[:8]
    return (readable[:80] + '_' + digest) if readable else digest


def expand(spec):
    """The runs of a spec: a list of {'id', 'args' (demo.launch args, seed included),
    'cell' (the grid values), 'seed'}, the grid's cartesian product times the seeds."""
    keys = sorted(spec['grid'])
    cases = spec.get('cases', {})
    runs = []
    for values in itertools.product(*(spec['grid'][k] for k in keys)):
        cell = dict(zip(keys, values))
        for seed in spec['seeds']:
            args = dict(spec['base'], **cases.get(cell.get('case'), {}))
            args.update((k, v) for k, v in cell.items() if not (cases and k == 'case'))
            args['seed'] = seed
            runs.append({'id': run_id(args), 'args': args, 'cell': cell, 'seed': seed})
    return runs


# -- one run --------------------------------------------------------------------------
def launch_command(args, run_dir, port):
    return launching.command('demo.launch', port, ['output_dir:=%s' % run_dir] +
                             ['%s:=%s' % (k, _text(v)) for k, v in sorted(args.items())])


def run_one(run, out, timeout, command=launch_command, env=None):
    """Run ``run`` in ``out/runs/<id>/`` unless its metrics.json is there already: a result
    dict {'id', 'status' ok | failed, 'reason', 'run_dir', 'metrics', 'wall_s',
    'skipped'}. Never raises for a failed run."""
    run_dir = os.path.join(out, 'runs', run['id'])
    metrics_path = os.path.join(run_dir, 'metrics.json')
    result = {'id': run['id'], 'run_dir': run_dir, 'status': 'failed', 'reason': '',
              'metrics': {}, 'wall_s': 0.0, 'skipped': False}
    if os.path.exists(metrics_path):
        result.update(skipped=True, **_read_metrics(metrics_path))
        return result
    os.makedirs(run_dir, exist_ok=True)
    t0 = time.time()
    reason = ''
    for attempt in range(3):                 # a port taken meanwhile: another one
        port = launching.free_port()
        e = launching.master_env(port, env, ROS_HOME=os.path.join(run_dir, 'ros_home'))
        log_path = os.path.join(run_dir, 'launch.log')
        with open(log_path, 'w') as log:
            proc = subprocess.Popen(command(run['args'], run_dir, port), env=e, stdout=log,
                                    stderr=subprocess.STDOUT, start_new_session=True)
            reason = _wait(proc, log_path, timeout, end_early=not _true(
                run['args'].get('record')))
        with open(log_path) as f:
            if not launching.port_taken(f.read()):
                break
    result['wall_s'] = time.time() - t0
    if os.path.exists(metrics_path):
        result.update(_read_metrics(metrics_path))
    else:
        result['reason'] = reason or 'no metrics.json'
    return result


#: what roslaunch prints when the evaluator (required: the run's end) has ended
EVALUATOR_ENDED = 'REQUIRED process [evaluator'
#: what roslaunch prints when the run's clock source (the simulator, or the player of a
#: replay) exits with an error: not required in demo.launch (it ends at ~duration and the
#: evaluator then writes the metrics), but nothing moves on without its /clock, so the run
#: would hang to its timeout (a sim_bridge whose pybullet could not be imported did: 900 s)
CLOCK_DIED = re.compile(r'\[((?:[^\]\s]*/)?(?:sim_bridge|replay_player)-\d+)\] '
                        r'(process has died[^\n]*?)(?:, cmd [^\n]*)?$', re.M)
#: how often (s) a run's process and its output are looked at
POLL_S = 0.1


def _true(v):
    return str(v).lower() in ('true', '1', 'yes')


def _wait(proc, log_path, timeout, end_early=True):
    """Wait for the run's roslaunch ``proc`` (its output in ``log_path``) to end within
    ``timeout`` s: '' or why it failed ('exit status N', 'timed out after T s', 'the clock
    source died: ...': the simulator's death ends the run at once, its processes killed).

    ``end_early``: once the evaluator has ended (metrics.json and the figures are written
    then) nothing of the run is left to do, so its processes are killed at once rather than
    shut down: roslaunch's orderly shutdown took 1.3-1.9 s a run (rospy nodes take ~1 s to
    leave on SIGINT), 10 % of an uncapped run's wall time, with the CPU it burns taken from
    the run beside it. Not with a bag being recorded: rosbag must close it."""
    t_end = time.time() + timeout
    seen = 0
    ended = False                            # the evaluator: the run is over, bag or not
    while True:
        try:
            rc = proc.wait(timeout=POLL_S)
            return '' if rc == 0 else 'exit status %d' % rc
        except subprocess.TimeoutExpired:
            pass
        if time.time() > t_end:
            _stop(proc)
            return 'timed out after %.0f s' % timeout
        if ended:
            continue                         # a bag is being closed: roslaunch's to end
        with open(log_path, 'rb') as f:
            f.seek(seen)
            new = f.read()
        new = new[:new.rfind(b'\n') + 1]        # whole lines only: the rest comes again
        seen += len(new)
        text = new.decode('utf-8', 'replace')
        ended = EVALUATOR_ENDED in text
        if ended and end_early:
            _kill_tree(proc)
            return ''
        died = None if ended else CLOCK_DIED.search(text)
        if died:
            _kill_tree(proc)
            return 'the clock source died: [%s] %s]' % died.groups()


def _descendants(pid):
    """The pids of every process under ``pid`` (Linux /proc), children first."""
    parent = {}
    for d in os.listdir('/proc'):
        if d.isdigit():
            try:
                with open('/proc/%s/stat' % d) as f:
                    stat = f.read()
            except OSError:
                continue
            parent[int(d)] = int(stat.rsplit(')', 1)[1].split()[1])
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        kids = [c for c, pp in parent.items() if pp == p]
        out.extend(kids)
        todo.extend(kids)
    return out


def _kill_tree(proc):
    """SIGKILL roslaunch ``proc`` and every process under it (its nodes and its master run
    in sessions of their own, so its process group is not all of them), and reap it."""
    for pid in _descendants(proc.pid) + [proc.pid]:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    proc.wait()


def _stop(proc):
    """SIGINT the run's process group (roslaunch shuts its nodes down), then kill."""
    for sig, wait in ((signal.SIGINT, 20), (signal.SIGKILL, 10)):
        try:
            os.killpg(proc.pid, sig)
            proc.wait(timeout=wait)
            return
        except (subprocess.TimeoutExpired, ProcessLookupError):
            continue


def _read_metrics(path):
    try:
        with open(path) as f:
            m = json.load(f)
    except (OSError, ValueError) as e:
        return {'status': 'failed', 'reason': 'unreadable metrics.json (%s)' % e,
                'metrics': {}}
    return {'status': 'ok', 'reason': '', 'metrics': m}


# -- many runs on Dask ----------------------------------------------------------------
def dask_distributed():
    """(Client, LocalCluster, as_completed) of dask.distributed, or ConfigError saying how
    to install it: Dask is the sweeps' own requirement (requirements-sweep.txt; it has no
    rosdep key), not one of the package's."""
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError as e:
        raise ConfigError('sweeps run on Dask distributed, which does not import here (%s): '
                          'pip install -r requirements-sweep.txt (in the venv: make sweep '
                          'does it; doc/sweeps.md)' % e)
    return Client, LocalCluster, as_completed


def run_all(runs, out, timeout, workers=None, scheduler=None, runner=run_one,
            progress=print):
    """Every run through Dask distributed: an existing cluster at ``scheduler``, or a
    LocalCluster of ``workers`` single-thread workers (default: the machine's cores).
    Returns the results in the runs' order; prints progress (done, failed, ETA)."""
    Client, LocalCluster, as_completed = dask_distributed()
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        n = workers or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=False,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = {client.submit(runner, r, out, timeout, key='run-%s' % r['id'],
                                 pure=False): i for i, r in enumerate(runs)}
        results = [None] * len(runs)
        t0, done, failed = time.time(), 0, 0
        for fut in as_completed(futures):
            i = futures[fut]
            try:
                res = fut.result()
            except Exception as e:   # the runner itself broke: recorded, the sweep goes on
                res = {'id': runs[i]['id'], 'status': 'failed', 'reason': 'error: %s' % e,
                       'run_dir': os.path.join(out, 'runs', runs[i]['id']), 'metrics': {},
                       'wall_s': 0.0, 'skipped': False}
            results[i] = res
            done += 1
            failed += res['status'] != 'ok'
            rate = (time.time() - t0) / done
            progress('sweep: %d/%d done, %d failed, ETA %.0f s  (%s: %s%s)'
                     % (done, len(runs), failed, rate * (len(runs) - done), res['id'],
                        res['status'], ', skipped: had metrics' if res['skipped'] else
                        (' (%s)' % res['reason'] if res['reason'] else '')))
        return results
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


# -- outputs --------------------------------------------------------------------------
def rows(spec, runs, results):
    """One dict per run for runs.csv: the spec's args, seed, the metrics, status."""
    arg_keys = sorted(set(spec['base']) | set(spec['grid']) | set(case_args(spec)))
    out = []
    for run, res in zip(runs, results):
        row = {k: run['cell'].get(k, run['args'].get(k)) for k in arg_keys}
        row['seed'] = run['seed']
        m = res['metrics']
        for k in sorted(set(METRICS) | set(k for k in m if not isinstance(m[k], (list, dict)))):
            row[k] = m.get(k)
        row.update(status=res['status'], reason=res['reason'], run_dir=res['run_dir'],
                   run_wall_s=None if res.get('skipped') else res.get('wall_s'))
        out.append(row)
    return out


def throughput(table, wall_s):
    """(cells per hour over the sweep's ``wall_s`` s, the share of the runs' own wall time
    spent outside their simulated run: start-up (master, launch, the nodes' handshake),
    then evaluation and shutdown), each None where unknown. Only the runs this sweep made
    count (one that had its metrics already took no time); the share from the runs with
    both a ``run_wall_s`` and the evaluator's ``wall_duration_s`` (from the clock's
    start)."""
    made = [r for r in table if r.get('run_wall_s') is not None]
    per_hour = 3600.0 * len(made) / wall_s if made and wall_s and wall_s > 0 else None
    both = [(r['run_wall_s'], r['wall_duration_s']) for r in made
            if isinstance(r.get('wall_duration_s'), (int, float)) and r['run_wall_s'] > 0]
    total = sum(w for w, _ in both)
    outside = sum(max(w - d, 0.0) for w, d in both) / total if total > 0 else None
    return per_hour, outside


def throughput_text(table, wall_s):
    """:func:`throughput` as the summary and the sweep's last line say it."""
    per_hour, outside = throughput(table, wall_s)
    return ('%s cells per hour; %s of the runs\' wall time outside their simulated run '
            '(start-up, evaluation, shutdown)'
            % ('n/a' if per_hour is None else '%.0f' % per_hour,
               'n/a' if outside is None else '%.0f %%' % (100.0 * outside)))


def write_csv(path, table):
    keys = []
    for r in table:
        keys += [k for k in r if k not in keys]
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in table:
            w.writerow({k: '' if r.get(k) is None else r.get(k) for k in keys})


def _quantile(values, q):
    v = sorted(x for x in values if isinstance(x, (int, float)) and math.isfinite(x))
    if not v:
        return float('nan')
    pos = q * (len(v) - 1)
    lo, hi = int(math.floor(pos)), int(math.ceil(pos))
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def cells(spec, table):
    """Per grid cell (in the grid's order): (cell dict, runs, ok, success rate,
    tracking median, p90, path median, p90)."""
    keys = sorted(spec['grid'])
    groups = {}
    for r in table:
        groups.setdefault(tuple(r[k] for k in keys), []).append(r)
    out = []
    for values in itertools.product(*(spec['grid'][k] for k in keys)):
        rs = groups.get(tuple(values), [])
        ok = [r for r in rs if r['status'] == 'ok']
        succ = sum(1 for r in ok if r.get('success') in (True, 'True', 'true'))
        track = [r.get('tracking_rmse_m') for r in ok]
        path = [r.get('path_rmse_m') for r in ok]
        out.append((dict(zip(keys, values)), len(rs), len(ok),
                    succ / len(rs) if rs else float('nan'),
                    _quantile(track, 0.5), _quantile(track, 0.9),
                    _quantile(path, 0.5), _quantile(path, 0.9)))
    return out


#: per case: (column, metric, how it is aggregated over the case's ok runs)
CASE_COLUMNS = (
    ('tracking p10', 'tracking_rmse_m', 0.1), ('tracking median', 'tracking_rmse_m', 0.5),
    ('tracking p90', 'tracking_rmse_m', 0.9), ('tracked median', 'tracked_fraction', 0.5),
    ('lost s median', 'lost_s', 0.5), ('lost episodes', 'lost_episodes', 'sum'),
    ('re-acq. max s', 'reacquisition_delay_max_s', 'max'),
    ('occlusions', 'occlusions', 'sum'),
    ('back after occlusion max s', 'occlusion_reacquisition_max_s', 'max'),
    ('id switches', 'identity_switches', 'sum'),
    ('estimate id switches', 'estimate_identity_switches', 'sum'),
    ('on look-alike s median', 'lookalike_time_s', 0.5),
    ('capture to command s median', 'capture_to_command_p50_s', 0.5),
    ('wind m/s median', 'wind_mean_speed_mps', 0.5),
    ('gust m/s median', 'wind_gust_std_mps', 0.5))


def _number(x):
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x


def case_rows(spec, table):
    """Per case (in the spec's order): (name, runs, ok, success rate, {column: value}) over
    the grid and the seeds; NaN where no ok run has the metric."""
    out = []
    for name in spec.get('cases', {}):
        rs = [r for r in table if r.get('case') == name]
        ok = [r for r in rs if r['status'] == 'ok']
        succ = sum(1 for r in ok if r.get('success') in (True, 'True', 'true'))
        got = {}
        for col, key, how in CASE_COLUMNS:
            v = [x for x in (_number(r.get(key)) for r in ok) if x is not None]
            if how == 'sum':
                fin = [x for x in v if math.isfinite(x)]
                got[col] = float(sum(fin)) if fin else float('nan')
            elif how == 'max':
                got[col] = max(v) if v else float('nan')
            else:
                got[col] = _quantile(v, how)
        out.append((name, len(rs), len(ok), succ / len(rs) if rs else float('nan'), got))
    return out


def case_markdown(spec, table):
    """The per-case table (lines), empty without cases."""
    if not spec.get('cases'):
        return []
    def f(x):
        return 'n/a' if not isinstance(x, (int, float)) or math.isnan(x) else \
            ('inf' if math.isinf(x) else '%.3f' % x)
    cols = [c for c, _, _ in CASE_COLUMNS]
    lines = ['', '## Per case (over the grid and the seeds)', '',
             '| case | args | runs | ok | success | %s |' % ' | '.join(cols),
             '|' + ' --- |' * (len(cols) + 5)]
    for name, n, n_ok, rate, got in case_rows(spec, table):
        args = ', '.join('%s %s' % (k, _text(v)) for k, v in spec['cases'][name].items()) \
            or '-'
        lines.append('| %s | %s | %d | %d | %s | %s |' % (
            name, args, n, n_ok, f(rate), ' | '.join(f(got[c]) for c in cols)))
    return lines


def summary_markdown(spec, table, wall_s=None, workers=None):
    """summary.md: the whole sweep, then one row per grid cell."""
    def f(x):
        return 'n/a' if not isinstance(x, (int, float)) or not math.isfinite(x) else \
            '%.3f' % x
    ok = [r for r in table if r['status'] == 'ok']
    succ = sum(1 for r in ok if r.get('success') in (True, 'True', 'true'))
    track = [r.get('tracking_rmse_m') for r in ok]
    path = [r.get('path_rmse_m') for r in ok]
    lines = ['# Sweep summary', '',
             'base: `%s`; seeds: %s' % (json.dumps(spec['base'], sort_keys=True),
                                         spec['seeds']), '',
             '%d runs, %d ok, %d failed; success %d/%d (%.0f %%); tracking_rmse_m median %s, '
             'p90 %s; path_rmse_m median %s, p90 %s'
             % (len(table), len(ok), len(table) - len(ok), succ, len(table),
                100.0 * succ / max(len(table), 1), f(_quantile(track, 0.5)),
                f(_quantile(track, 0.9)), f(_quantile(path, 0.5)), f(_quantile(path, 0.9)))]
    if wall_s is not None:
        lines.append('')
        lines.append('wall time %.0f s with %s workers: %s'
                     % (wall_s, workers or '?', throughput_text(table, wall_s)))
        made = sum(1 for r in table if r.get('run_wall_s') is not None)
        if made < len(table):
            lines[-1] += ('; %d of the %d runs made by this sweep, the others\' metrics '
                          'kept from an earlier sweep in its directory' % (made, len(table)))
    keys = sorted(spec['grid'])
    lines += ['', '| %s | runs | ok | success | tracking median | tracking p90 | path median '
              '| path p90 |' % ' | '.join(keys) if keys else
              '| runs | ok | success | tracking median | tracking p90 | path median | '
              'path p90 |']
    lines.append('|' + ' --- |' * (len(keys) + 7))
    for cell, n, n_ok, rate, tm, t90, pm, p90 in cells(spec, table):
        lines.append('| %s |' % ' | '.join([_text(cell[k]) for k in keys] +
                                           [str(n), str(n_ok), f(rate), f(tm), f(t90), f(pm),
                                            f(p90)]))
    lines += case_markdown(spec, table)
    return '\n'.join(lines) + '\n'


def plots(spec, table, out):
    """tracking_rmse_m against target_speed (one line per tracker_z), and a success map
    over the first two grid args; the files written (a list)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    written = []
    keys = sorted(spec['grid'])
    cs = cells(spec, table)
    if 'target_speed' in keys:
        fig, ax = plt.subplots(figsize=(6, 4))
        others = [k for k in keys if k != 'target_speed']
        lines = {}
        for cell, _, _, _, tm, _, _, _ in cs:
            label = ', '.join('%s %s' % (k, _text(cell[k])) for k in others) or 'all'
            lines.setdefault(label, []).append((float(cell['target_speed']), tm))
        for label, pts in sorted(lines.items()):
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker='o', label=label)
        ax.set_xlabel('target_speed [m/s]')
        ax.set_ylabel('tracking_rmse_m (median) [m]')
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        path = os.path.join(out, 'tracking_vs_speed.png')
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    if len(keys) >= 2:
        a, b = keys[0], keys[1]
        va, vb = spec['grid'][a], spec['grid'][b]
        grid = [[float('nan')] * len(va) for _ in vb]
        for cell, n, _, rate, _, _, _, _ in cs:
            i, j = vb.index(cell[b]), va.index(cell[a])
            acc = grid[i][j]
            grid[i][j] = rate if math.isnan(acc) else min(acc, rate)
        long = len(va) > 6 or max(len(_text(v)) for v in va) > 6
        fig, ax = plt.subplots(figsize=(max(6, 0.5 * len(va) + 2.5) if long else 6,
                                        5 if long else 4))
        im = ax.imshow(grid, vmin=0, vmax=1, cmap='RdYlGn', origin='lower', aspect='auto')
        # labels apart: Matplotlib before 3.5 (focal's 3.1) takes no labels in set_xticks
        ax.set_xticks(range(len(va)))
        ax.set_xticklabels([_text(v) for v in va], rotation=45 if long else 0,
                           ha='right' if long else 'center', fontsize=8 if long else None)
        ax.set_yticks(range(len(vb)))
        ax.set_yticklabels([_text(v) for v in vb])
        ax.set_xlabel(a)
        ax.set_ylabel(b)
        ax.set_title('success rate (worst over the other args)')
        fig.colorbar(im)
        fig.tight_layout()
        path = os.path.join(out, 'success_map.png')
        fig.savefig(path, dpi=100)
        plt.close(fig)
        written.append(path)
    if spec.get('cases'):
        written.append(case_plot(spec, table, os.path.join(out, 'cases.png'), plt))
    return written


def case_plot(spec, table, path, plt):
    """cases.png: per case, its success rate and its tracking_rmse_m (median, the bar from
    p10 to p90 over the grid and the seeds), the first case's median as a line."""
    rows_ = case_rows(spec, table)
    names = [r[0] for r in rows_]
    x = list(range(len(names)))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(max(6, 0.55 * len(names) + 2), 6),
                                 sharex=True)
    a1.bar(x, [r[3] for r in rows_], color='tab:green')
    a1.set_ylim(0, 1.05)
    a1.set_ylabel('success rate')
    a1.grid(True, axis='y', alpha=0.3)
    med = [r[4]['tracking median'] for r in rows_]
    lo = [m - r[4]['tracking p10'] for m, r in zip(med, rows_)]
    hi = [r[4]['tracking p90'] - m for m, r in zip(med, rows_)]
    a2.errorbar(x, med, yerr=[lo, hi], fmt='o', capsize=3)
    if med and math.isfinite(med[0]):
        a2.axhline(med[0], color='grey', lw=0.8, ls='--', label='%s median' % names[0])
        a2.legend(fontsize=7)
    a2.set_yscale('log')
    a2.set_ylabel('tracking_rmse_m [m]\n(median, p10-p90)')
    a2.grid(True, which='both', alpha=0.3)
    a2.set_xticks(x)
    a2.set_xticklabels(names, rotation=45, ha='right', fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def sweep(spec, out, workers=None, scheduler=None, timeout=None, runner=run_one,
          progress=print):
    """Expand, run, and write runs.csv, summary.md and the plots; the table (a list)."""
    spec = load_spec(spec)
    os.makedirs(out, exist_ok=True)
    runs = expand(spec)
    t0 = time.time()
    results = run_all(runs, out, timeout or spec['timeout'], workers, scheduler, runner,
                      progress)
    wall_s = time.time() - t0
    table = rows(spec, runs, results)
    write_csv(os.path.join(out, 'runs.csv'), table)
    with open(os.path.join(out, 'summary.md'), 'w') as f:
        f.write(summary_markdown(spec, table, wall_s, scheduler or workers or os.cpu_count()))
    progress('sweep: ' + throughput_text(table, wall_s))
    plots(spec, table, out)
    return table


def main(argv=None):
    ap = argparse.ArgumentParser(prog='sweep', description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('spec', help='the sweep spec (YAML)')
    ap.add_argument('--out', required=True, help='the sweep folder')
    ap.add_argument('--workers', type=int, help='local workers (default: the cores)')
    ap.add_argument('--scheduler', help='an existing Dask scheduler, e.g. tcp://host:8786')
    ap.add_argument('--timeout', type=float, help='wall s per run (default: the spec\'s)')
    args = ap.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        ap.error('--workers must be >= 1')
    try:
        table = sweep(args.spec, os.path.abspath(args.out), args.workers, args.scheduler,
                      args.timeout)
    except ConfigError as e:
        print('sweep: %s' % e, file=sys.stderr)
        return 2
    failed = sum(1 for r in table if r['status'] != 'ok')
    print('sweep: %d runs, %d failed; %s' % (len(table), failed,
                                            os.path.join(os.path.abspath(args.out),
                                                         'summary.md')))
    return 0
