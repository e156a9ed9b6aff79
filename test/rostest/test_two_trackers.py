#!/usr/bin/env python3
"""rostest: two trackers and one target in one simulation (two_trackers.launch).

Each tracker's evaluator (/evaluator_<ns>/metrics) must report it tracked the target:
tracking_rmse_m <= ~max_tracking_rmse, slam_ate_m <= ~max_slam_ate, tracked_fraction >=
~min_tracked_fraction, success; its files in ~output_dir/<ns>. Nothing collides: in /tf and
/tf_static no child frame comes from two nodes (nor from two parents), every vehicle frame
is under its vehicle's namespace, each tracker's base_link hangs off its own map frame;
no topic but the shared ones (/tf, /tf_static, /rosout, /diagnostics) has two publishers.

Params: ~trackers (list of namespaces), the bounds above, ~timeout (wall s, default 360).
"""
import os
import threading
import unittest

import rosgraph
import rospy
import rostest
from tf2_msgs.msg import TFMessage
from vision_tracking.ros.startup import say_ready

from demo_metrics import wait_for_all_metrics

SHARED = ('/tf', '/tf_static', '/rosout', '/diagnostics')


class TwoTrackers(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.frames = {}                 # child frame -> {(parent, publishing node)}
        self.subs = [rospy.Subscriber(t, TFMessage, self.on_tf, queue_size=1000)
                     for t in ('/tf', '/tf_static')]
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_tf(self, m):
        who = m._connection_header.get('callerid', '?')
        with self.lock:
            for t in m.transforms:
                self.frames.setdefault(t.child_frame_id.strip('/'), set()).add(
                    (t.header.frame_id.strip('/'), who))

    def test_both_track_and_nothing_collides(self):
        trackers = rospy.get_param('~trackers')
        timeout = rospy.get_param('~timeout', 360.0)
        # the topics while the run goes (the nodes are all up once the clock runs)
        while rospy.get_time() < 5.0 and not rospy.is_shutdown():
            rospy.rostime.wallsleep(0.2)
        pubs, _, _ = rosgraph.Master(rospy.get_name()).getSystemState()
        got = wait_for_all_metrics(timeout, ['/evaluator_%s/metrics' % ns for ns in trackers])
        metrics = {ns: got['/evaluator_%s/metrics' % ns] for ns in trackers}
        for ns in trackers:
            self.assertIsNotNone(metrics[ns], 'no metrics from %s\'s evaluator' % ns)
        for ns, m in metrics.items():
            rospy.loginfo('%s: tracking_rmse_m %.4f, slam_ate_m %.4f, tracked %.3f', ns,
                          m['tracking_rmse_m'], m['slam_ate_m'], m['tracked_fraction'])
            self.assertLessEqual(m['tracking_rmse_m'], rospy.get_param('~max_tracking_rmse'),
                                 ns)
            self.assertLessEqual(m['slam_ate_m'], rospy.get_param('~max_slam_ate'), ns)
            self.assertGreaterEqual(m['tracked_fraction'],
                                    rospy.get_param('~min_tracked_fraction'), ns)
            self.assertTrue(m['success'], ns)
            self.assertTrue(os.path.isfile(os.path.join(rospy.get_param('~output_dir'), ns,
                                                        'metrics.json')), ns)
        with self.lock:
            frames = dict(self.frames)
        for child, sources in frames.items():
            self.assertEqual(len(sources), 1, 'tf frame %s published by %s' % (child, sources))
        vehicles = list(trackers) + ['target']
        for child in frames:
            self.assertIn(child.split('/')[0], vehicles,
                          'frame %s is under no vehicle namespace' % child)
        for ns in trackers:
            (parent, _), = frames['%s/base_link' % ns]
            self.assertEqual(parent, '%s/map' % ns)
            (parent, _), = frames['%s/map' % ns]
            self.assertEqual(parent, 'world')
            for s in ('laser0_frame', 'downward_cam_optical_frame', 'sonar_link'):
                (parent, _), = frames['%s/%s' % (ns, s)]
                self.assertEqual(parent, '%s/base_link' % ns)
        twice = [(t, names) for t, names in pubs if t not in SHARED and len(names) > 1]
        self.assertEqual(twice, [], 'topics with two publishers: %s' % twice)
        for ns in trackers:
            own = [t for t, _ in pubs if t.startswith('/%s/' % ns)]
            for name in ('cmd_vel', 'slam_out_pose', 'target_position', 'scan'):
                self.assertIn('/%s/%s' % (ns, name), own)


if __name__ == '__main__':
    rospy.init_node('test_two_trackers')
    rostest.rosrun('vision_tracking', 'two_trackers', TwoTrackers)
