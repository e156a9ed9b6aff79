#!/usr/bin/env python3
"""rostest: trajectory_follower's track_target on the live demo, the simulated vehicle's
ground truth judging it: a goal preempted while the tracker follows the moving target
leaves it hovering (its speed below ~max_hover_speed within ~hover_within s of the
cancel), and a goal of a few seconds succeeds with the result's figures."""
import math
import threading
import unittest

import actionlib
import rospy
import rostest
from nav_msgs.msg import Odometry

from vision_tracking.msg import TrackTargetAction, TrackTargetGoal
from vision_tracking.ros.startup import say_ready


class Actions(unittest.TestCase):

    def setUp(self):
        self.lock = threading.Lock()
        self.speed = []                  # (sim t, xy speed m/s) of the tracker
        rospy.Subscriber('/tracker/ground_truth/state', Odometry, self.on_gt, queue_size=200)
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_gt(self, m):
        v = m.twist.twist.linear
        with self.lock:
            self.speed.append((m.header.stamp.to_sec(), math.hypot(v.x, v.y)))

    def test_preempt_hovers_and_a_goal_succeeds(self):
        client = actionlib.SimpleActionClient('/tracker/trajectory_follower/track_target',
                                              TrackTargetAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60)))
        while rospy.get_time() < 6.0 and not rospy.is_shutdown():
            rospy.sleep(0.1)
        client.send_goal(TrackTargetGoal(duration=0.0))
        # following the moving target: the tracker moves
        t_end = rospy.get_time() + 20.0
        while rospy.get_time() < t_end:
            rospy.sleep(0.1)
            with self.lock:
                if self.speed and self.speed[-1][1] > 0.2:
                    break
        with self.lock:
            moving = self.speed[-1][1]
        self.assertGreater(moving, 0.2, 'the tracker does not follow the target')
        t_cancel = rospy.get_time()
        client.cancel_goal()
        self.assertTrue(client.wait_for_result(rospy.Duration(10)))
        self.assertEqual(client.get_state(), actionlib.GoalStatus.PREEMPTED)
        within = rospy.get_param('~hover_within', 2.0)
        while rospy.get_time() < t_cancel + within + 2.0:
            rospy.sleep(0.1)
        with self.lock:
            after = [v for t, v in self.speed if t_cancel + within <= t <= t_cancel + within + 2]
        rospy.loginfo('actions metric: speed at the cancel %.3f m/s, %.1f-%.1f s after it max '
                      '%.3f m/s', moving, within, within + 2, max(after))
        self.assertGreater(len(after), 50)
        self.assertLess(max(after), rospy.get_param('~max_hover_speed', 0.1))
        # a goal of 8 s: tracking again (from where it hovered, behind the target), a
        # result with figures
        feedback = []
        client.send_goal(TrackTargetGoal(duration=8.0), feedback_cb=feedback.append)
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        self.assertEqual(client.get_state(), actionlib.GoalStatus.SUCCEEDED)
        r = client.get_result()
        rospy.loginfo('actions metric: result %s', str(r).replace('\n', ', '))
        self.assertTrue(r.success)
        self.assertGreaterEqual(r.duration, 8.0)
        self.assertGreater(r.in_view_fraction, 0.9)
        self.assertGreater(r.estimates, 120)
        self.assertGreaterEqual(r.tracking_error_max_m, r.tracking_error_rms_m)
        self.assertLess(r.tracking_error_rms_m, rospy.get_param('~max_error_rms', 0.4))
        # caught up: the last second's error estimates small
        last = [f.tracking_error_m for f in feedback if f.elapsed >= 7.0]
        rospy.loginfo('actions metric: the last second\'s tracking error estimates %s',
                      ['%.3f' % e for e in last])
        self.assertTrue(last)
        self.assertLess(max(last), rospy.get_param('~max_final_error', 0.15))


if __name__ == '__main__':
    rospy.init_node('test_actions')
    rostest.rosrun('vision_tracking', 'actions', Actions)
