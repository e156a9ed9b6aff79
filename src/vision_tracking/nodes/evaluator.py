"""evaluator: records a run and, when it is over, writes its metrics and figures.

Subscribes: target/ground_truth/state, tracker/ground_truth/state (nav_msgs/Odometry)
            tracker/slam_out_pose (PoseStamped), tracker/target_position (PointStamped)
            tracker/trajectory_follower/{state, waypoints, reached}
            target/target_driver/state
The run is over when the follower is done (paper mode) or the target's path is done
(live mode), plus ~settle s; or after ~max_duration s of sim time. Then it writes to
~output_dir: metrics.json, trajectories_3d.png (the paper's Fig. 7),
trajectories_2d.png (Fig. 8), TUM files (tracker_ground_truth.tum,
tracker_estimate.tum, target_ground_truth.tum, target_estimate.tum), summary.txt; prints
the summary and publishes metrics.json on ~metrics (std_msgs/String, latched) and shuts
down (it is the demo's required node, so the launch ends with it).
Params: ~mode, ~path, ~transform (labels), ~output_dir, ~settle (1.0 s),
        ~max_duration (400 s), ~tracker_ns (tracker), ~target_ns (target),
        ~acquire_radius (0.25 m): live mode's tracking is judged from the first time,
        after the first detection, that the tracker is this close to the target
"""
import math
import os
import threading
import time

import numpy as np
import rospy
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Int32, String

from vision_tracking import evaluation as ev
from vision_tracking.config import positive
from vision_tracking.nodes.common import mark_window, node_params, quiet_at_shutdown, start

DEFAULTS = {'mode': 'paper', 'path': 'rectangle', 'transform': 'scale',
            'output_dir': '/tmp/vision_tracking', 'settle': 1.0, 'max_duration': 400.0,
            'tracker_ns': 'tracker', 'target_ns': 'target', 'acquire_radius': 0.25}


class Evaluator(object):

    def __init__(self):
        p = node_params(DEFAULTS, 'evaluator')
        self.p = p
        self.settle = positive('~settle', p['settle'])
        self.max_duration = positive('~max_duration', p['max_duration'])
        self.acquire = positive('~acquire_radius', p['acquire_radius'])
        self.out = os.path.abspath(os.path.expanduser(str(p['output_dir'])))
        os.makedirs(self.out, exist_ok=True)
        self.wall0 = None               # wall time when the clock was first seen running
        self.sim0 = 0.0
        self.lock = threading.Lock()
        self.tracker, self.target, self.est, self.tpos = [], [], [], []
        self.quats = {'tracker': [], 'target': [], 'est': []}
        self.waypoints = None
        self.reached = 0
        self.follow = [None, None]      # following start, done (sim s)
        self.run = [None, None]         # target running, done (sim s)
        self.end_at = None
        self.finished = False
        tn, gn = p['tracker_ns'], p['target_ns']
        self.subs = [
            rospy.Subscriber('%s/ground_truth/state' % tn, Odometry, self.on_odom,
                             callback_args='tracker', queue_size=200),
            rospy.Subscriber('%s/ground_truth/state' % gn, Odometry, self.on_odom,
                             callback_args='target', queue_size=200),
            rospy.Subscriber('%s/slam_out_pose' % tn, PoseStamped, self.on_est, queue_size=100),
            rospy.Subscriber('%s/target_position' % tn, PointStamped, self.on_tpos,
                             queue_size=100),
            rospy.Subscriber('%s/trajectory_follower/state' % tn, String, self.on_follow,
                             queue_size=10),
            rospy.Subscriber('%s/trajectory_follower/waypoints' % tn, Path, self.on_wp,
                             queue_size=2),
            rospy.Subscriber('%s/trajectory_follower/reached' % tn, Int32, self.on_reached,
                             queue_size=10),
            rospy.Subscriber('%s/target_driver/state' % gn, String, self.on_driver,
                             queue_size=10),
        ]
        self.metrics_pub = rospy.Publisher('~metrics', String, queue_size=1, latch=True)
        self.timer = rospy.Timer(rospy.Duration(0.2), quiet_at_shutdown(self.tick))

    def on_odom(self, m, who):
        p, q = m.pose.pose.position, m.pose.pose.orientation
        with self.lock:
            (self.tracker if who == 'tracker' else self.target).append(
                (m.header.stamp.to_sec(), p.x, p.y, p.z))
            self.quats[who].append((q.x, q.y, q.z, q.w))

    def on_est(self, m):
        p, q = m.pose.position, m.pose.orientation
        with self.lock:
            self.est.append((m.header.stamp.to_sec(), p.x, p.y, p.z))
            self.quats['est'].append((q.x, q.y, q.z, q.w))

    def on_tpos(self, m):
        with self.lock:
            self.tpos.append((m.header.stamp.to_sec(), m.point.x, m.point.y, m.point.z))

    def on_follow(self, m):
        if mark_window(self.follow, m.data, 'following') and self.p['mode'] == 'paper':
            self.end_at = self.follow[1] + self.settle

    def on_wp(self, m):
        self.waypoints = np.array([(q.pose.position.x, q.pose.position.y, q.pose.position.z)
                                   for q in m.poses])

    def on_reached(self, m):
        self.reached = max(self.reached, int(m.data))

    def on_driver(self, m):
        if mark_window(self.run, m.data, 'running') and self.p['mode'] == 'live':
            self.end_at = self.run[1] + self.settle

    def tick(self, event):
        now = rospy.get_time()
        if self.wall0 is None and now > 0:
            self.wall0, self.sim0 = time.time(), now
        if self.finished:
            return
        timed_out = now >= self.max_duration
        if (self.end_at is not None and now >= self.end_at) or timed_out:
            self.finished = True
            if timed_out:
                rospy.logwarn('evaluator: the run did not finish within %.0f s of sim time'
                              % self.max_duration)
            try:
                self.finish(now, timed_out)
            finally:
                # give latched ~metrics a moment to reach its subscribers (tests)
                rospy.rostime.wallsleep(1.0)
                rospy.signal_shutdown('run evaluated')

    def finish(self, now, timed_out):
        with self.lock:
            tracker = np.array(self.tracker) if self.tracker else np.zeros((0, 4))
            target = np.array(self.target) if self.target else np.zeros((0, 4))
            est = np.array(self.est) if self.est else np.zeros((0, 4))
            tpos = np.array(self.tpos) if self.tpos else np.zeros((0, 4))
            quats = {k: list(v) for k, v in self.quats.items()}
        mode = self.p['mode']
        m = {'mode': mode, 'path': self.p['path'], 'transform': self.p['transform'],
             'sim_duration_s': float(now),
             'wall_duration_s': float(time.time() - (self.wall0 or time.time())),
             'completed': not timed_out}
        # sim seconds per wall second, from when this node first saw the clock run
        m['real_time_factor'] = (now - self.sim0) / max(m['wall_duration_s'], 1e-9)
        run0 = self.run[0] if self.run[0] is not None else 0.0
        run1 = self.run[1] if self.run[1] is not None else now
        tgt_run = target[(target[:, 0] >= run0) & (target[:, 0] <= run1)] if len(target) \
            else target
        f0, f1 = self.follow[0], self.follow[1] if self.follow[1] is not None else now
        if mode == 'paper':
            trk = tracker[(tracker[:, 0] >= f0) & (tracker[:, 0] <= f1)] \
                if f0 is not None and len(tracker) else np.zeros((0, 4))
            offset = np.zeros(2)
            if len(tracker) and len(target):
                t_start = run0
                p_trk = ev.interpolate(tracker, [t_start])[0]
                p_tgt = ev.interpolate(target, [t_start])[0]
                offset = p_trk[:2] - p_tgt[:2]
            m['path_rmse_m'] = ev.path_rmse(trk[:, 1:3], tgt_run[:, 1:3], offset) \
                if len(trk) and len(tgt_run) else float('nan')
            m['tracking_rmse_m'] = float('nan')
            m['following_rmse_m'] = ev.rms(ev.point_to_polyline(trk[:, 1:3],
                                                                self.waypoints[:, :2])) \
                if len(trk) and self.waypoints is not None else float('nan')
            m['initial_offset_m'] = [float(offset[0]), float(offset[1])]
        else:
            # acquisition: the first detection, then the tracker has reached the target
            # (within ~acquire_radius); tracking is judged from then on. The approach from
            # the paper's initial condition (1.1 m away) is reported apart.
            t_det = tpos[0, 0] if len(tpos) else now
            t_acq = now
            if len(tracker) and len(target):
                after = tracker[tracker[:, 0] >= t_det]
                if len(after):
                    tt = ev.interpolate(target, after[:, 0])
                    close = np.linalg.norm(after[:, 1:3] - tt[:, :2], axis=1) < self.acquire
                    if close.any():
                        t_acq = float(after[np.argmax(close), 0])
            m['first_detection_s'] = float(t_det)
            m['tracking_rmse_from_detection_m'] = ev.tracking_rmse(
                tracker[tracker[:, 0] <= run1], target, t_det) if len(tracker) else float('nan')
            trk = tracker[(tracker[:, 0] >= t_acq) & (tracker[:, 0] <= run1)] \
                if len(tracker) else tracker
            m['path_rmse_m'] = ev.path_rmse(trk[:, 1:3], tgt_run[:, 1:3]) \
                if len(trk) and len(tgt_run) else float('nan')
            m['tracking_rmse_m'] = ev.tracking_rmse(trk, target, t_acq) \
                if len(trk) and len(target) else float('nan')
            # the desired path of live mode is the target estimate itself
            m['following_rmse_m'] = ev.tracking_rmse(trk, tpos, t_acq) \
                if len(trk) and len(tpos) > 1 else float('nan')
            m['acquisition_s'] = float(t_acq)
        m['slam_ate_m'] = ev.matched_error(est, tracker) if len(tracker) > 1 else float('nan')
        # Eq. (1) knows nothing of the tracker's motion: in paper mode the estimate is
        # judged while the tracker is static (the target's lap)
        tp = tpos[(tpos[:, 0] >= run0) & (tpos[:, 0] <= run1)] \
            if mode == 'paper' and len(tpos) else tpos
        m['target_estimate_rmse_m'] = ev.matched_error(tp, target) \
            if len(target) > 1 else float('nan')
        m['waypoints_total'] = int(len(self.waypoints) - 1) if self.waypoints is not None else 0
        m['waypoints_reached'] = int(self.reached)
        ev.save_metrics(os.path.join(self.out, 'metrics.json'), m)
        with open(os.path.join(self.out, 'metrics.json')) as f:
            self.metrics_pub.publish(String(f.read()))
        ev.write_tum(os.path.join(self.out, 'tracker_ground_truth.tum'), tracker,
                     quats['tracker'][:len(tracker)])
        ev.write_tum(os.path.join(self.out, 'target_ground_truth.tum'), target,
                     quats['target'][:len(target)])
        ev.write_tum(os.path.join(self.out, 'tracker_estimate.tum'), est,
                     quats['est'][:len(est)])
        ev.write_tum(os.path.join(self.out, 'target_estimate.tum'), tpos)
        desired = self.waypoints if mode == 'paper' else \
            (np.column_stack([tpos[:, 1:3], np.full(len(tpos), np.nan)]) if len(tpos) else None)
        title = '%s mode, %s path (%s transform)' % (mode, self.p['path'], self.p['transform'])
        ev.plot_3d(os.path.join(self.out, 'trajectories_3d.png'), target, tracker,
                   self.waypoints if mode == 'paper' else None, title)
        ev.plot_2d(os.path.join(self.out, 'trajectories_2d.png'), target, tracker, desired,
                   title)
        table = ev.summary_table(m)
        with open(os.path.join(self.out, 'summary.txt'), 'w') as f:
            f.write(table + '\n')
        rospy.loginfo('evaluator: results in %s\n%s' % (self.out, table))
        print('\n' + table + '\nresults: %s' % self.out, flush=True)


def main():
    start('evaluator', Evaluator)
