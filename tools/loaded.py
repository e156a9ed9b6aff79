#!/usr/bin/env python3
"""The same runs on an idle machine and on a loaded one: are their metrics equal?

  ./env.sh python tools/loaded.py [SPEC] [--out DIR] [--load N]

Runs every run of the sweep spec SPEC (default config/sweeps/loaded.yaml) one at a time,
first alone (DIR/idle), then beside N CPU-bound processes (DIR/loaded; default N: the
machine's cores), with sweep.run_one (the sweep's own runner: demo.launch, its own master).
Writes DIR/loaded.md, a table of each run's metrics idle and loaded and their differences,
and exits 1 when a run failed, a run's success differs or a compared metric differs by
more than its tolerance (TOLERANCE: what "equal within noise" means here).
"""
import argparse
import math
import os
import subprocess
import sys
import time

from vision_tracking import sweep as sw

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

#: metric -> (absolute, relative) tolerance: |idle - loaded| <= max(abs, rel * |idle|)
TOLERANCE = {'tracking_rmse_m': (0.005, 0.10), 'path_rmse_m': (0.005, 0.10),
             'tracked_fraction': (0.02, 0.0),
             'lost_s': (0.2, 0.10), 'target_detections': (3, 0.03),
             'capture_to_command_p50_s': (0.025, 0.0), 'identity_switches': (0, 0.0)}


def busy(n):
    """``n`` CPU-bound processes (a Python loop each); stop them with :func:`stop`."""
    return [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(n)]


def stop(procs):
    for p in procs:
        p.kill()
    for p in procs:
        p.wait()


def differs(key, a, b):
    """Why ``a`` (idle) and ``b`` (loaded) of metric ``key`` are not equal within its
    tolerance, or ''."""
    if key == 'success':
        return '' if a == b else 'success %s / %s' % (a, b)
    fa, fb = (sw._number(x) for x in (a, b))
    if fa is None and fb is None:
        return ''
    if fa is None or fb is None or not (math.isfinite(fa) and math.isfinite(fb)):
        return '' if fa == fb else '%s %s / %s' % (key, a, b)
    tol_abs, tol_rel = TOLERANCE[key]
    return '' if abs(fa - fb) <= max(tol_abs, tol_rel * abs(fa)) else \
        '%s %.4g / %.4g' % (key, fa, fb)


def compare(runs, idle, loaded):
    """(markdown lines, problems) for the pairs of results."""
    keys = ['success'] + sorted(TOLERANCE)
    lines = ['| case | seed | wall s idle / loaded | %s | verdict |' % ' | '.join(
        '%s idle / loaded' % k for k in keys), '|' + ' --- |' * (len(keys) + 4)]
    problems = []

    def f(x):
        v = sw._number(x)
        return str(x) if v is None or isinstance(x, bool) else '%.4g' % v
    for run, a, b in zip(runs, idle, loaded):
        why = [r['id'] + ': ' + r['reason'] for r in (a, b) if r['status'] != 'ok']
        if not why:
            why = [d for d in (differs(k, a['metrics'].get(k), b['metrics'].get(k))
                               for k in keys) if d]
        problems += ['%s seed %d: %s' % (run['cell'].get('case', '-'), run['seed'], w)
                     for w in why]
        lines.append('| %s | %d | %.0f / %.0f | %s | %s |' % (
            run['cell'].get('case', '-'), run['seed'], a['wall_s'], b['wall_s'],
            ' | '.join('%s / %s' % (f(a['metrics'].get(k)), f(b['metrics'].get(k)))
                       for k in keys), 'equal' if not why else '; '.join(why)))
    return lines, problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('spec', nargs='?', default=os.path.join(ROOT, 'config', 'sweeps',
                                                            'loaded.yaml'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'output', 'loaded'))
    ap.add_argument('--load', type=int, default=os.cpu_count(),
                    help='CPU-bound processes beside the loaded runs (default: the cores)')
    a = ap.parse_args(argv)
    spec = sw.load_spec(a.spec)
    runs = sw.expand(spec)
    results = {}
    t0 = time.time()
    for name, n in (('idle', 0), ('loaded', a.load)):
        out = os.path.join(a.out, name)
        procs = busy(n)
        try:
            results[name] = []
            for i, run in enumerate(runs):
                r = sw.run_one(run, out, spec['timeout'])
                results[name].append(r)
                print('loaded: %s %d/%d %s (%.0f s)' % (name, i + 1, len(runs), r['status'],
                                                        r['wall_s']), flush=True)
        finally:
            stop(procs)
    lines, problems = compare(runs, results['idle'], results['loaded'])
    head = ['# The same runs idle and beside %d CPU-bound processes' % a.load, '',
            'spec `%s`; %d runs each way, one at a time, %.0f s in all; tolerances: %s' % (
                os.path.relpath(a.spec, ROOT), len(runs), time.time() - t0,
                ', '.join('%s %s (abs) / %.0f %%' % (k, v[0], 100 * v[1])
                          for k, v in sorted(TOLERANCE.items()))), '',
            ('every run equal within the tolerances' if not problems else
             '%d differences: %s' % (len(problems), '; '.join(problems))), '']
    text = '\n'.join(head + lines) + '\n'
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, 'loaded.md'), 'w') as f:
        f.write(text)
    print(text)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
