#!/usr/bin/env python3
"""rostest: a whole demo run (demo.launch), scored twice: by the evaluator's metrics, and
by this test itself from the two ground truths (not trusting the evaluator).

Params: ~max (dict metric -> upper bound), ~min (dict metric -> lower bound),
        ~equal (list of [metric, other metric]), ~timeout (wall s),
        ~own_max, ~own_min (dicts of this test's own figures -> bounds):
          live:  tracking_rmse (m, time-aligned tracker-target xy distance from the
                 target's start, or the first time the tracker is within 0.25 m if later,
                 to when it is done), tracked (share of the target's run within 0.25 m),
                 acquisition_s (that first time, sim s)
          paper: coverage (share of the target's path, shifted by the start offset,
                 within 0.1 m of the tracker's following path), far (m, RMS distance
                 from the target's shifted path to the tracker's)
        ~require_success (bool, default true): the evaluator's success;
        ~seen_states (list): follower states that must have been seen;
        ~agree (m): the evaluator's tracking_rmse_m (live) or path_rmse_target_to_tracker_m
                 (paper) within this of this test's own figure;
        ~max_latency (dict topic -> s): p95 of the age (sim time at arrival - stamp) of
                 each stamped topic named (STAMPED: e.g. tracker/target_position,
                 tracker/slam_out_pose:
                 the pipeline's latency in simulated time, which the clock's lag hold
                 keeps a machine's speed out of);
        ~evo_dir (the run's output_dir): evo_ape (evo, a test requirement) on the run's TUM
                 files gives the evaluator's slam_ate_m and (live) target_estimate_rmse_m
                 within ~evo_agree m (default 0.001): xy (--project_to_plane xy), not
                 aligned, on the stamps both files have (--t_max_diff 0.001)."""
import bisect
import json
import os
import re
import subprocess
import threading
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PointStamped, PoseStamped
from std_msgs.msg import String
from vision_tracking.ros.startup import say_ready

from demo_metrics import ground_truth_subscribers, say_margin, wait_for_metrics


#: the stamped topics ~max_latency may name, by their last name: their types
STAMPED = {'target_position': PointStamped, 'desired_point': PointStamped,
           'slam_out_pose': PoseStamped, 'pose': PoseStamped}


def latency_bounds():
    """~max_latency as {topic: s} (the param server nests a key with a '/')."""
    def flat(d, prefix=''):
        out = {}
        for k, v in d.items():
            out.update(flat(v, prefix + k + '/') if isinstance(v, dict) else {prefix + k: v})
        return out
    return flat(rospy.get_param('~max_latency', {}))


class Demo(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.gt = {'tracker': [], 'target': []}
        self.windows = {'running': None, 'done': None, 'following': None, 'fdone': None}
        self.follower_states = []
        self.subs = ground_truth_subscribers(self.on_gt) + [
            rospy.Subscriber('/target/target_driver/state', String, self.on_driver,
                             queue_size=10),
            rospy.Subscriber('/tracker/trajectory_follower/state', String, self.on_follower,
                             queue_size=10)]
        self.ages = {}
        for topic in latency_bounds():
            self.ages[topic] = []
            cls = STAMPED[topic.split('/')[-1]]
            self.subs.append(rospy.Subscriber('/' + topic.lstrip('/'), cls, self.on_stamped,
                                              callback_args=topic, queue_size=100))
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_stamped(self, m, topic):
        self.ages[topic].append(rospy.get_time() - m.header.stamp.to_sec())

    def on_gt(self, m, who):
        p = m.pose.pose.position
        with self.lock:
            self.gt[who].append((m.header.stamp.to_sec(), p.x, p.y))

    def _mark(self, key, who):
        """Note when ``key`` happened: this node's clock, or the latest ground-truth stamp
        of ``who`` when that is later (this node's /clock connection may come late)."""
        with self.lock:
            if self.windows[key] is None:
                last = self.gt[who][-1][0] if self.gt[who] else 0.0
                self.windows[key] = max(rospy.get_time(), last)

    def on_driver(self, m):
        if m.data in ('running', 'done'):
            self._mark(m.data, 'target')

    def on_follower(self, m):
        self.follower_states.append(m.data)
        if m.data == 'following':
            self._mark('following', 'tracker')
        elif m.data == 'done':
            self._mark('fdone', 'tracker')

    def own_figures(self, mode):
        with self.lock:
            trk = np.array(self.gt['tracker'])
            tgt = np.array(self.gt['target'])
            w = dict(self.windows)
        self.assertGreater(len(trk), 500, 'no ground truth heard')
        self.assertIsNotNone(w['running'], 'the target never ran')
        t_run, t_done = w['running'], w['done'] or tgt[-1, 0]
        if mode == 'live':
            ix = np.interp(trk[:, 0], tgt[:, 0], tgt[:, 1])
            iy = np.interp(trk[:, 0], tgt[:, 0], tgt[:, 2])
            d_all = np.hypot(trk[:, 1] - ix, trk[:, 2] - iy)
            # the approach ends the first time the tracker is within 0.25 m of the target
            close = np.nonzero(d_all < 0.25)[0]
            t_acq = float(trk[close[0], 0]) if len(close) else float('inf')
            t0 = max(t_run, t_acq)
            sel = (trk[:, 0] >= t0) & (trk[:, 0] <= t_done)
            run = (trk[:, 0] >= t_run) & (trk[:, 0] <= t_done)
            d = d_all[sel]
            return {'tracking_rmse': float(np.sqrt(np.mean(d ** 2))) if len(d) else 1e9,
                    'tracked': float(np.mean(d_all[run] < 0.25)), 'acquisition_s': t_acq}
        # paper: the target's lap shifted by the start offset, against the tracker's path
        # while it followed; nearest points (both paths are sampled at 100 Hz)
        self.assertIsNotNone(w['following'], 'the tracker never followed')
        i = bisect.bisect_left(list(tgt[:, 0]), t_run)
        j = bisect.bisect_left(list(trk[:, 0]), t_run)
        offset = trk[j, 1:3] - tgt[i, 1:3]
        lap = tgt[(tgt[:, 0] >= t_run) & (tgt[:, 0] <= t_done), 1:3] + offset
        flown = trk[(trk[:, 0] >= w['following']) &
                    (trk[:, 0] <= (w['fdone'] or trk[-1, 0])), 1:3]
        d = np.array([np.min(np.hypot(*(flown - p).T)) for p in lap[::5]])
        return {'coverage': float(np.mean(d <= 0.1)), 'far': float(np.sqrt(np.mean(d ** 2)))}

    def test_metrics(self):
        m = wait_for_metrics(rospy.get_param('~timeout', 400.0))
        self.assertIsNotNone(m, 'no metrics from the evaluator')
        rospy.loginfo('demo metric: %s', json.dumps(m, sort_keys=True))
        self.assertTrue(m.get('completed'), 'the run did not finish')
        if rospy.get_param('~require_success', True):
            self.assertTrue(m.get('success'), 'the evaluator says the run failed')
        for state in rospy.get_param('~seen_states', []):
            self.assertIn(state, self.follower_states, 'the follower was never %s' % state)
        for kind in ('max', 'min'):
            for k, bound in rospy.get_param('~' + kind, {}).items():
                self.assertIsNotNone(m.get(k), k)
                say_margin(self, k, m[k], bound, kind)
        for a, b in rospy.get_param('~equal', []):
            self.assertEqual(m[a], m[b], '%s != %s' % (a, b))
        own = self.own_figures(m['mode'])
        rospy.loginfo('demo own figures (from ground truth, by the test): %s',
                      json.dumps(own, sort_keys=True))
        for kind in ('max', 'min'):
            for k, bound in rospy.get_param('~own_' + kind, {}).items():
                say_margin(self, 'own ' + k, own[k], bound, kind)
        agree = rospy.get_param('~agree', None)
        if agree is not None:
            key, mine = (('tracking_rmse_m', own['tracking_rmse']) if m['mode'] == 'live'
                         else ('path_rmse_target_to_tracker_m', own['far']))
            self.assertLess(abs(m[key] - mine), agree,
                            'the evaluator (%s %.4f) and this test (%.4f) disagree'
                            % (key, m[key], mine))

        for topic, bound in latency_bounds().items():
            ages = np.array(self.ages[topic])
            self.assertGreater(len(ages), 100, 'too few %s heard' % topic)
            p95 = float(np.percentile(ages, 95))
            rospy.loginfo('demo latency: %s p95 %.4f s, max %.4f s (sim time, %d messages)',
                          topic, p95, ages.max(), len(ages))
            say_margin(self, '%s p95 age' % topic, p95, bound, 'max')

        evo_dir = rospy.get_param('~evo_dir', '')
        if evo_dir:
            self.check_evo(m, evo_dir, rospy.get_param('~evo_agree', 0.001))

    def check_evo(self, m, out, agree):
        pairs = [('slam_ate_m', 'tracker_ground_truth.tum', 'tracker_estimate.tum')]
        if m['mode'] == 'live':
            pairs.append(('target_estimate_rmse_m', 'target_ground_truth.tum',
                          'target_estimate.tum'))
        for key, ref, est in pairs:
            cmd = ['evo_ape', 'tum', os.path.join(out, ref), os.path.join(out, est),
                   '--project_to_plane', 'xy', '--t_max_diff', '0.001', '--no_warnings']
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, 'evo_ape failed: %s' % r.stderr[-2000:])
            got = re.search(r'^\s*rmse\s+([0-9.eE+-]+)', r.stdout, re.M)
            self.assertIsNotNone(got, 'no rmse in evo_ape output: %s' % r.stdout[-2000:])
            rmse = float(got.group(1))
            rospy.loginfo('evo_ape %s: rmse %.6f, the evaluator\'s %s %.6f', est, rmse, key,
                          m[key])
            self.assertLess(abs(rmse - m[key]), agree, 'evo_ape %s rmse %.6f vs %s %.6f'
                            % (est, rmse, key, m[key]))


if __name__ == '__main__':
    rospy.init_node('test_demo')
    rostest.rosrun('vision_tracking', 'demo', Demo)
