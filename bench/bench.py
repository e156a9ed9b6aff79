#!/usr/bin/env python3
"""make bench: each figure printed side by side with its baseline, in one run.

  python bench/bench.py [--only sim,...] [--sim-seconds S] [--out DIR]

Sections:
  sim   real-time factor of the headless simulator with the tracker's sensors at their
        default rates, and what each part costs per simulated second; ours (raster
        camera) against PyBullet's plain TinyRenderer camera (and EGL when it loads).
"""
import argparse
import io
import json
import os
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
sys.path.insert(0, os.path.join(ROOT, 'src'))

TARGETS = {'sim_rtf': 2.0}


def bench_sim(seconds, renderer):
    """Run the simulator core and the bridge's message building + serialization (what
    rospy.publish does per subscriber) for ``seconds`` of sim time."""
    from vision_tracking.nodes.sim_bridge import Publishers
    from vision_tracking.sim.simulator import SimConfig, Simulator
    cfg = SimConfig({'renderer': renderer})
    sim = Simulator(cfg)
    buf = io.BytesIO()

    def publish(topic, msg):
        buf.seek(0)
        msg.serialize(buf)

    out = Publishers(cfg, publish, 'none', lambda tf: publish('/tf', tf))
    from rosgraph_msgs.msg import Clock
    import genpy
    clock = Clock()
    steps = int(seconds * cfg.physics_rate)
    t0 = time.perf_counter()
    for _ in range(steps):
        readings = sim.step()
        t1 = time.perf_counter()
        clock.clock = genpy.Time(0, 0)
        clock.clock = genpy.Time(*divmod(sim.time_ns, 1000000000))
        publish('/clock', clock)
        for r in readings:
            out.handle(r)
        sim.profile.add('publishing', time.perf_counter() - t1)
    wall = time.perf_counter() - t0
    sim.close()
    parts = dict(sim.profile.seconds)
    costs = {'physics': parts.get('physics', 0.0), 'camera': parts.get('camera', 0.0),
             'lidar': parts.get('lidar', 0.0), 'publishing': parts.get('publishing', 0.0)}
    costs['other sensors'] = sum(v for k, v in parts.items() if k not in costs)
    costs['loop overhead'] = max(0.0, wall - sum(costs.values()))
    return {'renderer': renderer, 'sim_s': sim.time, 'wall_s': wall,
            'rtf': sim.time / wall,
            'ms_per_sim_s': {k: 1000.0 * v / sim.time for k, v in costs.items()}}


def free_port():
    import socket
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def bench_node(seconds, renderer):
    """Real-time factor of the real sim_bridge node under roslaunch (no subscribers but
    its own /clock), read from the summary it logs at the end."""
    import re
    import subprocess
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    out = subprocess.run(['roslaunch', '-p', str(port), 'vision_tracking', 'sim.launch',
                          'duration:=%g' % seconds, 'renderer:=%s' % renderer],
                         env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, timeout=600).stdout
    m = re.findall(r'simulated in ([0-9.]+) s wall \(real-time factor ([0-9.]+)\)', out)
    if not m:
        raise RuntimeError('no summary from sim_bridge:\n' + out[-2000:])
    return float(m[-1][1])


def section_sim(args, results):
    runs = [bench_sim(args.sim_seconds, 'raster'), bench_sim(args.sim_seconds, 'tiny')]
    try:
        runs.append(bench_sim(args.sim_seconds, 'egl'))
    except Exception as e:  # EGL is optional: say why it is missing
        print('  (egl renderer not measured: %s)' % e)
    print('\n== simulator: %.0f s of sim time, tracker sensors at default rates '
          '(camera 20 Hz 640x480, lidar 40 Hz 1081 beams, imu 100 Hz, baro/sonar 10 Hz), '
          'physics 400 Hz' % args.sim_seconds)
    names = [r['renderer'] + (' (ours)' if r['renderer'] == 'raster' else ' (baseline)')
             for r in runs]
    print('  %-28s' % 'ms per simulated second' + ''.join('%18s' % n for n in names))
    for part in runs[0]['ms_per_sim_s']:
        print('  %-28s' % part + ''.join('%18.1f' % r['ms_per_sim_s'][part] for r in runs))
    print('  %-28s' % 'real-time factor' + ''.join('%18.2f' % r['rtf'] for r in runs))
    base = runs[1]['rtf']
    print('  %-28s' % 'gain over TinyRenderer' + ''.join('%17.2fx' % (r['rtf'] / base)
                                                       for r in runs))
    node = [bench_node(args.sim_seconds, 'raster'), bench_node(args.sim_seconds, 'tiny')]
    print('  %-28s%18.2f%18.2f' % ('sim_bridge node under roslaunch', node[0], node[1])
          + '   (real-time factor, rospy publishing included)')
    ok = min(runs[0]['rtf'], node[0]) >= TARGETS['sim_rtf']
    print('  target: real-time factor >= %.1f: %s (core %.2f, node %.2f; TinyRenderer node %.2f,'
          ' gain %.2fx)' % (TARGETS['sim_rtf'], 'MET' if ok else 'NOT MET', runs[0]['rtf'],
                            node[0], node[1], node[0] / node[1]))
    results['sim'] = {'core': runs, 'node_rtf': {'raster': node[0], 'tiny': node[1]}}


SECTIONS = {'sim': section_sim}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--only', default=','.join(SECTIONS), help='comma-separated sections')
    ap.add_argument('--sim-seconds', type=float, default=20.0)
    ap.add_argument('--out', default=os.path.join(ROOT, 'output', 'bench'))
    args = ap.parse_args()
    results = {}
    for name in args.only.split(','):
        if name not in SECTIONS:
            ap.error('unknown section %r (known: %s)' % (name, ', '.join(SECTIONS)))
        SECTIONS[name](args, results)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, 'bench.json')
    with open(path, 'w') as f:
        json.dump(results, f, indent=2)
    print('\nbench results saved to %s' % path)


if __name__ == '__main__':
    main()
