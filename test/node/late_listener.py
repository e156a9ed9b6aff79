#!/usr/bin/env python3
"""A node of a test's own added to demo.launch (test_startup.py): it listens to the
target's ground truth and the tracker's camera and writes the stamps of the first message
of each to ~out (JSON). With ~handshake it says when it is ready as this package's nodes
do (ros.startup) and makes its subscriptions only ~delay s (wall) after its start, so that
only the handshake can make it hear the first messages."""
import json

import rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image

from vision_tracking.ros import startup


def main():
    rospy.init_node('late_listener')
    handshake = rospy.get_param('~handshake', False)
    if handshake:
        startup.say_starting()
        rospy.rostime.wallsleep(rospy.get_param('~delay', 3.0))
    first = {}

    def heard(m, what):
        if what not in first:
            first[what] = m.header.stamp.to_sec()
            if len(first) == 2:
                with open(rospy.get_param('~out'), 'w') as f:
                    json.dump(first, f)
    subs = [rospy.Subscriber('/target/ground_truth/state', Odometry, heard,
                             callback_args='ground_truth', queue_size=100),
            rospy.Subscriber('/tracker/downward_cam/camera/image', Image, heard,
                             callback_args='image', queue_size=10)]
    if handshake:
        startup.say_ready()
    rospy.spin()
    del subs


if __name__ == '__main__':
    main()
