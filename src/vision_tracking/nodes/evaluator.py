"""evaluator: records a run and, when it is over, writes its metrics and figures.

Subscribes: target/ground_truth/state, tracker/ground_truth/state (nav_msgs/Odometry)
            tf ~map_frame -> <tracker>/base_link: the tracker's pose estimate, whoever
            publishes it; tracker/target_position (PointStamped)
            tracker/trajectory_follower/{state, waypoints, reached}
            target/target_driver/state
The run is over when the follower is done (paper mode) or the target's path is done
(live mode), plus ~settle s; or after ~max_duration s of sim time. Then the metrics
(vision_tracking.evaluation.evaluate, a pure function of what was recorded) go to
~output_dir: metrics.json, trajectories_3d.png (the paper's Fig. 7), trajectories_2d.png
(Fig. 8), TUM files, summary.txt; it prints the summary, publishes metrics.json on
~metrics (std_msgs/String, latched) and shuts down (it is the demo's required node, so
the launch ends with it).
While the run goes, for live plots (rqt_plot, PlotJuggler): ~tracking_error
(std_msgs/Float64, m: the tracker's xy distance to the target, at ~error_rate Hz) and
~target_estimate_error (std_msgs/Float64, m: each target_position's xy distance to the
target).
Several trackers (one evaluator each, ~tracker_ns and ~output_dir apart): ~end_with lists
the other evaluators' metrics topics; this one ends the launch (the required one) only once
they have all been published (or ~end_timeout s of wall time after its own).
Gates: a sample that is not finite, farther than ~max_abs_position from the origin, stamped
in the past or future (~max_stamp_age, ~max_stamp_lead) or not after the last of its series
is dropped, logged (throttled) and counted, as are waypoints that are not finite and a
reached count beyond the waypoints. /diagnostics: the inputs' rate and age, drops, the run.
Params: SCHEMA below (doc/nodes.md's table is made from it).
"""
import json
import os
import resource
import threading
import time
from array import array

import numpy as np
import rospy
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Float64, Int32, String

from vision_tracking import conversions as conv
from vision_tracking import evaluation as ev
from vision_tracking import params as P
from vision_tracking.health import OK
from vision_tracking.nodes.common import (HEALTH, STAMPS, Health, Warnings, node_params,
                                          TfPoses, quiet_at_shutdown, start)

SCHEMA = P.Schema('evaluator', [
    P.text('output_dir', '/tmp/vision_tracking', 'where the results go'),
    P.pos('settle', 1.0, 'the run ends this long after the follower (paper) or the target '
          '(live) is done', 's'),
    P.pos('max_duration', 400.0, 'sim time after which the run is cut (completed: false)',
          's'),
    P.text('tracker_ns', 'tracker', "the tracker's namespace"),
    P.text('target_ns', 'target', "the target's namespace"),
    P.text('map_frame', 'map', "the frame of the tracker's pose estimate in tf (world -> it: "
           'identity)'),
    P.pos('max_abs_position', 1000.0, 'a position farther than this from the origin cannot be '
          'true: dropped', 'm'),
    P.nonneg('error_rate', 20.0, 'rate of ~tracking_error, the live distance to the target '
             '(0: not published)', 'Hz'),
    P.items('end_with', [], "other evaluators' ~metrics topics to wait for before shutting "
            'down (several trackers: the required evaluator waits for the others)'),
    P.pos('end_timeout', 120.0, 'wall time to wait for them at most', 's'),
] + ev.SCHEMA.prefixed('') + HEALTH + STAMPS)


class Evaluator(object):

    def __init__(self):
        self.p = p = node_params(SCHEMA)
        self.out = os.path.abspath(os.path.expanduser(p.output_dir))
        os.makedirs(self.out, exist_ok=True)
        self.wall0 = None               # wall time when the clock was first seen running
        self.sim0 = 0.0
        self.lock = threading.Lock()
        # flat arrays of doubles (t, x, y, z per sample; x, y, z, w per quaternion): 32 bytes
        # a sample, where lists of tuples took about 190 (30 minutes of 100 Hz ground truth
        # are 360 000 samples)
        self.rows = {k: array('d') for k in ('tracker', 'target', 'estimate',
                                             'target_estimates')}
        self.quats = {k: array('d') for k in ('tracker', 'target', 'estimate')}
        self.waypoints = None
        self.reached = 0
        self.windows = ev.RunWindows(p.mode, p.settle, p.max_duration)
        self.finished = False
        self.warn = Warnings('evaluator')
        self.health = h = Health('evaluator', p, self.warn, self.state)
        tn, gn = p.tracker_ns, p.target_ns
        self.subs = [
            h.subscribe('%s/ground_truth/state' % tn, Odometry,
                        lambda m: self.on_odom(m, 'tracker'), queue_size=200, timeout=0.5),
            h.subscribe('%s/ground_truth/state' % gn, Odometry,
                        lambda m: self.on_odom(m, 'target'), queue_size=200, timeout=0.5),
            h.subscribe('%s/target_position' % tn, PointStamped, self.on_tpos,
                        queue_size=100, required=False),
            h.subscribe('%s/trajectory_follower/state' % tn, String, self.on_follow,
                        queue_size=10, required=False),
            h.subscribe('%s/trajectory_follower/waypoints' % tn, Path, self.on_wp,
                        queue_size=2, required=False),
            h.subscribe('%s/trajectory_follower/reached' % tn, Int32, self.on_reached,
                        queue_size=10, required=False),
            h.subscribe('%s/target_driver/state' % gn, String, self.on_driver,
                        queue_size=10, required=False),
        ]
        self.poses = TfPoses(p.map_frame, '%s/base_link' % tn, self.on_est, h, required=False)
        self.metrics_pub = rospy.Publisher('~metrics', String, queue_size=1, latch=True)
        self.error_pub = rospy.Publisher('~tracking_error', Float64, queue_size=10)
        self.est_error_pub = rospy.Publisher('~target_estimate_error', Float64, queue_size=10)
        self.error_t = None              # sim time of the last ~tracking_error
        self.others = {t: False for t in p.end_with}
        self.others_subs = [rospy.Subscriber(t, String, lambda m, t=t: self.others.update(
            {t: True}), queue_size=1) for t in p.end_with]
        self.timer = rospy.Timer(rospy.Duration(0.2), quiet_at_shutdown(self.tick))

    @property
    def dropped(self):
        return sum(self.warn.counts.values())

    def state(self):
        n = {k: len(v) // 4 for k, v in self.rows.items()}
        return OK, 'evaluated' if self.finished else 'recording', sorted(n.items())

    def _add(self, who, t, pos, quat=None):
        if float(np.max(np.abs(pos))) > self.p.max_abs_position:
            return self._drop(who, 'farther than %g m from the origin' % self.p.max_abs_position)
        if not self.health.fresh(t, who):        # the stamp gate keeps each series in order
            return
        with self.lock:
            self.rows[who].extend((t, pos[0], pos[1], pos[2]))
            if quat is not None:
                self.quats[who].extend(quat)
        return True

    def _drop(self, what, e):
        self.warn('%s dropped (%s)' % (what, e))

    def on_odom(self, m, who):
        try:
            kept = self._add(who, *conv.odometry_arrays(m))
        except ValueError as e:
            return self._drop('ground truth', e)
        if kept and who == 'tracker' and self.p.error_rate > 0:
            t = m.header.stamp.to_sec()
            if self.error_t is None or t - self.error_t >= 1.0 / self.p.error_rate or \
                    t < self.error_t:
                d = self._distance('tracker')
                if d is not None:
                    self.error_t = t
                    self.error_pub.publish(Float64(d))

    def _distance(self, who):
        """xy distance (m) of the latest ``who`` sample to the latest target sample."""
        with self.lock:
            a, b = self.rows[who], self.rows['target']
            if not a or not b:
                return None
            return float(np.hypot(a[-3] - b[-3], a[-2] - b[-2]))

    def on_est(self, t, pos, quat):
        self._add('estimate', t, pos, quat)

    def on_tpos(self, m):
        try:
            kept = self._add('target_estimates', *conv.point_arrays(m))
        except ValueError as e:
            return self._drop('target position', e)
        d = self._distance('target_estimates') if kept else None
        if d is not None:
            self.est_error_pub.publish(Float64(d))

    def _now(self, who):
        """Sim time of an event: the latest ``who`` ground-truth stamp when it is later
        than this node's clock (its /clock connection may come after the run's start)."""
        with self.lock:
            rows = self.rows[who]
            last = rows[-4] if rows else 0.0
        return max(rospy.get_time(), last)

    def on_follow(self, m):
        self.windows.follower_state(m.data, self._now('tracker'))

    def on_wp(self, m):
        try:
            wp = np.array([conv.pose_arrays(q.pose)[0] for q in m.poses]).reshape(-1, 3)
        except ValueError as e:
            return self._drop('waypoints', e)
        if not len(wp) or float(np.max(np.abs(wp))) > self.p.max_abs_position:
            return self._drop('waypoints', 'empty or too far')
        self.waypoints = wp

    def on_reached(self, m):
        n = len(self.waypoints) if self.waypoints is not None else 0
        if not 0 <= m.data <= n:
            return self._drop('reached count', '%d of %d waypoints' % (m.data, n))
        self.reached = max(self.reached, int(m.data))

    def on_driver(self, m):
        self.windows.driver_state(m.data, self._now('target'))

    def tick(self, event):
        now = rospy.get_time()
        if self.wall0 is None and now > 0:
            self.wall0, self.sim0 = time.time(), now
        if self.finished:
            return
        if self.windows.over(now):
            timed_out = self.windows.timed_out(now)
            self.finished = True
            rospy.loginfo('evaluator: the run is over at %.2f s (sim), evaluating' % now)
            if timed_out:
                rospy.logwarn('evaluator: the run did not finish within %.0f s of sim time'
                              % self.p.max_duration)
            try:
                self.finish(now, timed_out)
            finally:
                # give latched ~metrics a moment to reach its subscribers (tests)
                rospy.rostime.wallsleep(1.0)
                self.wait_for_others()
                rospy.signal_shutdown('run evaluated')

    def wait_for_others(self):
        """Until every ~end_with topic has had its metrics (wall time: the clock may stop)."""
        t_end = time.time() + self.p.end_timeout
        while not all(self.others.values()) and time.time() < t_end \
                and not rospy.is_shutdown():
            rospy.rostime.wallsleep(0.1)
        missing = [t for t, done in self.others.items() if not done]
        if missing:
            rospy.logwarn('evaluator: ending without the metrics of %s' % ', '.join(missing))

    def finish(self, now, timed_out):
        with self.lock:
            rows = {k: np.frombuffer(v, dtype=float).reshape(-1, 4).copy()
                    for k, v in self.rows.items()}
            quats = {k: np.frombuffer(v, dtype=float).reshape(-1, 4).copy()
                     for k, v in self.quats.items()}
        t0 = time.perf_counter()
        series = ev.Series(rows['tracker'], rows['target'], rows['estimate'],
                           rows['target_estimates'], self.waypoints, self.reached,
                           self.windows.follow, self.windows.run, now)
        m = ev.evaluate(series, self.p.section(''))
        wall = float(time.time() - (self.wall0 or time.time()))
        # sim seconds per wall second, from when this node first saw the clock run
        m.update({'wall_duration_s': wall, 'completed': not timed_out,
                  'real_time_factor': (now - self.sim0) / max(wall, 1e-9)})
        m['success'] = bool(m['success'] and not timed_out)
        title = '%s mode, %s path (%s transform)' % (self.p.mode, self.p.path,
                                                     self.p.transform)
        table = ev.write_results(self.out, series, m, quats, title)
        # what the evaluation cost (the soak benchmark's figures), added to metrics.json
        path = os.path.join(self.out, 'metrics.json')
        with open(path) as f:
            m = json.load(f)
        m['evaluation_s'] = time.perf_counter() - t0
        m['evaluator_peak_rss_mb'] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        with open(path, 'w') as f:
            json.dump(m, f, indent=2, sort_keys=True)
        rospy.loginfo('evaluator: evaluated %d samples in %.2f s (peak resident memory %.0f MB)'
                      % (len(rows['tracker']) + len(rows['target']), m['evaluation_s'],
                         m['evaluator_peak_rss_mb']))
        with open(path) as f:
            self.metrics_pub.publish(String(f.read()))
        rospy.loginfo('evaluator: results in %s\n%s' % (self.out, table))
        print('\n' + table + '\nresults: %s' % self.out, flush=True)


def main():
    start('evaluator', Evaluator)
