#!/usr/bin/env python3
"""rostest: target_position (pinhole) against the target's ground truth while the target
flies its rectangle under the hovering tracker."""
import threading
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import Odometry
from std_msgs.msg import String
from vision_tracking.ros.startup import say_ready

from vision_tracking.msg import TargetDetection


class Perception(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.gt = {}
        self.est = []
        self.dets = []
        self.images = 0
        self.state = None
        rospy.Subscriber('/target/ground_truth/state', Odometry, self.on_gt, queue_size=500)
        rospy.Subscriber('/tracker/target_position', PointStamped, self.on_est, queue_size=100)
        rospy.Subscriber('/tracker/target_detection', TargetDetection, self.on_det,
                         queue_size=100)
        rospy.Subscriber('/target/target_driver/state', String, self.on_state, queue_size=5)
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_gt(self, m):
        p = m.pose.pose.position
        with self.lock:
            self.gt[m.header.stamp.to_nsec()] = (p.x, p.y, p.z)

    def on_est(self, m):
        with self.lock:
            self.est.append((m.header.stamp.to_nsec(), m.point.x, m.point.y))

    def on_det(self, m):
        with self.lock:
            self.dets.append((m.header.stamp.to_nsec(), m.found))

    def on_state(self, m):
        self.state = m.data

    def test_target_position_matches_ground_truth(self):
        max_t = rospy.get_param('~max_sim_time', 40.0)
        r = rospy.Rate(10)
        while not rospy.is_shutdown() and self.state != 'done' and rospy.get_time() < max_t:
            r.sleep()
        rospy.sleep(0.5)
        self.assertEqual(self.state, 'done', 'the target did not finish its path')
        with self.lock:
            gt, est, dets = dict(self.gt), list(self.est), list(self.dets)
        # frames while the target flew (after the start delay)
        t_start = 2.0e9
        dets = [d for d in dets if d[0] >= t_start]
        found = sum(1 for _, f in dets if f) / max(len(dets), 1)
        err = [np.hypot(x - gt[t][0], y - gt[t][1]) for t, x, y in est
               if t in gt and t >= t_start]
        rmse = float(np.sqrt(np.mean(np.square(err)))) if err else float('inf')
        rospy.loginfo('perception metric: %d frames, found %.3f, %d matched estimates, '
                      'RMSE %.4f m, max %.4f m', len(dets), found, len(err), rmse,
                      max(err) if err else float('nan'))
        self.assertGreater(len(dets), 300)
        self.assertGreaterEqual(found, rospy.get_param('~min_found'))
        self.assertGreater(len(err), 0.9 * len(dets) * found)
        self.assertLessEqual(rmse, rospy.get_param('~max_rmse'))
        self.assertLessEqual(max(err), rospy.get_param('~max_error'))


if __name__ == '__main__':
    rospy.init_node('test_perception')
    rostest.rosrun('vision_tracking', 'perception', Perception)
