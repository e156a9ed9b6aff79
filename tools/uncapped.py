#!/usr/bin/env python3
"""A sweep capped at real time against the same sweep uncapped: the same results, sooner?

  ./env.sh python tools/uncapped.py [SPEC] [--out DIR] [--workers N]
  ./env.sh python tools/uncapped.py --capped DIR1 --uncapped DIR2 [--out DIR]

Runs every run of the sweep spec SPEC (default config/sweeps/envelope.yaml) twice on the
same Dask workers, one sweep after the other (sweep.sweep): with ``max_rtf`` 1 (each demo
at real time at most: DIR/capped) and 0 (as fast as the clock's wait for the pipeline
lets it: DIR/uncapped); or compares two sweeps already run. Writes DIR/uncapped.md: per
grid cell the success rate and the tracking_rmse_m median of each, and the sweeps' cells
per hour; exits 1 when a cell's success rate differs, the overall median of
tracking_rmse_m differs by more than MEDIAN_TOLERANCE, or the uncapped sweep makes fewer
than MIN_SPEEDUP times the capped one's cells per hour (#39: "every cell's success the
same, the median within 5 %, >= 2x the cells per hour").
"""
import argparse
import csv
import os
import sys
import time

from vision_tracking import sweep as sw

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

#: |uncapped - capped| / capped of the overall tracking_rmse_m median, at most
MEDIAN_TOLERANCE = 0.05
#: the uncapped sweep's cells per hour over the capped one's, at least
MIN_SPEEDUP = 2.0


def read_table(folder):
    """runs.csv of a sweep folder as a list of dicts, numbers as floats, and the sweep's
    wall time (s) from its summary.md's 'wall time' line (None when missing)."""
    with open(os.path.join(folder, 'runs.csv')) as f:
        table = []
        for r in csv.DictReader(f):
            row = {}
            for k, v in r.items():
                n = sw._number(v)
                row[k] = v if n is None or k in ('status', 'reason', 'run_dir', 'success') \
                    else n
            row['run_wall_s'] = sw._number(r.get('run_wall_s'))
            table.append(row)
    wall = None
    path = os.path.join(folder, 'summary.md')
    if os.path.exists(path):
        for line in open(path):
            if line.startswith('wall time '):
                wall = sw._number(line.split()[2])
    return table, wall


def compare(spec, capped, uncapped, capped_wall, uncapped_wall):
    """(markdown lines, problems) for the two sweeps' tables and wall times (s)."""
    a, b = sw.cells(spec, capped), sw.cells(spec, uncapped)
    keys = sorted(spec['grid'])
    lines = ['| %s | success capped / uncapped | tracking median capped / uncapped |'
             % ' | '.join(keys), '|' + ' --- |' * (len(keys) + 2)]
    problems = []
    for ca, cb in zip(a, b):
        cell = ', '.join('%s %s' % (k, ca[0][k]) for k in keys)
        if ca[3] != cb[3] and not (ca[1] == cb[1] == 0):     # a cell with no runs: alike
            problems.append('%s: success %.2f / %.2f' % (cell, ca[3], cb[3]))
        lines.append('| %s | %.2f / %.2f | %.4f / %.4f |' % (
            ' | '.join(str(ca[0][k]) for k in keys), ca[3], cb[3], ca[4], cb[4]))
    ma = sw._quantile([r.get('tracking_rmse_m') for r in capped if r['status'] == 'ok'], 0.5)
    mb = sw._quantile([r.get('tracking_rmse_m') for r in uncapped if r['status'] == 'ok'],
                      0.5)
    rel = abs(mb - ma) / ma if ma > 0 else float('inf')
    if not rel <= MEDIAN_TOLERANCE:
        problems.append('tracking_rmse_m median %.4f / %.4f (%+.1f %%, at most %.0f %%)' % (
            ma, mb, 100.0 * (mb - ma) / ma if ma > 0 else float('nan'),
            100.0 * MEDIAN_TOLERANCE))
    ha, _ = sw.throughput(capped, capped_wall)
    hb, _ = sw.throughput(uncapped, uncapped_wall)
    speedup = hb / ha if ha and hb else None
    if speedup is None or speedup < MIN_SPEEDUP:
        problems.append('cells per hour %s / %s: %s, at least %.1fx' % (
            'n/a' if ha is None else '%.0f' % ha, 'n/a' if hb is None else '%.0f' % hb,
            'n/a' if speedup is None else '%.2fx' % speedup, MIN_SPEEDUP))
    for name, t in (('capped', capped), ('uncapped', uncapped)):
        failed = [r for r in t if r['status'] != 'ok']
        if failed:
            problems.append('%s: %d runs failed' % (name, len(failed)))
    head = ['tracking_rmse_m median %.4f capped, %.4f uncapped (%+.1f %%); cells per hour '
            '%s capped, %s uncapped (%s)' % (
                ma, mb, 100.0 * (mb - ma) / ma if ma > 0 else float('nan'),
                'n/a' if ha is None else '%.0f' % ha, 'n/a' if hb is None else '%.0f' % hb,
                'n/a' if speedup is None else '%.2fx' % speedup), '']
    return head + lines, problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('spec', nargs='?', default=os.path.join(ROOT, 'config', 'sweeps',
                                                            'envelope.yaml'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'output', 'uncapped'))
    ap.add_argument('--workers', type=int, help='local workers (default: the cores)')
    ap.add_argument('--capped', help='a capped sweep already run (its folder)')
    ap.add_argument('--uncapped', help='an uncapped sweep already run (its folder)')
    a = ap.parse_args(argv)
    spec = sw.load_spec(a.spec)
    walls, tables = {}, {}
    t0 = time.time()
    for name, rtf in (('capped', 1.0), ('uncapped', 0)):
        given = getattr(a, name)
        if given:
            tables[name], walls[name] = read_table(given)
            continue
        s = dict(spec, base=dict(spec['base'], max_rtf=rtf))
        t = time.time()
        tables[name] = sw.sweep(s, os.path.join(a.out, name), a.workers)
        walls[name] = time.time() - t
    lines, problems = compare(spec, tables['capped'], tables['uncapped'], walls['capped'],
                              walls['uncapped'])
    head = ['# The same sweep capped at real time and uncapped', '',
            'spec `%s`; %d runs each way on %s workers, %.0f s in all; wall time %.0f s '
            'capped, %.0f s uncapped' % (
                os.path.relpath(a.spec, ROOT), len(tables['capped']),
                a.workers or os.cpu_count(), time.time() - t0, walls['capped'] or 0,
                walls['uncapped'] or 0), '',
            ('every cell\'s success the same, the median within %.0f %%, at least %.1fx the '
             'cells per hour' % (100 * MEDIAN_TOLERANCE, MIN_SPEEDUP) if not problems else
             '%d problems: %s' % (len(problems), '; '.join(problems))), '']
    text = '\n'.join(head + lines) + '\n'
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, 'uncapped.md'), 'w') as f:
        f.write(text)
    print(text)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
