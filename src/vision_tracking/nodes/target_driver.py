"""target_driver: moves the target along a path by cmd_vel.

Runs in the target's namespace.
Subscribes: ground_truth/state (nav_msgs/Odometry, world): the target's own pose
Publishes:  cmd_vel (geometry_msgs/Twist, yaw-aligned frame) at ~rate
            ~state (std_msgs/String, latched): waiting | transit | running | done
Params (config/target.yaml):
  ~path (str, rectangle)   rectangle | circle | figure8 | waypoints | teleop
  ~center ([-2.4, -0.2] m) centre of rectangle / circle / figure8
  ~size ([2.0, 1.6] m)     rectangle and figure8 extents (x, y)
  ~radius (0.8 m)          circle
  ~waypoints_file (str)    YAML {waypoints: [[x, y], ...], closed: bool}
  ~speed (0.3 m/s)         constant speed along the path
  ~altitude (0.3 m)        flight height
  ~repeats (1)             laps of a closed path
  ~start_delay (2.0 s)     sim time to wait before moving (the tracker settles)
  ~kp (3.0 1/s)            position gain around the moving reference
  ~vehicle_lag (0.0 s)     the vehicle's velocity time constant: the reference's velocity
                           is commanded that far ahead (1/3 s for hector's kp 3: the
                           target keeps closer to its path)
  ~rate (50 Hz)            command rate
Teleop reads keys from the terminal the node runs in (see vision_tracking.teleop).
"""
import math
import select
import sys
import threading

import numpy as np
import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from vision_tracking.config import ConfigError, non_negative, positive
from vision_tracking.geometry import yaw_of_quat
from vision_tracking.nodes.common import node_params, quiet_at_shutdown, start
from vision_tracking.paths import PathFollower, make_path
from vision_tracking.teleop import Teleop

DEFAULTS = {'path': 'rectangle', 'center': [-2.4, -0.2], 'size': [2.0, 1.6], 'radius': 0.8,
            'waypoints_file': '', 'speed': 0.3, 'altitude': 0.3, 'repeats': 1,
            'start_delay': 2.0, 'kp': 3.0, 'rate': 50.0, 'vehicle_lag': 0.0}


class DriverNode(object):

    def __init__(self):
        p = node_params(DEFAULTS, 'target_driver')
        self.teleop = None
        if p['path'] == 'teleop':
            self.teleop = Teleop(positive('~speed', p['speed']))
        else:
            path = make_path(p['path'], p['center'], p['size'], p['radius'],
                             p['waypoints_file'])
            self.follower = PathFollower(path, p['speed'], p['altitude'], p['repeats'],
                                         kp=positive('~kp', p['kp']),
                                         lag=p['vehicle_lag'])
        self.altitude = float(p['altitude'])
        self.start_delay = non_negative('~start_delay', p['start_delay'])
        rate = positive('~rate', p['rate'])
        self.pose = None
        self.state = None
        self.cmd_pub = rospy.Publisher('cmd_vel', Twist, queue_size=10)
        self.state_pub = rospy.Publisher('~state', String, queue_size=1, latch=True)
        self.set_state('waiting')
        self.sub = rospy.Subscriber('ground_truth/state', Odometry, self.on_odom, queue_size=5)
        if self.teleop:
            threading.Thread(target=self.read_keys, daemon=True).start()
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), quiet_at_shutdown(self.tick))

    def set_state(self, s):
        if s != self.state:
            self.state = s
            self.state_pub.publish(String(s))
            rospy.loginfo('target_driver: %s' % s)

    def on_odom(self, msg):
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        vals = [p.x, p.y, p.z, q.x, q.y, q.z, q.w]
        if not all(math.isfinite(v) for v in vals):
            rospy.logwarn_throttle(5.0, 'target_driver: non-finite pose dropped')
            return
        self.pose = (np.array(vals[:3]), yaw_of_quat(vals[3:]))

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
                    self.teleop.key(sys.stdin.read(1), rospy.get_time())
        finally:
            termios.tcsetattr(fd, termios.TCSADRAIN, old)

    def tick(self, event):
        if self.pose is None:
            return
        now = rospy.get_time()
        pos, yaw = self.pose
        if self.teleop:
            v = self.teleop.command(now)
            self.set_state('running')
        else:
            if now < self.start_delay:
                return
            v = self.follower.command(now, pos)
            self.set_state(self.follower.phase)
        c, s = math.cos(yaw), math.sin(yaw)
        cmd = Twist()
        cmd.linear.x = c * v[0] + s * v[1]          # world -> yaw-aligned frame
        cmd.linear.y = -s * v[0] + c * v[1]
        cmd.linear.z = v[2]
        cmd.angular.z = -1.0 * math.atan2(math.sin(yaw), math.cos(yaw))   # keep yaw 0
        self.cmd_pub.publish(cmd)


def main():
    start('target_driver', DriverNode)
