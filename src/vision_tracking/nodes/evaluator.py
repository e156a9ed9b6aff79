"""evaluator: records a run and, when it is over, writes its metrics and figures
(vision_tracking.evaluation: a pure function of what was recorded). The reference (every
topic and param, when a run is over, what it writes) is doc/nodes.md.

In:  both ground_truth/state, tf ~map_frame -> <tracker>/base_link (the estimate, whoever
     publishes it), target_position, trajectory_follower/{state, waypoints, reached,
     reference},
     target_driver/state. What cannot be true is dropped, logged and counted.
Out: ~output_dir (metrics.json, figures, TUM files, summary.txt), ~metrics (latched),
     ~tracking_error, ~target_estimate_error, /diagnostics; then it shuts down (the
     demo's required node), once the ~end_with evaluators are done.
"""
import os
import time
import traceback

import numpy as np
import rospy
from geometry_msgs.msg import PointStamped, Vector3Stamped
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Float64, Int32, String

from vision_tracking import conversions as conv
from vision_tracking import evaluation as ev
from vision_tracking import params as P
from vision_tracking.evaluation import recorder
from vision_tracking.health import OK
from vision_tracking.ros.diagnostics import Health, Warnings
from vision_tracking.ros.lifecycle import quiet_at_shutdown, start, wait_for_all
from vision_tracking.ros.params import HEALTH, STAMPS, node_params
from vision_tracking.ros.transforms import TfPoses

SCHEMA = P.Schema('evaluator', [
    P.text('output_dir', '/tmp/vision_tracking', 'where the results go'),
    P.text('tracker_ns', 'tracker', "the tracker's namespace"),
    P.text('target_ns', 'target', "the target's namespace"),
    P.items('lookalike_ns', [], "namespaces of vehicles of the target's look (their "
            'ground_truth/state): whom the tracker followed, metrics identity_switches, '
            'lookalike_time_s, lookalike_min_distance_m'),
    P.text('world_file', '', "the simulator's world (config/worlds/*.yaml): its boxes at "
           'least occluder_clearance above the ground hide the target, metrics occlusions, '
           "occlusion_reacquisition_max_s ('': none)"),
    P.pos('occluder_clearance', 0.3, "world_file: a box whose underside is this high passes "
          "over the target (its height)", 'm'),
    P.text('map_frame', 'map', "the frame of the tracker's pose estimate in tf (world -> it: "
           'identity)'),
    P.nonneg('error_rate', 20.0, 'rate of ~tracking_error, the live distance to the target '
             '(0: not published)', 'Hz'),
    P.items('end_with', [], "other evaluators' ~metrics topics to wait for before shutting "
            'down (several trackers: the required evaluator waits for the others)'),
    P.pos('end_timeout', 120.0, 'wall time to wait for them at most', 's'),
    P.text('pacing_param', '/sim_bridge/pacing', "the simulator's pacing report (sim_s, wall_s, "
           "held_s): metrics' clock_held_share ('': none, as off the testbed)"),
    P.text('wind_param', '/sim_bridge/wind', "the simulator's report of the wind met: metrics' "
           "wind_mean_speed_mps, wind_gust_std_mps, wind_max_speed_mps ('': none)"),
] + sum((s.prefixed('') for s in (ev.WINDOWS, recorder.SCHEMA, ev.SCHEMA)), []) + HEALTH + STAMPS)


class Evaluator(object):

    def __init__(self):
        self.p = p = node_params(SCHEMA)
        self.out = os.path.abspath(os.path.expanduser(p.output_dir))
        os.makedirs(self.out, exist_ok=True)
        self.occluders = []
        if p.world_file:
            from vision_tracking.sim.world import load_world
            self.occluders = load_world(p.world_file).overhead(p.occluder_clearance)
        self.wall0, self.sim0 = None, 0.0   # wall, sim time when the clock was first seen run
        self.lookalikes = ['lookalike:%s' % ns for ns in p.lookalike_ns]
        self.rec = recorder.Recorder(p.max_abs_position, self.lookalikes)
        self.waypoints = None
        self.reached = 0
        self.references = []             # (stamp, clock at arrival) of the follower's, s
        self.windows = ev.RunWindows(p.mode, p.settle, p.max_duration)
        self.finished = False
        self.failed = None               # what went wrong in the evaluation (exit status 1)
        self.warn = Warnings('evaluator')
        self.health = h = Health('evaluator', p, self.warn, self.state)
        tn, gn = p.tracker_ns, p.target_ns
        def optional(topic, cls, callback, queue_size):
            return h.subscribe(topic, cls, callback, queue_size=queue_size, required=False)
        self.subs = [
            h.subscribe('%s/ground_truth/state' % tn, Odometry,
                        lambda m: self.on_odom(m, 'tracker'), queue_size=200, timeout=0.5),
            h.subscribe('%s/ground_truth/state' % gn, Odometry,
                        lambda m: self.on_odom(m, 'target'), queue_size=200, timeout=0.5),
            optional('%s/target_position' % tn, PointStamped, self.on_tpos, 100),
            optional('%s/trajectory_follower/state' % tn, String, self.on_follow, 10),
            optional('%s/trajectory_follower/waypoints' % tn, Path, self.on_wp, 2),
            optional('%s/trajectory_follower/reached' % tn, Int32, self.on_reached, 10),
            optional('%s/trajectory_follower/reference' % tn, Vector3Stamped, self.on_ref, 100),
            optional('%s/target_driver/state' % gn, String, self.on_driver, 10)] + [
            h.subscribe('%s/ground_truth/state' % ns, Odometry,
                        lambda m, k=k: self.on_odom(m, k), queue_size=200, timeout=0.5)
            for ns, k in zip(p.lookalike_ns, self.lookalikes)]
        self.poses = TfPoses(p.map_frame, '%s/base_link' % tn, self.on_est, h, required=False)
        self.metrics_pub = rospy.Publisher('~metrics', String, queue_size=1, latch=True)
        self.error_pub = rospy.Publisher('~tracking_error', Float64, queue_size=10)
        self.est_error_pub = rospy.Publisher('~target_estimate_error', Float64, queue_size=10)
        self.error_t = None              # sim time of the last ~tracking_error
        self.others = {t: False for t in p.end_with}
        self.others_subs = [rospy.Subscriber(t, String, lambda m, t=t: self.others.update(
            {t: True}), queue_size=1) for t in p.end_with]
        self.timer = rospy.Timer(rospy.Duration(0.2), quiet_at_shutdown(self.tick))

    def state(self):
        return OK, 'evaluated' if self.finished else 'recording', \
            sorted(self.rec.counts().items())

    def _add(self, who, t, pos, quat=None):
        why = self.rec.check(pos)
        if why:
            return self._drop(who, why)
        if not self.health.fresh(t, who):        # the stamp gate keeps each series in order
            return
        self.rec.add(who, t, pos, quat, rospy.get_time())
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
                d = self.rec.distance('tracker')
                if d is not None:
                    self.error_t = t
                    self.error_pub.publish(Float64(d))

    def on_est(self, t, pos, quat):
        self._add('estimate', t, pos, quat)

    def on_tpos(self, m):
        try:
            kept = self._add('target_estimates', *conv.point_arrays(m))
        except ValueError as e:
            return self._drop('target position', e)
        d = self.rec.distance('target_estimates') if kept else None
        if d is not None:
            self.est_error_pub.publish(Float64(d))

    def _now(self, who):
        """Sim time of an event: the latest ``who`` ground-truth stamp when it is later
        than this node's clock (its /clock connection may come after the run's start)."""
        return max(rospy.get_time(), self.rec.last_stamp(who))

    def on_follow(self, m):
        self.windows.follower_state(m.data, self._now('tracker'))

    def on_ref(self, m):
        # the follower's reference, stamped with the estimate it was made on (capture to
        # command: metrics.command_delays)
        t = m.header.stamp.to_sec()
        if len(self.references) < 10 ** 6:
            self.references.append((t, max(rospy.get_time(), t)))

    def on_wp(self, m):
        try:
            wp = conv.path_arrays(m)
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
            except Exception:            # logged whole; the process then exits non-zero
                self.failed = 'the evaluation failed'
                rospy.logerr('evaluator: the evaluation failed:\n%s' % traceback.format_exc())
            finally:
                # give latched ~metrics a moment to reach its subscribers (tests); with
                # none (a sweep's run) that second is a tenth of the run's wall time
                if self.metrics_pub.get_num_connections():
                    rospy.rostime.wallsleep(1.0)
                missing = wait_for_all(self.others, self.p.end_timeout)
                if missing:
                    rospy.logwarn('evaluator: ending without the metrics of %s'
                                  % ', '.join(missing))
                rospy.signal_shutdown('run evaluated')

    def finish(self, now, timed_out):
        rows, quats = self.rec.arrays()
        t0 = time.perf_counter()
        series = ev.Series(rows['tracker'], rows['target'], rows['estimate'],
                           rows['target_estimates'], self.waypoints, self.reached,
                           self.windows.follow, self.windows.run, now,
                           {k: rows[k] for k in self.lookalikes}, self.occluders)
        m = ev.evaluate(series, self.p.section(''))
        m.update(ev.command_delays(rows['target_estimates'][:, 0], self.references))
        m.update(ev.wind_met(self.p.wind_param and rospy.get_param(self.p.wind_param, None)))
        m.update(self.rec.run_metrics(m, self.wall0, now - self.sim0, timed_out,
                                      self.p.pacing_param and rospy.get_param(
                                          self.p.pacing_param, None)))
        title = '%s mode, %s path (%s transform)' % (self.p.mode, self.p.path, self.p.transform)
        table = ev.write_results(self.out, series, m, quats, title)
        try:
            ev.write_figures(self.out, series, m, title)
        except Exception:                # the metrics are kept and published all the same
            self.failed = 'the figures failed (the metrics were written and published)'
            rospy.logerr('evaluator: the figures failed, the metrics are kept:\n%s'
                         % traceback.format_exc())
        # what the evaluation cost (the soak benchmark's figures), added to metrics.json
        path = os.path.join(self.out, 'metrics.json')
        m = ev.add_cost(path, time.perf_counter() - t0)
        rospy.loginfo('evaluator: evaluated %d samples in %.2f s (peak resident memory %.0f MB)'
                      % (len(rows['tracker']) + len(rows['target']), m['evaluation_s'],
                         m['evaluator_peak_rss_mb']))
        with open(path) as f:
            self.metrics_pub.publish(String(f.read()))
        rospy.loginfo('evaluator: results in %s\n%s' % (self.out, table))
        print('\n' + table + '\nresults: %s' % self.out, flush=True)


def main():
    start('evaluator', Evaluator)
