"""target_driver: moves the target along a path by cmd_vel.

Runs in the target's namespace; the logic is vision_tracking.control.driver.
Subscribes: ground_truth/state (nav_msgs/Odometry, world): the target's own pose;
            ~path crossing (a look-alike): target_odom (nav_msgs/Odometry, world), the
            vehicle it crosses (remap it to /target/ground_truth/state)
Publishes:  cmd_vel (geometry_msgs/Twist, yaw-aligned frame) on a pose at most every
            1/~rate s of the poses' stamps
            ~state (std_msgs/String, latched): waiting | transit | running | done
            ~tick (vision_tracking/Tick, latched): each tick done, for the simulator's
            lockstep (ros.ticks)
            /diagnostics: the input's rate and age, dropped poses, the state
A pose that is not finite, not a unit quaternion, stamped in the past or future
(~max_stamp_age, ~max_stamp_lead) or not after the last is dropped and counted; without a
pose for ~pose_timeout s the target is stopped (no cmd_vel: the vehicle holds).
Params: SCHEMA below (driver.SCHEMA and the node's own; doc/nodes.md's table is made from it);
values in config/target.yaml.
Teleop reads keys from the terminal the node runs in (see vision_tracking.control.teleop).
"""
import select
import sys
import threading

import numpy as np
import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.control import driver
from vision_tracking.control.driver import TargetDriver
from vision_tracking.geometry import quat_to_matrix, yaw_of_quat
from vision_tracking.health import OK, WARN
from vision_tracking.ros.diagnostics import Health, Warnings
from vision_tracking.ros.lifecycle import start
from vision_tracking.ros.params import HEALTH, STAMPS, node_params
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.ros.ticks import CountingPublisher, InputTicks

SCHEMA = P.Schema('target_driver', driver.SCHEMA.prefixed('') + [
    P.pos('pose_timeout', 0.5, 'no pose for this long: no cmd_vel (the vehicle holds)', 's'),
] + HEALTH + STAMPS)


class DriverNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.driver = TargetDriver(p.section(''))
        self.poses = []                  # the latest (t, (position, yaw)) of its own
        self.targets = []                # crossing: the latest (position, velocity, t) world
        self.waiting = None              # crossing: a tick's stamp waiting for the target's
        self.lock = threading.Lock()
        self.state = None
        self.warn = Warnings('target_driver')
        self.cmd_pub = CountingPublisher(sync_publisher('cmd_vel', Twist))
        self.state_pub = rospy.Publisher('~state', String, queue_size=1, latch=True)
        self.publish_state()
        self.health = Health('target_driver', p, self.warn, self.diagnose)
        self.pose_timeout = p.pose_timeout
        # a command on the pose at most every 1/~rate s of its stamps (not on a timer: a
        # timer's tick would take whichever pose had come, a run different on every machine)
        self.ticks = InputTicks(1.0 / p.rate, lambda: self.cmd_pub.count,
                                rospy.resolve_name('ground_truth/state'))
        self.sub = self.health.subscribe('ground_truth/state', Odometry, self.on_odom,
                                         queue_size=5, timeout=p.pose_timeout)
        if self.driver.crossing:
            self.target_sub = self.health.subscribe('target_odom', Odometry, self.on_target,
                                                    queue_size=5, timeout=p.pose_timeout)
        if self.driver.teleop:
            threading.Thread(target=self.read_keys, daemon=True).start()

    def publish_state(self):
        if self.driver.state != self.state:
            self.state = self.driver.state
            self.state_pub.publish(String(self.state))
            rospy.loginfo('target_driver: %s' % self.state)

    def diagnose(self):
        return (WARN if self.health.stale('ground_truth/state') else OK), self.driver.state, []

    def on_odom(self, msg):
        try:
            t, pos, quat = conv.odometry_arrays(msg)
        except ValueError as e:
            return self.warn('pose dropped: %s' % e)
        if not self.health.fresh(t, 'pose'):     # (also: not after the last)
            return
        with self.lock:
            self.poses = (self.poses + [(t, (pos, yaw_of_quat(quat)))])[-4:]
            if self.waiting is not None:         # its target pose did not come: go on
                self.tick(self.waiting)
            if self.ticks.due(t):
                if self.driver.crossing and self.targets and \
                        self.targets[-1][2] < t - 1e-6 <= self.targets[-1][2] + self.pose_timeout:
                    # the target's pose of this instant is on its way (its own connection):
                    # the tick waits for it, so that it is made on the same two poses
                    self.waiting = t
                else:
                    self.tick(t)

    def on_target(self, msg):
        try:
            t, pos, quat = conv.odometry_arrays(msg)
        except ValueError as e:
            return self.warn('target pose dropped: %s' % e)
        v = msg.twist.twist.linear            # Odometry's twist: the child (body) frame
        vel = quat_to_matrix(quat) @ np.array([v.x, v.y, v.z], dtype=float)
        if not np.all(np.isfinite(vel)) or np.linalg.norm(vel) > 50.0:
            return self.warn('target pose dropped: velocity %s' % vel)
        if not self.health.fresh(t, 'target pose'):
            return
        with self.lock:
            self.targets = (self.targets + [(pos, vel, t)])[-4:]
            if self.waiting is not None and t >= self.waiting - 1e-6:
                self.tick(self.waiting)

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

    def tick(self, now):
        """A command at ``now`` (s: the stamp of the pose that made the tick), on that pose
        and (crossing) the target's latest at or before it; announced (~tick)."""
        self.waiting = None
        try:
            self._command(now)
        finally:
            self.ticks.done(now)

    def _command(self, now):
        pose = next(p for t, p in reversed(self.poses) if t <= now + 1e-6)
        target = None
        before = [x for x in self.targets if x[2] <= now + 1e-6]
        if before and now - before[-1][2] <= self.pose_timeout:
            target = before[-1][:2]
        cmd = self.driver.step(now, *pose, target=target)
        self.publish_state()
        if cmd is not None:
            self.cmd_pub.publish(conv.twist_msg(*cmd))


def main():
    start('target_driver', DriverNode)
