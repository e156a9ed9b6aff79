#!/usr/bin/env python3
"""make bench: each figure printed side by side with its baseline, in one run.

  python bench/bench.py [--only sim,...] [--sim-seconds S] [--out DIR]

Sections:
  ratios  the performance issue's figures, each against its baseline in this run: the whole
        demo (paper; live, 3 laps) against sim.launch alone for the same sim time (CPU s
        per sim s, start-up included; real-time factor); sim.launch against plain
        PyBullet (TinyRenderer, rayTestBatch); each node's CPU against its core work at
        its rate; the machine's calibration (a plain Python loop) on every line.
  perception  Algorithm 1 per 640x480 frame (median, p95) against a scipy.ndimage.label
        implementation of the same algorithm on the same frames; latency from an
        image to its target_position (p95, wall time) in the running system.
  localization  time per 1081-beam scan (median, p95) and ATE of our scan matcher against
        kiss-icp (fed the same levelled scans as z = 0 points) on one recorded flight.
  demo  the whole demo, --demo-runs seeds each: wall time against sim time of the paper-mode
        run and its path errors; live mode at a target speed of 0.5 m/s and its
        tracking_rmse_m; min-max over the runs beside the baseline of main before the
        structure change.
  sim   real-time factor of the headless simulator with the tracker's sensors at their
        default rates, and what each part costs per simulated second; ours (raster
        camera) against PyBullet's plain TinyRenderer camera (and EGL when it loads).
  system  the whole demo (paper, and three live laps at 0.5 m/s) at full sensor rates:
        its real-time factor, each node's CPU seconds per simulated second (psutil) once
        running and over the whole launch; latencies image -> target_position, image ->
        cmd_vel, scan -> slam_out_pose (wall, median and p95) in every shipped world.
  scaling  the simulator's real-time factor against camera resolution, the number of
        vehicles with camera and lidar, and lidar beams, ours beside TinyRenderer; and the
        like-for-like row of gym-pybullet-drones' table (one drone, 64x48 at 24 Hz, 240 Hz
        physics) beside its published 1.3x (TinyRenderer) and 10.8x (OpenGL).
"""
import argparse
import io
import json
import os
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
sys.path.insert(0, os.path.join(ROOT, 'src'))
sys.path.insert(0, ROOT)                   # bench/ as a package: from bench import system
from vision_tracking import launching  # noqa: E402

TARGETS = {'sim_rtf': 2.0, 'scan_median_ms': 1.5, 'demo_rtf': 1.5, 'paper_path_rmse': 0.05,
           'live_tracking_rmse': 0.10, 'detector_median_ms': 1.0, 'detector_speedup': 3.0,
           'latency_p95_ms': 3.0,
           # the whole system (performance issue)
           'system_rtf': 3.0, 'cpu_running': 0.45, 'cpu_launch': 0.60,
           'system_path_rmse': 0.05, 'system_tracking_rmse': 0.08,
           'image_to_target_p95_ms': 3.0, 'image_to_cmd_p95_ms': 10.0,
           'scan_to_pose_p95_ms': 10.0}


def bench_sim(seconds, renderer, params=None):
    """Run the simulator core and the bridge's message building + serialization (what
    rospy.publish does per subscriber) for ``seconds`` of sim time; ``params`` over the
    simulator's defaults."""
    from vision_tracking.sim.messages import Publishers
    from vision_tracking.sim.simulator import SimConfig, Simulator
    cfg = SimConfig(dict(params or {}, renderer=renderer))
    sim = Simulator(cfg)
    buf = io.BytesIO()

    def publish(topic, msg):
        buf.seek(0)
        msg.serialize(buf)

    out = Publishers(cfg, publish, lambda tf: publish('/tf', tf))
    from rosgraph_msgs.msg import Clock
    import genpy
    clock = Clock()
    steps = int(seconds * cfg.physics_rate)
    t0 = time.perf_counter()
    for _ in range(steps):
        readings = sim.step()
        t1 = time.perf_counter()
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
    label = renderer + ('' if (params or {}).get('lidar/caster', 'boxes') == 'boxes'
                        else ' + bullet rays')
    return {'renderer': label, 'sim_s': sim.time, 'wall_s': wall,
            'rtf': sim.time / wall,
            'ms_per_sim_s': {k: 1000.0 * v / sim.time for k, v in costs.items()}}


def bench_node(seconds, renderer):
    """Real-time factor of the real sim_bridge node under roslaunch (no subscribers but
    its own /clock), read from the summary it logs at the end."""
    out = launching.run('sim.launch', ['duration:=%g' % seconds, 'renderer:=%s' % renderer],
                        timeout=600).stdout
    return summary_rtf(out)


def summary_rtf(out):
    """The real-time factor in the last summary sim_bridge logged in ``out`` (its text):
    'simulated in W s wall (real-time factor R'. RuntimeError when there is none."""
    import re
    m = re.findall(r'simulated in ([0-9.]+) s wall \(real-time factor ([0-9.]+)', out)
    if not m:
        raise RuntimeError('no summary from sim_bridge:\n' + out[-2000:])
    return float(m[-1][1])


def section_sim(args, results):
    # ours; plain PyBullet (TinyRenderer camera, rayTestBatch lidar: what a user would
    # write without this package); ours with PyBullet's rays (the lidar's own gain)
    bullet = {'lidar/caster': 'bullet'}
    runs = [bench_sim(args.sim_seconds, 'raster'), bench_sim(args.sim_seconds, 'tiny', bullet),
            bench_sim(args.sim_seconds, 'raster', bullet)]
    try:
        runs.append(bench_sim(args.sim_seconds, 'egl', bullet))
    except Exception as e:  # EGL is optional: say why it is missing
        print('  (egl renderer not measured: %s)' % e)
    print('\n== simulator: %.0f s of sim time, tracker sensors at default rates '
          '(camera 20 Hz 640x480, lidar 40 Hz 1081 beams, imu 100 Hz, baro/sonar 10 Hz), '
          'physics 400 Hz' % args.sim_seconds)
    names = [r['renderer'] + (' (ours)' if r['renderer'] == 'raster' else
                              ' (plain PyBullet)' if r['renderer'].startswith('tiny') else '')
             for r in runs]
    print('  %-28s' % 'ms per simulated second' + ''.join('%26s' % n for n in names))
    for part in runs[0]['ms_per_sim_s']:
        print('  %-28s' % part + ''.join('%26.1f' % r['ms_per_sim_s'][part] for r in runs))
    print('  %-28s' % 'real-time factor' + ''.join('%26.2f' % r['rtf'] for r in runs))
    base = runs[1]['rtf']
    print('  %-28s' % 'gain over plain PyBullet' + ''.join('%25.2fx' % (r['rtf'] / base)
                                                         for r in runs))
    node = [bench_node(args.sim_seconds, 'raster'), bench_node(args.sim_seconds, 'tiny')]
    print('  %-28s%18.2f%18.2f' % ('sim_bridge node under roslaunch', node[0], node[1])
          + '   (real-time factor, rospy publishing included)')
    ok = min(runs[0]['rtf'], node[0]) >= TARGETS['sim_rtf']
    print('  target: real-time factor >= %.1f: %s (core %.2f, node %.2f; TinyRenderer node %.2f,'
          ' gain %.2fx)' % (TARGETS['sim_rtf'], 'MET' if ok else 'NOT MET', runs[0]['rtf'],
                            node[0], node[1], node[0] / node[1]))
    results['sim'] = {'core': runs, 'node_rtf': {'raster': node[0], 'tiny': node[1]}}


def sim_frames(n_seconds=10.0):
    """Camera frames of the target flying its rectangle under the tracker (RGB)."""
    from vision_tracking.control.driver import PathDriver, target_path
    from vision_tracking.scripted_flights import fly_target
    from vision_tracking.sim.simulator import SimConfig, Simulator
    sim = Simulator(SimConfig({'tracker': {'sensors': ['camera']},
                               'camera': {'encoding': 'rgb8'}}))
    try:
        driver = PathDriver(target_path(path='rectangle'), 0.5, 0.3)
        return [f[1] for f in fly_target(sim, driver, n_seconds)]
    finally:
        sim.close()


def scipy_algorithm1(rgb, level, rank, min_area):
    """Baseline: the same Algorithm 1 with numpy and scipy.ndimage.label (8-connected)."""
    import numpy as np
    from scipy import ndimage
    gray = np.rint(rgb @ np.array([0.299, 0.587, 0.114])).astype(np.uint8)
    F = ~(gray > level * 255)
    labels, n = ndimage.label(F, structure=np.ones((3, 3), bool))
    sizes = np.bincount(labels.ravel())[1:]
    keep = np.nonzero(sizes >= min_area)[0]
    if len(keep) < rank:
        return None
    i = keep[np.argsort(-sizes[keep], kind='stable')][rank - 1]
    vv, uu = np.nonzero(labels == i + 1)
    return uu.mean(), vv.mean(), sizes[i]


def time_each(fn, frames, repeat=3):
    import numpy as np
    ts = []
    for _ in range(repeat):
        for f in frames:
            t = time.perf_counter()
            fn(f)
            ts.append(time.perf_counter() - t)
    return float(np.median(ts) * 1e3), float(np.percentile(ts, 95) * 1e3)


def bench_latency(seconds=20.0):
    """Wall latency from an image's arrival to its target_position's, seen by one
    subscriber of both, with sim + perception (pinhole) + target driver running."""
    import subprocess
    import threading
    import numpy as np
    launch = launching.popen('perception_bench.launch', stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    os.environ['ROS_MASTER_URI'] = launch.env['ROS_MASTER_URI']
    try:
        import rospy
        from geometry_msgs.msg import PointStamped
        from sensor_msgs.msg import Image
        from bench.system import wait_for_sim_time_param
        wait_for_sim_time_param()
        rospy.init_node('bench_latency', disable_signals=True)
        lock = threading.Lock()
        img_t, pos_t = {}, {}

        def on_img(m):
            with lock:
                img_t[m.header.stamp.to_nsec()] = time.perf_counter()

        def on_pos(m):
            with lock:
                pos_t[m.header.stamp.to_nsec()] = time.perf_counter()
        rospy.Subscriber('/tracker/downward_cam/camera/image', Image, on_img, queue_size=5,
                         buff_size=2 ** 24)
        rospy.Subscriber('/tracker/target_position', PointStamped, on_pos, queue_size=50)
        t_end = time.time() + 120
        while time.time() < t_end and rospy.get_time() < seconds:
            time.sleep(0.2)
        with lock:
            lat = [1e3 * (pos_t[k] - img_t[k]) for k in pos_t if k in img_t]
        return (float(np.median(lat)), float(np.percentile(lat, 95)), len(lat)) if lat \
            else (float('nan'), float('nan'), 0)
    finally:
        launch.terminate()
        launch.wait(30)


def section_perception(args, results):
    from vision_tracking.perception.detector import SCHEMA, algorithm1, to_gray
    frames = sim_frames()
    p = SCHEMA.resolve()             # the paper's level, connectivity, R and min_area
    def ours(f):
        return algorithm1(to_gray(f, 'rgb8'), p.level, p.connectivity, p.rank, p.min_area)
    agree = 0
    for f in frames:
        a, b = ours(f), scipy_algorithm1(f, p.level, p.rank, p.min_area)
        agree += bool(a.found and b is not None and abs(a.u - b[0]) < 1e-6
                      and abs(a.v - b[1]) < 1e-6 and a.area == b[2])
    o_med, o_p95 = time_each(ours, frames)
    s_med, s_p95 = time_each(lambda f: scipy_algorithm1(f, p.level, p.rank, p.min_area),
                             frames, repeat=1)
    print('\n== perception: Algorithm 1 on %d frames 640x480 rgb8 (level 0.5, 8-connected, '
          'R 2); both agree on %d of %d' % (len(frames), agree, len(frames)))
    print('  %-28s%18s%26s' % ('ms per frame', 'ours (cv2 BBDT)', 'scipy.ndimage (baseline)'))
    print('  %-28s%18.3f%26.3f' % ('median', o_med, s_med))
    print('  %-28s%18.3f%26.3f' % ('p95', o_p95, s_p95))
    speed = s_med / o_med
    ok = o_med <= TARGETS['detector_median_ms'] and speed >= TARGETS['detector_speedup']
    print('  target: median <= %.1f ms and >= %.0fx faster: %s (%.3f ms, %.1fx)'
          % (TARGETS['detector_median_ms'], TARGETS['detector_speedup'],
             'MET' if ok else 'NOT MET', o_med, speed))
    med, p95, n = bench_latency()
    ok = p95 <= TARGETS['latency_p95_ms']
    print('  latency image -> target_position (wall, %d frames): median %.2f ms, p95 %.2f ms; '
          'target p95 <= %.0f ms: %s' % (n, med, p95, TARGETS['latency_p95_ms'],
                                         'MET' if ok else 'NOT MET'))
    results['perception'] = {'frames': len(frames), 'agree': agree,
                             'ours_ms': [o_med, o_p95], 'scipy_ms': [s_med, s_p95],
                             'latency_ms': {'median': med, 'p95': p95, 'n': n}}


def record_flight():
    """The tracker's scans on a 2 m square at 0.5 m/s and a 90 deg yaw turn (sim core)."""
    import math
    from vision_tracking.scripted_flights import fly_tracker, tracker_square
    from vision_tracking.sim.simulator import SimConfig, Simulator
    sim = Simulator(SimConfig({'tracker': {'sensors': ['lidar', 'imu']},
                               'target': {'spawn': [-7, 5, 0.3, 0]}}))
    try:
        rec = fly_tracker(sim, tracker_square(), final_yaw_turn=math.pi / 2)
        lid, mount = sim.cfg.lidar, sim.cfg.lidar_mount
        spawn = sim.cfg.vehicles['tracker']['spawn']
        return rec, lid, mount, spawn
    finally:
        sim.close()


def scans_with_attitude(rec):
    """(t, ranges, position, roll, pitch) of each recorded scan, with the attitude of the
    last IMU reading at or before it (the IMU's, noisy): a scan matcher's inputs."""
    from vision_tracking.geometry import matrix_to_rpy, quat_to_matrix
    imu, i = rec['imu'], 0
    for t, ranges, pos, _ in rec['scan']:
        while i + 1 < len(imu) and imu[i + 1][0] <= t + 1e-9:
            i += 1
        roll, pitch, _ = matrix_to_rpy(quat_to_matrix(imu[i][1].quat))
        yield t, ranges, pos, roll, pitch


def run_matcher(levelled, spawn):
    import numpy as np
    from vision_tracking.estimation.scan_matcher import ScanMatcher
    m = ScanMatcher(None, (spawn[0], spawn[1], spawn[3]))
    poses, times = [], []
    for t, pts in levelled:
        t0 = time.perf_counter()
        r = m.process(t, pts)
        times.append(time.perf_counter() - t0)
        poses.append(r.pose[:2])
    return np.array(poses), np.array(times)


def run_kiss(levelled, spawn, voxel_size):
    import math
    import numpy as np
    from kiss_icp.config import KISSConfig
    from kiss_icp.kiss_icp import KissICP
    cfg = KISSConfig()
    cfg.data.max_range, cfg.data.min_range, cfg.data.deskew = 30.0, 0.1, False
    cfg.mapping.voxel_size = voxel_size
    cfg.registration.max_num_threads = 1
    k = KissICP(cfg)
    c, s = math.cos(spawn[3]), math.sin(spawn[3])
    poses, times = [], []
    for t, pts in levelled:
        P = np.column_stack([pts, np.zeros(len(pts))])
        t0 = time.perf_counter()
        k.register_frame(P, np.zeros(len(P)))
        times.append(time.perf_counter() - t0)
        T = k.last_pose
        poses.append((spawn[0] + c * T[0, 3] - s * T[1, 3], spawn[1] + s * T[0, 3] + c * T[1, 3]))
    return np.array(poses), np.array(times)


def section_localization(args, results):
    import numpy as np
    from vision_tracking.estimation.scan_matcher import level_points
    rec, lid, mount, spawn = record_flight()
    angles = lid.angle_min + lid.increment * np.arange(lid.beams)
    levelled, truth = [], []
    for t, ranges, pos, roll, pitch in scans_with_attitude(rec):
        levelled.append((t, level_points(angles, ranges, lid.range_min, lid.range_max,
                                         mount.R, mount.t, roll, pitch)))
        truth.append(pos[:2])
    truth = np.array(truth)
    rows = [('ours (point-to-line, scan-to-map)', run_matcher(levelled, spawn))]
    rows.append(('kiss-icp, voxel 0.3 m (its default)', run_kiss(levelled, spawn, 0.3)))
    rows.append(('kiss-icp, voxel 0.1 m (its best here)', run_kiss(levelled, spawn, 0.1)))
    print('\n== localization: %d scans of 1081 beams (2 m square at 0.5 m/s, 90 deg turn; '
          'same levelled points for both; one thread)' % len(levelled))
    print('  %-40s%12s%12s%14s' % ('', 'median ms', 'p95 ms', 'ATE [cm]'))
    out = {}
    for name, (poses, times) in rows:
        ate = float(np.sqrt(np.mean(np.sum((poses - truth) ** 2, axis=1))))
        med, p95 = float(np.median(times) * 1e3), float(np.percentile(times, 95) * 1e3)
        out[name] = {'median_ms': med, 'p95_ms': p95, 'ate_m': ate}
        print('  %-40s%12.2f%12.2f%14.3f' % (name, med, p95, ate * 100))
    ours = out[rows[0][0]]
    best_kiss = min(v['ate_m'] for k, v in out.items() if k.startswith('kiss'))
    ok = ours['median_ms'] <= TARGETS['scan_median_ms'] and ours['ate_m'] <= best_kiss
    print('  target: median <= %.1f ms and ATE no worse than kiss-icp\'s: %s (%.2f ms, '
          '%.3f cm vs %.3f cm)' % (TARGETS['scan_median_ms'], 'MET' if ok else 'NOT MET',
                                  ours['median_ms'], ours['ate_m'] * 100, best_kiss * 100))
    results['localization'] = out


def run_demo(args, name, *launch_args):
    out = os.path.join(args.out, name)
    os.makedirs(out, exist_ok=True)
    t0 = time.time()
    launching.run('demo.launch', ['output_dir:=%s' % out] + list(launch_args), timeout=900)
    with open(os.path.join(out, 'metrics.json')) as f:
        m = json.load(f)
    m['launch_wall_s'] = time.time() - t0
    return m


# The figures of main before the structure change (session 7: five paper runs, nine live
# runs), printed beside this run's: paper path_rmse (one way, tracker -> target path; the
# old path_rmse_m), live tracking_rmse_m, the paper demo's real-time factor.
BASELINE = {'path_rmse_tracker_to_target_m': (0.047, 0.048), 'tracking_rmse_m': (0.057, 0.067),
            'real_time_factor': (1.6, 1.9)}


def section_demo(args, results):
    seeds = range(args.demo_runs)
    paper = [run_demo(args, 'demo_paper_%d' % k, 'mode:=paper', 'path:=rectangle',
                      'seed:=%d' % k) for k in seeds]
    live = [run_demo(args, 'demo_live_%d' % k, 'mode:=live', 'path:=rectangle',
                     'target_speed:=0.5', 'seed:=%d' % k) for k in seeds]
    print('\n== demo (headless, this machine; seeds %s: min-max over the runs)'
          % ', '.join(map(str, seeds)))
    print('  %-34s%20s%20s%16s' % ('', 'paper, rect.', 'live, 0.5 m/s', 'baseline'))

    def spread(runs, k):
        v = [r.get(k) for r in runs if isinstance(r.get(k), (int, float))]
        if not v:
            return 'n/a'
        return '%.4f' % v[0] if len(v) == 1 or min(v) == max(v) else \
            '%.4f-%.4f' % (min(v), max(v))
    for k in ('success', 'sim_duration_s', 'wall_duration_s', 'real_time_factor',
              'path_rmse_tracker_to_target_m', 'path_rmse_m', 'path_coverage',
              'tracking_rmse_m', 'tracked_fraction', 'acquisition_delay_s', 'following_rmse_m',
              'slam_ate_m', 'target_estimate_rmse_m'):
        base = '%.3f-%.3f' % BASELINE[k] if k in BASELINE else ''
        if k == 'success':
            row = ['%d/%d' % (sum(bool(r.get(k)) for r in runs), len(runs))
                   for runs in (paper, live)]
        else:
            row = [spread(paper, k), spread(live, k)]
        print('  %-34s%20s%20s%16s' % (k, row[0], row[1], base))
    print('  %-34s%20s%20s' % ('roslaunch wall time incl. start-up [s]',
                               spread(paper, 'launch_wall_s'), spread(live, 'launch_wall_s')))
    def worst(runs, k, f):
        return f(r[k] for r in runs)
    checks = [('paper path_rmse (tracker -> target path) <= %.2f' % TARGETS['paper_path_rmse'],
               worst(paper, 'path_rmse_tracker_to_target_m', max) <= TARGETS['paper_path_rmse'],
               worst(paper, 'path_rmse_tracker_to_target_m', max)),
              ('live tracking_rmse_m <= %.2f at 0.5 m/s' % TARGETS['live_tracking_rmse'],
               worst(live, 'tracking_rmse_m', max) <= TARGETS['live_tracking_rmse'],
               worst(live, 'tracking_rmse_m', max)),
              ('paper demo >= %.1fx real time' % TARGETS['demo_rtf'],
               worst(paper, 'real_time_factor', min) >= TARGETS['demo_rtf'],
               worst(paper, 'real_time_factor', min)),
              ('every run a success', all(r['success'] for r in paper + live),
               '%d/%d' % (sum(bool(r['success']) for r in paper + live),
                          len(paper + live)))]
    for name, ok, v in checks:
        print('  target: %s: %s (%s)' % (name, 'MET' if ok else 'NOT MET',
                                         v if isinstance(v, str) else 'worst run %.4f' % v))
    results['demo'] = {'paper': paper, 'live': live}


def section_system(args, results):
    from bench import system
    runs = {'paper': system.cpu_run(os.path.join(args.out, 'system_paper'), 'mode:=paper'),
            'live': system.cpu_run(os.path.join(args.out, 'system_live'), 'mode:=live',
                                   'target_speed:=0.5', 'repeats:=3')}
    print('\n== whole system: demo.launch at full sensor rates (camera 20 Hz 640x480, lidar '
          '40 Hz 1081 beams, IMU 100 Hz), as fast as it goes; paper rectangle, live 3 laps '
          'at 0.5 m/s')
    print('  CPU seconds per simulated second (psutil, user + system): once running '
          '(clock start .. the run is over) | whole launch (start-up and final evaluation '
          'included)')
    names = sorted(set(runs['paper'][1]) | set(runs['live'][1]),
                   key=lambda n: -runs['live'][1].get(n, (0, 0))[0])
    print('  %-40s%22s%22s' % ('node', 'paper', 'live'))
    sim = {k: r[0]['sim_duration_s'] for k, r in runs.items()}
    totals = {}
    for k, (m, nodes, wall) in runs.items():
        run = sum(v[0] for v in nodes.values()) / sim[k]
        whole = sum(v[1] for v in nodes.values()) / sim[k]
        totals[k] = (run, whole)
    for n in names:
        cells = []
        for k in ('paper', 'live'):
            v = runs[k][1].get(n)
            cells.append('%9.3f | %-9.3f' % (v[0] / sim[k], v[1] / sim[k]) if v else 'n/a')
        print('  %-40s%22s%22s' % (n, cells[0], cells[1]))
    print('  %-40s%22s%22s' % ('total', '%9.3f | %-9.3f' % totals['paper'],
                               '%9.3f | %-9.3f' % totals['live']))
    print('  %-40s%22s%22s' % ('real-time factor (evaluator)',
                               '%.2f' % runs['paper'][0]['real_time_factor'],
                               '%.2f' % runs['live'][0]['real_time_factor']))
    print('  %-40s%22s%22s' % ('final evaluation (figures), CPU s',
                               '%.2f' % runs['paper'][0]['evaluation_cpu_s'],
                               '%.2f' % runs['live'][0]['evaluation_cpu_s']))
    print('  %-40s%22s%22s' % ('sim s, launch wall s',
                               '%.1f, %.1f' % (sim['paper'], runs['paper'][2]),
                               '%.1f, %.1f' % (sim['live'], runs['live'][2])))
    pm, lm = runs['paper'][0], runs['live'][0]
    print('  %-40s%22s%22s' % ('path_rmse_tracker_to_target_m | tracking_rmse_m',
                               '%.4f' % pm['path_rmse_tracker_to_target_m'],
                               '%.4f' % lm['tracking_rmse_m']))
    lat = {}
    for world in sorted(f[:-5] for f in os.listdir(os.path.join(ROOT, 'config', 'worlds'))
                        if f.endswith('.yaml')):
        lat[world] = system.latency_run(os.path.join(args.out, 'system_latency_' + world),
                                        'mode:=live', 'target_speed:=0.5',
                                        'world:=%s' % world, 'max_rtf:=1')
    print('  latency (wall, ms; a live lap at 0.5 m/s in real time, as a real drone\'s data '
          'comes: one more subscriber of each topic)')
    print('  %-30s' % '' + ''.join('%26s' % w for w in lat))
    for k in next(iter(lat.values())):
        print('  %-30s' % k + ''.join('%26s' % ('median %.2f p95 %.2f (%d)' % lat[w][k])
                                      for w in lat))
    def worst(k):
        return max(lat[w][k][1] for w in lat)
    checks = [
        ('paper and live >= %.1fx real time' % TARGETS['system_rtf'],
         min(pm['real_time_factor'], lm['real_time_factor']) >= TARGETS['system_rtf'],
         '%.2f, %.2f' % (pm['real_time_factor'], lm['real_time_factor'])),
        ('CPU once running <= %.2f s per sim s' % TARGETS['cpu_running'],
         max(t[0] for t in totals.values()) <= TARGETS['cpu_running'],
         '%.3f, %.3f' % (totals['paper'][0], totals['live'][0])),
        ('CPU over the whole launch <= %.2f s per sim s' % TARGETS['cpu_launch'],
         max(t[1] for t in totals.values()) <= TARGETS['cpu_launch'],
         '%.3f, %.3f' % (totals['paper'][1], totals['live'][1])),
        ('paper path_rmse <= %.2f, live tracking_rmse_m <= %.2f'
         % (TARGETS['system_path_rmse'], TARGETS['system_tracking_rmse']),
         pm['path_rmse_tracker_to_target_m'] <= TARGETS['system_path_rmse'] and
         lm['tracking_rmse_m'] <= TARGETS['system_tracking_rmse'],
         '%.4f, %.4f' % (pm['path_rmse_tracker_to_target_m'], lm['tracking_rmse_m'])),
        ('image -> target_position p95 <= %.0f ms' % TARGETS['image_to_target_p95_ms'],
         worst('image -> target_position') <= TARGETS['image_to_target_p95_ms'],
         '%.2f' % worst('image -> target_position')),
        ('image -> cmd_vel p95 <= %.0f ms' % TARGETS['image_to_cmd_p95_ms'],
         worst('image -> cmd_vel (following)') <= TARGETS['image_to_cmd_p95_ms'],
         '%.2f' % worst('image -> cmd_vel (following)')),
        ('scan -> slam_out_pose p95 <= %.0f ms in every world' % TARGETS['scan_to_pose_p95_ms'],
         worst('scan -> slam_out_pose') <= TARGETS['scan_to_pose_p95_ms'],
         '%.2f' % worst('scan -> slam_out_pose'))]
    for name, ok, v in checks:
        print('  target: %s: %s (%s)' % (name, 'MET' if ok else 'NOT MET', v))
    results['system'] = {
        k: {'metrics': r[0], 'launch_wall_s': r[2], 'cpu_s_per_sim_s': {
            n: [v[0] / sim[k], v[1] / sim[k]] for n, v in r[1].items()},
            'total': list(totals[k])} for k, r in runs.items()}
    results['system']['latency_ms'] = lat


# the performance issue's acceptance: ratios measured side by side in this run
RATIO_TARGETS = {'demo_cpu_over_sim': 1.5, 'demo_rtf_over_sim': 0.75,
                 'sim_over_plain_pybullet': 8.0, 'plumbing_over_work': 2.0}


def core_work(args):
    """CPU s per sim s of each node's core work at its rate, measured here on one thread:
    the simulator core (physics, camera, lidar, other sensors; message building and
    serialization are plumbing), Algorithm 1 on the demo's mono8 frames at the camera's
    20 Hz, levelling and matching a scan at the lidar's 40 Hz. Means, not medians: CPU
    adds up."""
    import numpy as np
    from vision_tracking.estimation.scan_matcher import ScanMatcher, level_points
    from vision_tracking.perception.detector import SCHEMA, algorithm1, to_gray
    sim = bench_sim(args.sim_seconds, 'raster')
    ms = sim['ms_per_sim_s']
    bridge = sum(v for k, v in ms.items() if k not in ('publishing', 'loop overhead')) / 1e3
    p = SCHEMA.resolve()
    grays = [to_gray(f, 'rgb8') for f in sim_frames(5.0)]
    ts = []
    for _ in range(3):
        for g in grays:
            t0 = time.perf_counter()
            algorithm1(to_gray(g, 'mono8'), p.level, p.connectivity, p.rank, p.min_area)
            ts.append(time.perf_counter() - t0)
    detector = float(np.mean(ts)) * 20.0
    rec, lid, mount, spawn = record_flight()
    angles = lid.angle_min + lid.increment * np.arange(lid.beams)
    m = ScanMatcher(None, (spawn[0], spawn[1], spawn[3]))
    ts = []
    for t, ranges, _, roll, pitch in scans_with_attitude(rec):
        t0 = time.perf_counter()
        m.process(t, level_points(angles, ranges, lid.range_min, lid.range_max, mount.R,
                                  mount.t, roll, pitch))
        ts.append(time.perf_counter() - t0)
    matcher = float(np.mean(ts)) * 40.0
    return {'sim_bridge': bridge, 'tracker/target_detector': detector,
            'tracker/scan_matcher': matcher}, sim


def section_ratios(args, results):
    """The whole demo against the simulator alone, the simulator alone against plain
    PyBullet, each node's CPU against its work: ratios of runs made side by side here."""
    from bench import system
    calib = system.calibration()
    cal = 'calibration: 5M "s += i * i" in %.2f s' % calib
    runs, drift = {}, {}
    for mode, extra in (('paper', ['mode:=paper']),
                        ('live', ['mode:=live', 'target_speed:=0.5', 'repeats:=3'])):
        def pair():
            m, nodes, wall = system.cpu_run(os.path.join(args.out, 'ratios_demo_' + mode),
                                            *extra)
            sim_s = m['sim_duration_s']
            alone = system.sim_alone_run(os.path.join(args.out, 'ratios_sim_' + mode), sim_s)
            return {'demo': {'sim_s': sim_s, 'rtf': m['real_time_factor'],
                             'cpu_running': sum(v[0] for v in nodes.values()) / sim_s,
                             'cpu_launch': sum(v[1] for v in nodes.values()) / sim_s,
                             'nodes': {n: v[0] / sim_s for n, v in nodes.items()},
                             'success': m.get('success')},
                    'sim': alone}
        runs[mode], drift[mode] = steady_pair(pair, system.calibration)
    # plain PyBullet and sim.launch alone, three pairs back to back: the median pair's
    pairs = []
    for _ in range(3):
        (p, n), d = bracketed(lambda: (bench_sim(args.sim_seconds, 'tiny',
                                                 {'lidar/caster': 'bullet'}),
                                       bench_node(args.sim_seconds, 'raster')),
                              system.calibration)
        pairs.append((n / p['rtf'], p, n, d))
    pairs.sort(key=lambda x: x[0])
    _, plain, node_rtf, drift['plain_pybullet'] = pairs[1]
    work, ours = core_work(args)
    print('\n== ratios, measured side by side in this run (%s)' % cal)
    print('  demo.launch against sim.launch alone (the same sensors and rates, for the '
          'demo\'s sim time; nobody subscribed)')
    print('  %-44s%26s%26s' % ('', 'paper', 'live, 3 laps 0.5 m/s'))

    def row(name, f):
        print('  %-44s%26s%26s' % (name, f(runs['paper']), f(runs['live'])))
    row('sim s', lambda r: '%.1f' % r['demo']['sim_s'])
    for k, what in (('cpu_launch', 'CPU s per sim s, whole launch'),
                    ('cpu_running', 'CPU s per sim s, clock running')):
        row(what + ': demo | sim', lambda r: '%.3f | %.3f' % (r['demo'][k], r['sim'][k]))
    row('  ratio (target <= %.1f, whole launch)' % RATIO_TARGETS['demo_cpu_over_sim'],
        lambda r: '%.2f | %.2f' % (r['demo']['cpu_launch'] / r['sim']['cpu_launch'],
                                   r['demo']['cpu_running'] / r['sim']['cpu_running']))
    row('real-time factor: demo | sim', lambda r: '%.2f | %.2f' % (r['demo']['rtf'],
                                                                   r['sim']['rtf']))
    row('  ratio (target >= %.2f)' % RATIO_TARGETS['demo_rtf_over_sim'],
        lambda r: '%.2f' % (r['demo']['rtf'] / r['sim']['rtf']))
    gain = node_rtf / plain['rtf']
    print('  the machine\'s speed during each measured pair (calibration after / before - 1; '
          'beyond %.0f %% a pair was measured again): %s' % (
              100 * MAX_DRIFT, ', '.join('%s %+.0f %%' % (k, 100 * v) for k, v in drift.items())))
    print('  sim.launch / plain PyBullet, the three pairs: %s'
          % ', '.join('%.2f' % x[0] for x in pairs))
    print('  sim.launch alone against plain PyBullet (TinyRenderer 640x480 20 Hz, rayTestBatch '
          '1081 beams 40 Hz, 400 Hz physics, the same messages built and serialized): '
          'real-time factor %.2f vs %.2f: %.2fx (target >= %.0fx); our core alone %.2f'
          % (node_rtf, plain['rtf'], gain, RATIO_TARGETS['sim_over_plain_pybullet'],
             ours['rtf']))
    print('  each node, live: CPU s per sim s once running against its core work at its rate '
          '(measured here, one thread)')
    print('  %-36s%12s%12s%22s' % ('node', 'CPU', 'work', 'plumbing / work'))
    live = runs['live']['demo']['nodes']
    plumbing = {}
    for n in sorted(live, key=lambda k: -live[k]):
        w = work.get(n)
        if w:
            plumbing[n] = (live[n] - w) / w
        print('  %-36s%12.3f%12s%22s' % (n, live[n], '%.3f' % w if w else '-',
                                          '%.2f' % plumbing[n] if w else
                                          '(work: microseconds)'))
    import subprocess
    costs = json.loads(subprocess.run([sys.executable, os.path.join(ROOT, 'bench',
                                                                   'msgcost.py')],
                                      stdout=subprocess.PIPE, text=True,
                                      timeout=600).stdout.strip().splitlines()[-1])
    print('  rospy per message received (us CPU of the subscriber process, 200 Hz, nothing '
          'done with it): ' + ', '.join('%s %.0f' % kv for kv in costs.items()))
    print('  (so /clock at 50 Hz alone costs a rospy node %.1f ms per sim s, and a scan at '
          '40 Hz, the IMU at 100 Hz and the /tf traffic as much again per subscriber)'
          % (50 * costs['clock'] / 1e3))
    floor = demo_floor(runs, work, costs)
    print('  the floor of this design (the simulator alone, once running, + the nodes\' core '
          'work + /clock at %.0f Hz into each of the %d other rospy nodes, nothing else): '
          'paper %.3f, live %.3f CPU s per sim s: %.2f | %.2f x the simulator alone (the '
          'target %.1f lies %s it)' % (floor['clock_hz'], floor['nodes'], floor['paper'],
                                       floor['live'], floor['paper_ratio'],
                                       floor['live_ratio'], RATIO_TARGETS['demo_cpu_over_sim'],
                                       'below' if min(floor['paper_ratio'], floor['live_ratio'])
                                       > RATIO_TARGETS['demo_cpu_over_sim'] else 'above'))
    print('  with no plumbing at all (no /clock, no message: the simulator alone and the '
          "nodes' core work): paper %.2f, live %.2f x the simulator alone"
          % (floor['paper_work_only_ratio'], floor['live_work_only_ratio']))
    whole = demo_plumbing(runs, work)
    print("  the whole demo's plumbing over its work, once running (the work: %.3f CPU s per "
          "sim s; the performance issue's slow machine: about 3.3): paper %.2f, live %.2f"
          % (sum(work.values()), whole['paper'], whole['live']))
    checks = [
        ('demo CPU per sim s <= %.1fx the simulator alone\'s (whole launch)'
         % RATIO_TARGETS['demo_cpu_over_sim'],
         max(r['demo']['cpu_launch'] / r['sim']['cpu_launch'] for r in runs.values()) <=
         RATIO_TARGETS['demo_cpu_over_sim'],
         ', '.join('%s %.2f' % (k, r['demo']['cpu_launch'] / r['sim']['cpu_launch'])
                   for k, r in runs.items())),
        ('demo real-time factor >= %.2fx the simulator alone\'s'
         % RATIO_TARGETS['demo_rtf_over_sim'],
         min(r['demo']['rtf'] / r['sim']['rtf'] for r in runs.values()) >=
         RATIO_TARGETS['demo_rtf_over_sim'],
         ', '.join('%s %.2f' % (k, r['demo']['rtf'] / r['sim']['rtf'])
                   for k, r in runs.items())),
        ('sim.launch >= %.0fx plain PyBullet' % RATIO_TARGETS['sim_over_plain_pybullet'],
         gain >= RATIO_TARGETS['sim_over_plain_pybullet'], '%.2fx' % gain),
        ('no measured node spends more than %.0fx its work in plumbing'
         % RATIO_TARGETS['plumbing_over_work'],
         max(plumbing.values()) <= RATIO_TARGETS['plumbing_over_work'],
         ', '.join('%s %.2f' % kv for kv in plumbing.items()))]
    for name, ok, v in checks:
        print('  target: %s: %s (%s; %s)' % (name, 'MET' if ok else 'NOT MET', v, cal))
    results['ratios'] = {'calibration_s': calib, 'runs': runs, 'plain_pybullet_rtf':
                         plain['rtf'], 'sim_node_rtf': node_rtf, 'core_rtf': ours['rtf'],
                         'work': work, 'plumbing_over_work': plumbing,
                         'rospy_us_per_message': costs, 'floor': floor,
                         'demo_plumbing_over_work': whole, 'drift': drift,
                         'sim_over_plain_pairs': [x[0] for x in pairs],
                         'met': {name: ok for name, ok, _ in checks}}


def demo_floor(runs, work, costs):
    """The least the demo could cost in CPU s per sim s as it is built (rospy nodes, one
    process each, as #25's respawns need): the simulator alone once its clock runs, plus
    the measured core work of the nodes beside the bridge, plus /clock at its rate into
    every other rospy node of the pipeline (what a rospy node pays before it takes any
    input). Against the simulator alone: a ratio target below it cannot be met without
    fewer processes or cheaper work."""
    from vision_tracking.sim import pacing
    hz = pacing.SCHEMA.resolve().clock_rate
    nodes = [n for n in runs['live']['demo']['nodes']
             if n.split('/')[-1] in ('scan_matcher', 'target_detector', 'target_localizer',
                                     'trajectory_follower', 'evaluator', 'target_driver')]
    work_only = sum(w for n, w in work.items() if n != 'sim_bridge')
    extra = work_only + len(nodes) * hz * costs['clock'] * 1e-6
    out = {'clock_hz': hz, 'nodes': len(nodes)}
    for mode in ('paper', 'live'):
        sim = runs[mode]['sim']['cpu_running']
        out[mode] = sim + extra
        out[mode + '_ratio'] = (sim + extra) / sim
        # no plumbing at all: the simulator alone and the nodes' core work
        out[mode + '_work_only_ratio'] = (sim + work_only) / sim
    return out


#: a pair of runs is measured again (once) when the machine's speed changed more than this
#: between its start and its end (calibration after / before - 1): the host's load varies
MAX_DRIFT = 0.25


def bracketed(measure, calibration):
    """``measure()`` between two ``calibration()`` s: (its result, the machine's drift
    meanwhile: after / before - 1)."""
    c0 = calibration()
    result = measure()
    return result, calibration() / c0 - 1.0


def steady_pair(measure, calibration):
    """``bracketed(measure, calibration)``, measured again once when the drift is beyond
    MAX_DRIFT: (its result, its drift) of the steadier one."""
    best = bracketed(measure, calibration)
    if abs(best[1]) > MAX_DRIFT:
        best = min(best, bracketed(measure, calibration), key=lambda r: abs(r[1]))
    return best


def demo_plumbing(runs, work):
    """The whole demo's plumbing over its work, once the clock runs, per mode: its CPU s per
    sim s beyond the measured core work (the simulator's without publishing, scan
    matching, Algorithm 1) over that work. The performance issue measured about 3.3 on its
    slow machine (all nodes 1.91 against a simulator core of 0.44 and a matching of
    0.04 x 40 Hz of work: "the plumbing costs three times the work")."""
    total = sum(work.values())
    return {mode: (runs[mode]['demo']['cpu_running'] - total) / total for mode in runs}


# gym-pybullet-drones' README: one drone with 64x48 vision at 24 Hz, 240 Hz physics
GYM_PUBLISHED = {'tiny': 1.3, 'opengl': 10.8}


def section_scaling(args, results):
    s = args.scaling_seconds
    both = ('raster', 'tiny')
    table = {}

    def row(name, params, renderers=both):
        table[name] = {r: bench_sim(s, r, params)['rtf'] for r in renderers}
        cells = ''.join('%14.2f' % table[name][r] if r in table[name] else '%14s' % '-'
                        for r in both)
        print('  %-44s%s' % (name, cells), flush=True)
    print('\n== simulator scaling: real-time factor (sim core and message building, %g s '
          'of sim time each; tracker sensors at default rates unless said)' % s)
    print('  %-44s%14s%14s' % ('', 'raster (ours)', 'TinyRenderer'))
    for w, h in ((64, 48), (160, 120), (320, 240), (640, 480), (1280, 960)):
        row('camera %dx%d' % (w, h), {'camera': {'width': w, 'height': h}})
    cam_lidar = ['camera', 'lidar']
    for n in (1, 2, 4):
        more = [{'ns': 'uav%d' % (i + 2), 'spawn': [-4.0 + 1.2 * i, 1.5, 2.2, 0.0],
                 'sensors': cam_lidar} for i in range(n - 1)]
        row('%d vehicle%s with camera and lidar' % (n, 's' if n > 1 else ''),
            {'tracker': {'sensors': cam_lidar}, 'vehicles': more})
    for beams in (270, 1081, 2160):
        row('lidar %d beams' % beams, {'lidar': {'beams': beams}}, ('raster',))
    gym = {'physics_rate': 240.0, 'camera': {'rate': 24.0, 'width': 64, 'height': 48},
           'tracker': {'sensors': ['camera']}}
    row('gym-pybullet-drones row: 1 drone, 64x48 24 Hz, 240 Hz physics', gym)
    print('  %-44s%14s%14.2f   (OpenGL: %.1f)' % ('  gym-pybullet-drones, published', '-',
                                                 GYM_PUBLISHED['tiny'], GYM_PUBLISHED['opengl']))
    results['scaling'] = {'sim_seconds': s, 'rtf': table, 'gym_published': GYM_PUBLISHED}


SECTIONS = {'ratios': section_ratios, 'sim': section_sim, 'perception': section_perception,
            'localization': section_localization, 'demo': section_demo,
            'system': section_system, 'scaling': section_scaling}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--only', default=','.join(SECTIONS), help='comma-separated sections')
    ap.add_argument('--sim-seconds', type=float, default=20.0)
    ap.add_argument('--demo-runs', type=int, default=3, help='seeds per demo mode')
    ap.add_argument('--scaling-seconds', type=float, default=5.0,
                    help='sim s per scaling row')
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
