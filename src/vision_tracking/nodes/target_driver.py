"""target_driver: moves the target along a path by cmd_vel.

Runs in the target's namespace; the logic is vision_tracking.control.driver.
Subscribes: ground_truth/state (nav_msgs/Odometry, world): the target's own pose
Publishes:  cmd_vel (geometry_msgs/Twist, yaw-aligned frame) at ~rate
            ~state (std_msgs/String, latched): waiting | transit | running | done
Params: vision_tracking.control.driver.SCHEMA (the README's table is made from it);
values in config/target.yaml.
Teleop reads keys from the terminal the node runs in (see vision_tracking.control.teleop).
"""
import select
import sys
import threading

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from vision_tracking import conversions as conv
from vision_tracking.control.driver import SCHEMA, TargetDriver
from vision_tracking.geometry import yaw_of_quat
from vision_tracking.nodes.common import node_params, quiet_at_shutdown, start


class DriverNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.driver = TargetDriver(p)
        self.pose = None
        self.state = None
        self.cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        self.state_pub = rospy.Publisher('~state', String, queue_size=1, latch=True)
        self.publish_state()
        self.sub = rospy.Subscriber('ground_truth/state', Odometry, self.on_odom, queue_size=5)
        if self.driver.teleop:
            threading.Thread(target=self.read_keys, daemon=True).start()
        self.timer = rospy.Timer(rospy.Duration(1.0 / p.rate), quiet_at_shutdown(self.tick))

    def publish_state(self):
        if self.driver.state != self.state:
            self.state = self.driver.state
            self.state_pub.publish(String(self.state))
            rospy.loginfo('target_driver: %s' % self.state)

    def on_odom(self, msg):
        try:
            _, pos, quat = conv.odometry_arrays(msg)
        except ValueError as e:
            rospy.logwarn_throttle(5.0, 'target_driver: pose dropped: %s' % e)
            return
        self.pose = (pos, yaw_of_quat(quat))

    def read_keys(self):
        if not sys.stdin.isatty():
            rospy.logwarn('target_driver: teleop needs a terminal (run it with rosrun)')
            return
        import termios
        import tty
        fd = sys.stdin.fileno()
        old = termios.tcgetattr(fd)
        try:
            tty.setcbreak(fd)
            rospy.loginfo('target_driver: teleop: i/k +-x, j/l +-y, u/o up/down, space stop')
            while not rospy.is_shutdown():
                if select.select([sys.stdin], [], [], 0.1)[0]:
                    self.driver.key(sys.stdin.read(1), rospy.get_time())
        finally:
            termios.tcsetattr(fd, termios.TCSADRAIN, old)

    def tick(self, event):
        if self.pose is None:
            return
        cmd = self.driver.step(rospy.get_time(), *self.pose)
        self.publish_state()
        if cmd is not None:
            self.cmd_pub.publish(conv.twist_msg(*cmd))


def main():
    start('target_driver', DriverNode)
