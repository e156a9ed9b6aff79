"""The soak benchmark (make soak): the live demo for a long run (default 30 simulated
minutes of laps), the resident memory of every node sampled over it, the evaluator's
peak and time, and the tracking error per lap.

  ./env.sh python bench/soak.py [--sim-minutes 30] [--speed 0.5] [--path rectangle]
                                [--out output/soak]

Targets (issue: safe under faults): the run completes and writes its metrics; no node's
resident memory grows by more than 10 MB after the first simulated minute (the evaluator,
which keeps the run's series, excepted: its peak stays under 500 MB); its evaluation takes
under 30 s; the last lap's tracking_rmse_m is within 20 % of the first lap's.
Prints the figures and writes them to OUT/soak.json.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import threading
import time

import numpy as np
import psutil

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'src'))

TARGETS = {'growth_mb': 10.0, 'evaluator_peak_mb': 500.0, 'evaluation_s': 30.0,
           'lap_ratio': 0.20}


def free_port():
    import socket
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def node_name(proc):
    """The ROS node name of a process (its __name:= and __ns:= args), or None."""
    try:
        cmd = proc.cmdline()
    except psutil.Error:
        return None
    name = next((a.split(':=', 1)[1] for a in cmd if a.startswith('__name:=')), None)
    if name is None:
        if any(a.endswith('rosmaster') for a in cmd[:2]):
            return 'rosmaster'
        return None
    ns = next((a.split(':=', 1)[1] for a in cmd if a.startswith('__ns:=')), '')
    return (ns.rstrip('/') + '/' + name) if ns else name


def lap_rmse(out, laps):
    """tracking RMSE (m) per lap: the target's run split into ``laps`` equal times (constant
    speed), tracker and target ground truths from the evaluator's TUM files."""
    trk = np.loadtxt(os.path.join(out, 'tracker_ground_truth.tum'))
    tgt = np.loadtxt(os.path.join(out, 'target_ground_truth.tum'))
    moving = np.linalg.norm(np.diff(tgt[:, 1:3], axis=0), axis=1) / np.maximum(
        np.diff(tgt[:, 0]), 1e-9) > 0.05
    t0, t1 = tgt[1:][moving, 0][[0, -1]]
    edges = np.linspace(t0, t1, laps + 1)
    out_ = []
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (trk[:, 0] >= a) & (trk[:, 0] < b)
        tx = np.interp(trk[sel, 0], tgt[:, 0], tgt[:, 1])
        ty = np.interp(trk[sel, 0], tgt[:, 0], tgt[:, 2])
        d = np.hypot(trk[sel, 1] - tx, trk[sel, 2] - ty)
        out_.append(float(np.sqrt(np.mean(d * d))))
    return out_


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--sim-minutes', type=float, default=30.0)
    ap.add_argument('--speed', type=float, default=0.5)
    ap.add_argument('--path', default='rectangle')
    ap.add_argument('--out', default=os.path.join(HERE, '..', 'output', 'soak'))
    ap.add_argument('--sample', type=float, default=2.0, help='wall s between samples')
    ap.add_argument('--max-rtf', type=float, default=0.0,
                    help='cap on the real-time factor (0: as fast as it goes; another load on '
                         'the machine then starves the follower and the error per lap grows)')
    args = ap.parse_args()
    from vision_tracking.control.driver import TargetDriver
    drv = TargetDriver(path=args.path, speed=args.speed)
    lap_s = drv.path.length / args.speed
    laps = int(math.ceil(args.sim_minutes * 60.0 / lap_s))
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    for f in os.listdir(out):
        if f.endswith(('.json', '.tum', '.png', '.txt', '.log')):
            os.remove(os.path.join(out, f))
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    cmd = ['roslaunch', '-p', str(port), 'vision_tracking', 'demo.launch', 'mode:=live',
           'path:=%s' % args.path, 'target_speed:=%g' % args.speed, 'repeats:=%d' % laps,
           'max_duration:=%g' % (1.3 * laps * lap_s + 120.0), 'output_dir:=%s' % out,
           'max_rtf:=%g' % args.max_rtf]
    print('soak: %d laps of the %s at %.2f m/s (%.1f s each, %.1f simulated minutes)'
          % (laps, args.path, args.speed, lap_s, laps * lap_s / 60.0), flush=True)
    log = open(os.path.join(out, 'launch.log'), 'w')
    wall0 = time.time()
    launch = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)
    sim_t = [0.0]
    samples = []                       # (sim s, {node: rss MB})
    clock_re = re.compile(r'sim_bridge: t = ([0-9.]+) s sim')

    def read_clock():
        """Sim time from the bridge's 10 s log lines (no ROS client in this process)."""
        with open(os.path.join(out, 'launch.log')) as f:
            while launch.poll() is None:
                line = f.readline()
                if not line:
                    time.sleep(0.2)
                    continue
                m = clock_re.search(line)
                if m:
                    sim_t[0] = float(m.group(1))
    threading.Thread(target=read_clock, daemon=True).start()
    root = psutil.Process(launch.pid)
    while launch.poll() is None:
        rss = {}
        for p in root.children(recursive=True):
            n = node_name(p)
            if n is None:
                continue
            try:
                rss[n] = p.memory_info().rss / 2 ** 20
            except psutil.Error:
                pass
        samples.append((sim_t[0], time.time() - wall0, rss))
        time.sleep(args.sample)
    log.close()
    wall = time.time() - wall0
    text = open(os.path.join(out, 'launch.log')).read()
    with open(os.path.join(out, 'metrics.json')) as f:
        m = json.load(f)

    # memory: growth of each node after the first simulated minute (to its last sample
    # while the run went on: the evaluator's evaluation at the end is its peak, apart)
    nodes = sorted({n for _, _, r in samples for n in r})
    growth = {}
    for n in nodes:
        series = [(t, r[n]) for t, _, r in samples if n in r]
        after = [v for t, v in series if t >= 60.0]
        base = [v for t, v in series if t >= 60.0][:3]
        running = [v for t, v in series if 60.0 <= t <= m.get('sim_duration_s', 1e9)]
        if not after or not base:
            continue
        growth[n] = {'at_1_min_mb': float(np.median(base)), 'last_mb': float(running[-1]
                     if running else after[-1]), 'max_mb': float(max(after))}
        growth[n]['growth_mb'] = growth[n]['max_mb'] - growth[n]['at_1_min_mb']
    laps_rmse = lap_rmse(out, laps)
    eval_s = m.get('evaluation_s')
    peak = m.get('evaluator_peak_rss_mb')
    res = {'laps': laps, 'sim_minutes': laps * lap_s / 60.0, 'wall_s': wall,
           'completed': bool(m.get('completed')), 'tracking_rmse_m': m.get('tracking_rmse_m'),
           'lap_rmse_m': laps_rmse, 'memory': growth, 'evaluation_s': eval_s,
           'evaluator_peak_rss_mb': peak, 'samples': samples}
    with open(os.path.join(out, 'soak.json'), 'w') as f:
        json.dump(res, f, indent=1)

    print('\n== soak: %d laps, %.1f simulated minutes in %.0f s wall (real-time factor %.2f)'
          % (laps, res['sim_minutes'], wall, m.get('real_time_factor', float('nan'))))
    print('  %-34s %12s %12s %12s' % ('resident memory (MB)', 'at 1 min', 'max after',
                                       'growth'))
    worst = 0.0
    for n, g in sorted(growth.items()):
        mark = '' if n != 'evaluator' else '  (keeps the run: peak below)'
        print('  %-34s %12.1f %12.1f %12.1f%s' % (n, g['at_1_min_mb'], g['max_mb'],
                                                  g['growth_mb'], mark))
        if n not in ('evaluator', 'rosmaster'):
            worst = max(worst, g['growth_mb'])
    first, last = laps_rmse[0], laps_rmse[-1]
    print('  tracking_rmse_m per lap: first %.4f, last %.4f, median %.4f, max %.4f'
          % (first, last, float(np.median(laps_rmse)), max(laps_rmse)))
    checks = [
        ('the run completes and writes its metrics', res['completed'], ''),
        ('no node grows by more than %.0f MB after the first minute' % TARGETS['growth_mb'],
         worst <= TARGETS['growth_mb'], 'worst %.1f MB' % worst),
        ("the evaluator's peak under %.0f MB" % TARGETS['evaluator_peak_mb'],
         peak is not None and peak < TARGETS['evaluator_peak_mb'], '%s MB' % peak),
        ('its evaluation under %.0f s' % TARGETS['evaluation_s'],
         eval_s is not None and eval_s < TARGETS['evaluation_s'], '%s s' % eval_s),
        ("the last lap's tracking_rmse_m within %.0f %% of the first's"
         % (100 * TARGETS['lap_ratio']),
         abs(last - first) <= TARGETS['lap_ratio'] * first, '%.4f vs %.4f' % (last, first)),
    ]
    for what, ok, fig in checks:
        print('  target: %s: %s (%s)' % (what, 'MET' if ok else 'NOT MET', fig))
    print('results: %s' % out)
    return 0 if all(ok for _, ok, _ in checks) else 1


if __name__ == '__main__':
    sys.exit(main())
