"""The soak benchmark (make soak): the live demo for a long run (default 30 simulated
minutes of laps), the resident memory of every node sampled over it, the evaluator's
peak and time, and the tracking error per lap. With --chaos (make soak CHAOS=1) a random
node of the pipeline (seeded) is killed (`rosnode kill`) every 2-3 simulated minutes:
each fault is reported with the hold while the node was down (the tracker's greatest
horizontal distance from where it was), when it was back and when tracking resumed
(within 0.3 m of the target for 0.5 s), all from the evaluator's ground truths.

  ./env.sh python bench/soak.py [--sim-minutes 30] [--speed 0.5] [--path rectangle]
                                [--out output/soak] [--chaos [--seed 0]]
                                [--clean output/soak/soak.json]

Targets (issue: safe under faults): the run completes and writes its metrics; no node's
resident memory grows by more than 10 MB after the first simulated minute (the evaluator,
which keeps the run's series, excepted: its peak stays under 500 MB); its evaluation takes
under 30 s; the median tracking_rmse_m of the last 5 laps is within 20 % of the first 5
laps' (no degradation; one lap against one lap was noise: laps spread 0.026-0.041 m in a
clean 10 min soak, the first 0.026 and the last 0.035). With chaos:
every lap that starts 2 s after the last fault's recovery and ends before the next fault is
within 20 % of the median clean lap's tracking error (a plain soak's soak.json given with
--clean, else the median of those laps themselves), every hold within 0.3 m, every
recovery within 10 s. Prints the figures and writes them to OUT/soak.json.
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
sys.path.insert(0, os.path.join(HERE, '..'))          # bench/ as a package
from vision_tracking import launching  # noqa: E402

TARGETS = {'growth_mb': 10.0, 'evaluator_peak_mb': 500.0, 'evaluation_s': 30.0,
           'lap_ratio': 0.20, 'hold_m': 0.3, 'recover_s': 10.0}
DRIFT_LAPS = 5       # laps at each end whose medians are compared (no degradation)
SETTLE_S = 2.0       # s after a recovery (within 0.3 m) a lap still counts as the fault's
PIPELINE = ['/tracker/scan_matcher', '/tracker/target_detector', '/tracker/target_localizer',
            '/tracker/trajectory_follower']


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


def lap_seconds(drv):
    """Sim s of one lap of ``drv`` (a TargetDriver): its reference slows into every corner
    (the rectangle's 7.2 m at 0.5 m/s take 17.9 s, not 14.4)."""
    s = np.linspace(0.0, drv.path.length, 20001)
    v = np.maximum([drv.driver.ref_speed(x) for x in s], 0.03)
    return float(np.trapz(1.0 / v, s))


def ground_truths(out):
    return (np.loadtxt(os.path.join(out, 'tracker_ground_truth.tum')),
            np.loadtxt(os.path.join(out, 'target_ground_truth.tum')))


def lap_edges(out, laps):
    """The laps' start and end times (s), ``laps`` + 1: the target's run split into equal
    times (constant speed)."""
    _, tgt = ground_truths(out)
    moving = np.linalg.norm(np.diff(tgt[:, 1:3], axis=0), axis=1) / np.maximum(
        np.diff(tgt[:, 0]), 1e-9) > 0.05
    t0, t1 = tgt[1:][moving, 0][[0, -1]]
    return np.linspace(t0, t1, laps + 1)


def fault_figures(out, faults, radius=0.3, steady=0.5):
    """Per fault {node, t, back}: the hold (m, the tracker's greatest horizontal distance
    from where it was until the node was back) and when tracking resumed (s after the
    fault: within ``radius`` m of the target for ``steady`` s after it was back)."""
    trk, tgt = ground_truths(out)
    rows = []
    for f in faults:
        t, back = f['t'], f.get('back')
        p0 = trk[np.argmin(np.abs(trk[:, 0] - t)), 1:3]
        end = back if back is not None else t + 30.0
        win = trk[(trk[:, 0] >= t) & (trk[:, 0] <= end)]
        hold = float(np.max(np.linalg.norm(win[:, 1:3] - p0, axis=1))) if len(win) else None
        after = trk[trk[:, 0] >= end]
        d = np.hypot(after[:, 1] - np.interp(after[:, 0], tgt[:, 0], tgt[:, 1]),
                     after[:, 2] - np.interp(after[:, 0], tgt[:, 0], tgt[:, 2]))
        resumed, since = None, None
        for ti, di in zip(after[:, 0], d):
            if di < radius:
                since = ti if since is None else since
                if ti - since >= steady:
                    resumed = since - t
                    break
            else:
                since = None
        rows.append(dict(f, hold_m=hold, resumed_s=resumed))
    return rows


class Chaos(threading.Thread):
    """Kills a random node of the pipeline (``rosnode kill``, seeded) every 2-3 simulated
    minutes; records each fault's sim time and when the node was registered again."""

    def __init__(self, seed, first=120.0, every=(120.0, 180.0)):
        super().__init__(daemon=True)
        self.rng = np.random.default_rng(seed)
        self.first, self.every = first, every
        self.faults = []
        self.until = float('inf')        # sim s: no fault after it
        self.stop = threading.Event()

    def run(self):
        import rosgraph
        import rosnode
        import rospy
        # the launch's /use_sim_time first: a node made before it keeps wall time
        while not self.stop.is_set():
            try:
                if rosgraph.is_master_online() and rospy.get_param('/use_sim_time', False):
                    break
            except Exception:  # the master not up yet
                pass
            time.sleep(0.5)
        rospy.init_node('soak_chaos', anonymous=True, disable_signals=True)
        t_next = self.first + float(self.rng.uniform(0.0, self.every[1] - self.every[0]))
        while not self.stop.is_set():
            if rospy.get_time() < t_next:
                time.sleep(0.2)
                continue
            if t_next > self.until:
                break
            node = PIPELINE[int(self.rng.integers(len(PIPELINE)))]
            f = {'node': node, 't': rospy.get_time(), 'back': None}
            ok, _ = rosnode.kill_nodes([node])
            print('soak: killed %s at %.1f s sim' % (node, f['t']), flush=True)
            gone, deadline = False, time.time() + 120.0
            while time.time() < deadline and not self.stop.is_set():
                names = rosnode.get_node_names()
                gone = gone or node not in names
                if gone and node in names:
                    f['back'] = rospy.get_time()
                    break
                time.sleep(0.1)
            self.faults.append(f)
            t_next = f['t'] + float(self.rng.uniform(*self.every))


def lap_rmse(out, laps):
    """tracking RMSE (m) per lap (:func:`lap_edges`), tracker and target ground truths
    from the evaluator's TUM files."""
    trk, tgt = ground_truths(out)
    edges = lap_edges(out, laps)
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
    ap.add_argument('--max-rtf', type=float, default=1.0,
                    help='cap on the real-time factor (1, as the node-death tests; 0: as fast '
                         'as it goes: another load on the machine then starves the follower '
                         'and the error per lap grows: laps of 0.08-0.16 m among 0.04 beside a '
                         'make test)')
    ap.add_argument('--chaos', action='store_true',
                    help='kill a random node of the pipeline every 2-3 simulated minutes')
    ap.add_argument('--seed', type=int, default=0, help="the chaos' choice of nodes and times")
    ap.add_argument('--clean', default='', help="a plain soak's soak.json: its median lap is "
                    "the chaos laps' reference")
    args = ap.parse_args()
    from vision_tracking.control.driver import TargetDriver
    drv = TargetDriver(path=args.path, speed=args.speed)
    lap_s = lap_seconds(drv)
    laps = int(math.ceil(args.sim_minutes * 60.0 / lap_s))
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    for f in os.listdir(out):
        if f.endswith(('.json', '.tum', '.png', '.txt', '.log')):
            os.remove(os.path.join(out, f))
    launch_args = ['mode:=live', 'path:=%s' % args.path, 'target_speed:=%g' % args.speed,
                   'repeats:=%d' % laps, 'max_duration:=%g' % (1.3 * laps * lap_s + 120.0),
                   'output_dir:=%s' % out, 'max_rtf:=%g' % args.max_rtf]
    print('soak: %d laps of the %s at %.2f m/s (%.1f s each, %.1f simulated minutes)'
          % (laps, args.path, args.speed, lap_s, laps * lap_s / 60.0), flush=True)
    log = open(os.path.join(out, 'launch.log'), 'w')
    wall0 = time.time()
    launch = launching.popen('demo.launch', launch_args, stdout=log, stderr=subprocess.STDOUT)
    env = launch.env
    chaos = None
    if args.chaos:
        os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
        chaos = Chaos(args.seed)
        chaos.until = laps * lap_s - 60.0      # the last fault a minute before the end
        chaos.start()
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
    if chaos is not None:
        chaos.stop.set()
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
    # the run's own sim time (a lap takes longer than length / speed: the target stops at
    # each corner)
    res = {'laps': laps, 'sim_minutes': m.get('sim_duration_s', laps * lap_s) / 60.0,
           'wall_s': wall,
           'completed': bool(m.get('completed')), 'tracking_rmse_m': m.get('tracking_rmse_m'),
           'lap_rmse_m': laps_rmse, 'memory': growth, 'evaluation_s': eval_s,
           'evaluator_peak_rss_mb': peak, 'samples': samples}
    if chaos is not None:
        res['faults'] = faults = fault_figures(out, chaos.faults)
        edges = lap_edges(out, laps)
        # a lap is clean when no fault's window touches it: the fault to its recovery and
        # the 2 s after it (the approach from 0.3 m), or 30 s when it did not recover
        windows = [(f['t'], f['t'] + (f['resumed_s'] + SETTLE_S if f['resumed_s'] is not None
                                      else 30.0)) for f in faults]
        clean = [not any(a < e1 and b > e0 for e0, e1 in windows)
                 for a, b in zip(edges[:-1], edges[1:])]
        ref = None
        if args.clean and os.path.exists(args.clean):
            with open(args.clean) as f:
                ref = float(np.median(json.load(f)['lap_rmse_m']))
        res['lap_clean'] = clean
        res['lap_reference_m'] = ref if ref is not None else \
            float(np.median([r for r, c in zip(laps_rmse, clean) if c]))
        res['lap_reference_from'] = args.clean if ref is not None else 'this run'
        res['success'] = m.get('success')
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
    k = min(DRIFT_LAPS, max(len(laps_rmse) // 2, 1))
    first_k, last_k = float(np.median(laps_rmse[:k])), float(np.median(laps_rmse[-k:]))
    print('  tracking_rmse_m per lap: first %.4f, last %.4f, median %.4f, max %.4f'
          % (first, last, float(np.median(laps_rmse)), max(laps_rmse)))
    if chaos is not None:
        print('  %-30s %10s %8s %8s %10s' % ('fault', 'sim s', 'hold m', 'back s',
                                             'resumed s'))
        for f in faults:
            print('  %-30s %10.1f %8s %8s %10s' % (
                f['node'], f['t'], '-' if f['hold_m'] is None else '%.3f' % f['hold_m'],
                '-' if f['back'] is None else '%.1f' % (f['back'] - f['t']),
                '-' if f['resumed_s'] is None else '%.1f' % f['resumed_s']))
        ref = res['lap_reference_m']
        after = [r for r, c in zip(laps_rmse, res['lap_clean']) if c]
        worst_lap = max(after) if after else float('nan')
        print('  laps clear of faults: %d of %d, worst %.4f m against the median clean lap '
              '%.4f m (%s)' % (len(after), laps, worst_lap, ref, res['lap_reference_from']))
    checks = [
        ('the run completes and writes its metrics', res['completed'], ''),
        ('no node grows by more than %.0f MB after the first minute' % TARGETS['growth_mb'],
         worst <= TARGETS['growth_mb'], 'worst %.1f MB' % worst),
        ("the evaluator's peak under %.0f MB" % TARGETS['evaluator_peak_mb'],
         peak is not None and peak < TARGETS['evaluator_peak_mb'], '%s MB' % peak),
        ('its evaluation under %.0f s' % TARGETS['evaluation_s'],
         eval_s is not None and eval_s < TARGETS['evaluation_s'], '%s s' % eval_s),
    ]
    if chaos is None:
        checks.append(("the last %d laps' median tracking_rmse_m within %.0f %% of the first "
                       "%d's" % (k, 100 * TARGETS['lap_ratio'], k),
                       abs(last_k - first_k) <= TARGETS['lap_ratio'] * first_k,
                       '%.4f vs %.4f' % (last_k, first_k)))
    else:
        holds = [f['hold_m'] for f in faults if f['hold_m'] is not None]
        rec = [f['resumed_s'] for f in faults]
        checks += [
            ('a fault every 2-3 simulated minutes', len(faults) >= int(res['sim_minutes'] / 3),
             '%d faults' % len(faults)),
            ('the evaluator says success', bool(m.get('success')), str(m.get('success'))),
            ('every hold within %.1f m' % TARGETS['hold_m'],
             len(holds) == len(faults) and max(holds or [0]) <= TARGETS['hold_m'],
             'worst %.3f m' % max(holds or [float('nan')])),
            ('every fault recovered within %.0f s' % TARGETS['recover_s'],
             all(r is not None and r <= TARGETS['recover_s'] for r in rec),
             'worst %s s' % (max(rec) if None not in rec and rec else rec)),
            ("every lap after its recovery within %.0f %% of the median clean lap's"
             % (100 * TARGETS['lap_ratio']), bool(after) and
             worst_lap <= (1 + TARGETS['lap_ratio']) * ref,
             '%.4f vs %.4f' % (worst_lap, ref))]
    for what, ok, fig in checks:
        print('  target: %s: %s (%s)' % (what, 'MET' if ok else 'NOT MET', fig))
    print('results: %s' % out)
    return 0 if all(ok for _, ok, _ in checks) else 1


if __name__ == '__main__':
    sys.exit(main())
