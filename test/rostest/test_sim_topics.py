#!/usr/bin/env python3
"""rostest: each of sim.launch's topics has its type, its rate in sim time within 10 %,
the camera 640x480, the scan 1081 beams, and /clock advances."""
import math
import threading
import unittest

import rosgraph
import rospy
import rostest
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, Imu, LaserScan, Range
from vision_tracking.ros.startup import say_ready

EXPECTED = {  # topic: (type, rate Hz)
    '/tracker/downward_cam/camera/image': (Image, 20.0),
    '/tracker/downward_cam/camera/camera_info': (CameraInfo, 20.0),
    '/tracker/scan': (LaserScan, 40.0),
    '/tracker/pressure_height': (PointStamped, 10.0),
    '/tracker/sonar_height': (Range, 10.0),
    '/tracker/raw_imu': (Imu, 100.0),
    '/tracker/ground_truth/state': (Odometry, 100.0),
    '/target/ground_truth/state': (Odometry, 100.0),
}


class SimTopics(unittest.TestCase):

    def setUp(self):
        self.t0 = rospy.get_param('~window_start', 1.0)
        self.t1 = rospy.get_param('~window_end', 8.0)
        self.tol = rospy.get_param('~tolerance', 0.10)
        self.lock = threading.Lock()
        self.stamps = {t: [] for t in EXPECTED}
        self.last = {}
        self.clock = []
        self.subs = [rospy.Subscriber(t, cls, self.on_msg, callback_args=t, queue_size=200,
                                      buff_size=2 ** 24)
                     for t, (cls, _) in EXPECTED.items()]
        self.subs.append(rospy.Subscriber('/clock', Clock, self.on_clock, queue_size=1000))
        say_ready()          # the clock starts once this node listens (wait_for_nodes)

    def on_msg(self, msg, topic):
        with self.lock:
            self.stamps[topic].append(msg.header.stamp.to_sec())
            self.last[topic] = msg

    def on_clock(self, msg):
        with self.lock:
            self.clock.append(msg.clock.to_sec())

    def test_topics(self):
        r = rospy.Rate(20)
        # wait (sim time) until the window has passed
        while not rospy.is_shutdown() and rospy.get_time() < self.t1 + 0.5:
            r.sleep()
        with self.lock:
            stamps = {t: list(s) for t, s in self.stamps.items()}
            clock = list(self.clock)
        # types as the master sees them
        master = rosgraph.Master('/test_sim_topics')
        types = dict(master.getTopicTypes())
        for topic, (cls, rate) in EXPECTED.items():
            self.assertEqual(types.get(topic), cls._type, topic)
            n = sum(1 for s in stamps[topic] if self.t0 <= s < self.t1)
            measured = n / (self.t1 - self.t0)
            rospy.loginfo('%s: %.1f Hz (expected %.1f)', topic, measured, rate)
            self.assertLessEqual(abs(measured - rate), self.tol * rate,
                                 '%s at %.2f Hz, expected %.1f' % (topic, measured, rate))
        img = self.last['/tracker/downward_cam/camera/image']
        self.assertEqual((img.width, img.height), (640, 480))
        self.assertEqual(len(img.data), img.step * img.height)
        info = self.last['/tracker/downward_cam/camera/camera_info']
        self.assertAlmostEqual(info.K[0], 320.0 / math.tan(math.radians(50)), places=3)
        scan = self.last['/tracker/scan']
        self.assertEqual(len(scan.ranges), 1081)
        self.assertEqual(scan.header.frame_id, 'tracker/laser0_frame')
        self.assertEqual(img.header.frame_id, 'tracker/downward_cam_optical_frame')
        # /clock advances monotonically, past the window
        self.assertGreater(len(clock), 100)
        self.assertTrue(all(b >= a for a, b in zip(clock, clock[1:])))
        self.assertGreater(clock[-1], self.t1)


if __name__ == '__main__':
    rospy.init_node('test_sim_topics')
    rostest.rosrun('vision_tracking', 'sim_topics', SimTopics)
