#!/usr/bin/env python3
"""A 2D SLAM of the test's own for demo_live_external.test (localization:=external_2d
external_pose:=none): the tracker's ground truth as a hector_mapping-like 2D pose on
/tracker/slam_out_pose (x, y, yaw; z = 0, roll = pitch = 0, frame map), every
~every-th odometry message (100 Hz / 4: 25 Hz, not the stand-in's 40), no covariance
topic. Nothing of the package writes that topic in this test: only this node."""
import math

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry


def main():
    rospy.init_node('slam_2d')
    every = rospy.get_param('~every', 4)
    pub = rospy.Publisher('/tracker/slam_out_pose', PoseStamped, queue_size=10)
    count = [0]

    def on_odom(m):
        count[0] += 1
        if count[0] % every:
            return
        q = m.pose.pose.orientation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        p = PoseStamped()
        p.header.stamp, p.header.frame_id = m.header.stamp, 'map'
        p.pose.position.x, p.pose.position.y = m.pose.pose.position.x, m.pose.pose.position.y
        p.pose.orientation.z, p.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        pub.publish(p)
    rospy.Subscriber('/tracker/ground_truth/state', Odometry, on_odom, queue_size=20)
    rospy.spin()


if __name__ == '__main__':
    main()
