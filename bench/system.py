"""The whole system's cost, for make bench: each node's CPU time per simulated second and
the latencies through the pipeline, measured on demo.launch runs.

CPU (psutil, user + system, each process of the launch sampled every 0.1 s): once running
(from the clock's start, the bridge's "starting the clock", to the end of the run, the
evaluator's "the run is over") and over the whole launch (start-up and the final
evaluation, metrics and figures, included), divided by the simulated time; the final
evaluation's CPU seconds (all processes, from the end of the run to the evaluator's
results) on their own.
Latencies (wall, one extra subscriber in the bench process, a separate run): an image's
arrival to its target_position's, to the command made on it (the follower's ~setpoint,
published with each cmd_vel and stamped with the estimate's stamp when it acts on one),
and a scan's arrival to its slam_out_pose's.
"""
import json
import os
import subprocess
import sys
import threading
import time

import numpy as np
import psutil

from bench.soak import node_name
from vision_tracking import launching


class CpuMonitor(object):
    """CPU seconds (user + system) of every process under ``root_pid`` by node name,
    sampled every ``period`` s; ``mark(name)`` keeps a snapshot."""

    def __init__(self, root_pid, period=0.1):
        self.root = psutil.Process(root_pid)
        self.period = period
        self.cpu = {}                  # pid -> (name, cpu s at the last sample)
        self.marks = {}
        self.lock = threading.Lock()
        self.running = True
        self.thread = threading.Thread(target=self.loop, daemon=True)
        self.thread.start()

    def name(self, proc):
        """The node's full name (roslaunch gives the namespace in ROS_NAMESPACE)."""
        n = node_name(proc)
        try:
            if n is None:
                return 'roslaunch' if 'roslaunch' in ' '.join(proc.cmdline()[:3]) else None
            ns = proc.environ().get('ROS_NAMESPACE', '').strip('/')
        except psutil.Error:
            return n
        return '%s/%s' % (ns, n) if ns and '/' not in n else n

    def sample(self):
        try:
            procs = [self.root] + self.root.children(recursive=True)
        except psutil.Error:
            return
        for p in procs:
            try:
                t = p.cpu_times()
                cpu = t.user + t.system
            except psutil.Error:
                continue
            # named again each time: a child caught between roslaunch's fork and its exec
            # still has roslaunch's command line
            name = self.name(p) if p.pid != self.root.pid else 'roslaunch'
            if name is None:
                continue
            with self.lock:
                self.cpu[p.pid] = (name, cpu)

    def loop(self):
        while self.running:
            self.sample()
            time.sleep(self.period)

    def totals(self):
        """{node: cpu s} now (summed over the processes of one name: a respawn)."""
        out = {}
        with self.lock:
            for name, cpu in self.cpu.values():
                out[name] = out.get(name, 0.0) + cpu
        return out

    def mark(self, name):
        self.sample()
        self.marks[name] = self.totals()

    def stop(self):
        self.running = False
        self.thread.join(5)


def launch_cpu(out, launch, launch_args, marks, timeout=900):
    """``roslaunch vision_tracking <launch> <launch_args>`` watched by a CpuMonitor; a
    snapshot of every node's CPU s when a line holding ``marks[name]`` first shows.
    Returns (output lines, {mark: {node: cpu s}}, {node: cpu s} at the end, launch wall s)."""
    os.makedirs(out, exist_ok=True)
    t0 = time.time()
    proc = launching.popen(launch, launch_args, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    mon = CpuMonitor(proc.pid)
    lines = []
    for line in proc.stdout:
        lines.append(line)
        for name, text in marks.items():
            if text in line and name not in mon.marks:
                mon.mark(name)
    proc.wait(timeout)
    mon.sample()
    mon.stop()
    return lines, mon.marks, mon.totals(), time.time() - t0


def cpu_run(out, *launch_args, timeout=900):
    """One demo.launch run watched by a CpuMonitor: (metrics dict, {node: (running cpu s,
    whole-launch cpu s)}, launch wall s)."""
    lines, marks, final, wall = launch_cpu(
        out, 'demo.launch', ['output_dir:=%s' % out] + list(launch_args),
        {'start': 'starting the clock', 'end': 'evaluator: the run is over',
         'evaluated': 'evaluator: results in'}, timeout)
    path = os.path.join(out, 'metrics.json')
    if not os.path.exists(path) or any(k not in marks for k in ('start', 'end',
                                                                 'evaluated')):
        raise RuntimeError('the demo did not finish:\n' + ''.join(lines[-50:]))
    with open(path) as f:
        m = json.load(f)
    s, e, ev = marks['start'], marks['end'], marks['evaluated']
    nodes = {n: (e.get(n, 0.0) - s.get(n, 0.0), final.get(n, 0.0)) for n in final}
    m['evaluation_cpu_s'] = sum(ev.values()) - sum(e.values())
    return m, nodes, wall


def sim_alone_run(out, duration, *launch_args, timeout=900):
    """``sim.launch`` alone (the demo's sensors and rates, nobody subscribed) for
    ``duration`` sim s, watched by a CpuMonitor: {'sim_s', 'rtf' (the bridge's summary:
    sim s over wall s from the clock's start), 'cpu_running', 'cpu_launch' (CPU s of every
    process, from the bridge's imports done (it waits for nobody) / over the whole
    launch), 'wall_s', 'nodes'}."""
    import re
    lines, marks, final, wall = launch_cpu(
        out, 'sim.launch', ['duration:=%g' % duration] + list(launch_args),
        {'start': 'pybullet build time', 'end': 's simulated in'}, timeout)
    m = [re.search(r'([0-9.]+) s simulated in ([0-9.]+) s wall', x) for x in lines]
    m = [x for x in m if x]
    if not m or 'start' not in marks:
        raise RuntimeError('no summary from sim_bridge:\n' + ''.join(lines[-50:]))
    sim_s, wall_s = float(m[-1].group(1)), float(m[-1].group(2))
    s, e = marks['start'], marks.get('end', final)
    return {'sim_s': sim_s, 'rtf': sim_s / wall_s, 'wall_s': wall,
            'cpu_running': sum(e.get(n, 0.0) - s.get(n, 0.0) for n in e) / sim_s,
            'cpu_launch': sum(final.values()) / sim_s,
            'nodes': {n: v / sim_s for n, v in final.items()}}


def calibration(n=5000000, repeat=3):
    """The machine's speed: the best wall s of a plain Python loop of ``n`` ``s += i * i``
    (the figure the performance issue quotes: 0.86-1.25 s on its slow machine)."""
    best = float('inf')
    for _ in range(repeat):
        t0 = time.perf_counter()
        s = 0
        for i in range(n):
            s += i * i
        best = min(best, time.perf_counter() - t0)
    return best


def wait_for_sim_time_param(timeout=60.0):
    """Until the launch has set /use_sim_time (a node that joins before would use wall
    time), at most ``timeout`` s."""
    import rosgraph
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            if rosgraph.Master('/bench').hasParam('/use_sim_time'):
                return True
        except Exception:  # the master is not up yet
            pass
        time.sleep(0.2)
    return False


def latency_run(out, *launch_args, timeout=900):
    """A demo.launch run with a probe subscribed to the image, target_position, cmd_vel,
    scan and slam_out_pose: {name: (median, p95, n)} in ms (wall). The probe is a process
    of its own (rospy joins one master per process, once)."""
    r = subprocess.run([sys.executable, os.path.abspath(__file__), 'latency', out] +
                       list(launch_args), stdout=subprocess.PIPE, text=True,
                       timeout=timeout + 60)
    lines = [x for x in r.stdout.splitlines() if x.startswith('{')]
    if r.returncode or not lines:
        raise RuntimeError('the latency run failed:\n' + r.stdout[-2000:])
    return {k: tuple(v) for k, v in json.loads(lines[-1]).items()}


def _latency_probe(out, *launch_args, timeout=900):
    """latency_run's body, in its own process."""
    import rospy
    from geometry_msgs.msg import PointStamped, PoseStamped, Twist
    from sensor_msgs.msg import Image, LaserScan
    os.makedirs(out, exist_ok=True)
    proc = launching.popen('demo.launch', ['output_dir:=%s' % out] + list(launch_args),
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.environ['ROS_MASTER_URI'] = proc.env['ROS_MASTER_URI']
    try:
        wait_for_sim_time_param()
        rospy.init_node('bench_system_latency', disable_signals=True)
        lock = threading.Lock()
        arr = {k: {} for k in ('image', 'target', 'scan', 'pose', 'setpoint')}
        cmds = []

        def stamp_cb(kind):
            def cb(m):
                t = time.perf_counter()
                with lock:
                    arr[kind][m.header.stamp.to_nsec()] = t
            return cb

        def on_cmd(m):
            t = time.perf_counter()
            with lock:
                cmds.append(t)
        subs = [rospy.Subscriber('/tracker/downward_cam/camera/image', Image,
                                 stamp_cb('image'), queue_size=5, buff_size=2 ** 24),
                rospy.Subscriber('/tracker/target_position', PointStamped, stamp_cb('target'),
                                 queue_size=50),
                rospy.Subscriber('/tracker/scan', LaserScan, stamp_cb('scan'), queue_size=50,
                                 buff_size=2 ** 22),
                rospy.Subscriber('/tracker/slam_out_pose', PoseStamped, stamp_cb('pose'),
                                 queue_size=50),
                rospy.Subscriber('/tracker/cmd_vel', Twist, on_cmd, queue_size=50),
                # published with each command, stamped with the estimate's stamp when the
                # follower acts on an estimate: which image a command was made on
                rospy.Subscriber('/tracker/trajectory_follower/setpoint', PointStamped,
                                 stamp_cb('setpoint'), queue_size=50)]
        proc.wait(timeout)
        del subs                 # not unregistered: the master is gone with the launch
    finally:
        if proc.poll() is None:
            proc.terminate()
            proc.wait(30)
    with lock:
        img, tgt, scan, pose = arr['image'], arr['target'], arr['scan'], arr['pose']
    pos = [1e3 * (tgt[k] - img[k]) for k in tgt if k in img]
    # image -> the command made on its estimate while the follower follows: the setpoint
    # stamped with the image's stamp (to the microsecond: the follower's stamp went through
    # a float). Pairing an estimate with the first cmd_vel to reach this probe after it
    # was wrong 5 % of the time (the command came before the estimate did: its next one
    # was paired, 50 ms later); images without such a setpoint (before the first
    # acquisition, while holding) are not counted (their number is in the row's n)
    sp = {int(round(k / 1000.0)): t for k, t in arr['setpoint'].items()}
    to_cmd = [1e3 * (sp[int(round(k / 1000.0))] - img[k]) for k in tgt
              if k in img and int(round(k / 1000.0)) in sp]
    sc = [1e3 * (pose[k] - scan[k]) for k in pose if k in scan]

    def stats(v):
        return (float(np.median(v)), float(np.percentile(v, 95)), len(v)) if v else \
            (float('nan'), float('nan'), 0)
    return {'image -> target_position': stats(pos),
            'image -> cmd_vel (following)': stats(to_cmd),
            'scan -> slam_out_pose': stats(sc)}


if __name__ == '__main__':
    # python bench/system.py latency OUT [launch args...]: prints the latencies as JSON
    if len(sys.argv) >= 3 and sys.argv[1] == 'latency':
        print(json.dumps(_latency_probe(sys.argv[2], *sys.argv[3:])), flush=True)
        os._exit(0)              # rospy's threads would go on calling the master that is gone
