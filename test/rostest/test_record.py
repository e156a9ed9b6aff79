#!/usr/bin/env python3
"""rostest: demo.launch record:=true writes a bag that rosbag reads, with the camera, scan,
cmd_vel, pose and ground-truth topics in it.

Params: ~bag (the bag's path), ~recorder (node name, /record), ~timeout (wall s)."""
import os
import signal
import time
import unittest
from xmlrpc.client import ServerProxy

import rosbag
import rosgraph
import rospy
import rostest
from demo_metrics import wait_for_metrics

TOPICS = ['/tracker/downward_cam/camera/image', '/tracker/downward_cam/camera/camera_info',
          '/tracker/scan', '/tracker/cmd_vel', '/target/cmd_vel', '/tracker/slam_out_pose',
          '/tracker/ground_truth/state', '/target/ground_truth/state', '/tf']


class Record(unittest.TestCase):

    def test_bag(self):
        started = time.time()
        m = wait_for_metrics(rospy.get_param('~timeout', 400.0))
        self.assertIsNotNone(m, 'no metrics from the evaluator: the run did not end')
        # stop the recorder as a user would (Ctrl-C): it closes and indexes the bag
        name = rospy.get_param('~recorder', '/record')
        api = rosgraph.Master(rospy.get_name()).lookupNode(name)
        pid = ServerProxy(api).getPid(rospy.get_name())[2]
        os.kill(pid, signal.SIGINT)
        path = rospy.get_param('~bag')
        deadline = time.time() + 60
        while (not os.path.exists(path) or os.path.exists(path + '.active')) and \
                time.time() < deadline:
            time.sleep(0.2)
        self.assertTrue(os.path.exists(path), 'no bag at %s' % path)
        # this run's bag, not one an earlier run left in the same place
        self.assertGreater(os.path.getmtime(path), started, 'a stale bag at %s' % path)
        with rosbag.Bag(path) as b:
            info = b.get_type_and_topic_info().topics
            for t in TOPICS:
                self.assertIn(t, info)
                self.assertGreater(info[t].message_count, 0, t)
            self.assertEqual(info['/tracker/downward_cam/camera/image'].msg_type,
                             'sensor_msgs/Image')
            n = sum(1 for _ in b.read_messages(topics=['/tracker/scan']))
            self.assertEqual(n, info['/tracker/scan'].message_count)
            self.assertGreater(n, 400)                 # 40 Hz over a run of 20 s and more
            _, m, _ = next(b.read_messages(topics=['/tracker/downward_cam/camera/image']))
            self.assertEqual((m.width, m.height), (640, 480))
            rospy.loginfo('record metric: %d topics, %d scans, %.1f s in %s',
                          len(info), n, b.get_end_time() - b.get_start_time(), path)


if __name__ == '__main__':
    rospy.init_node('test_record')
    rostest.rosrun('vision_tracking', 'record', Record)
