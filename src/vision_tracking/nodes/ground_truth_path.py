"""ground_truth_path: a vehicle's ground truth as a nav_msgs/Path, for rviz.

Subscribes: ground_truth/state (nav_msgs/Odometry)
Publishes:  ground_truth/path (nav_msgs/Path, frame of the odometry), at ~rate
Params: SCHEMA below (the README's table is made from it).
"""
import math

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path

from vision_tracking import params as P
from vision_tracking.nodes.common import node_params, quiet_at_shutdown, start

SCHEMA = P.Schema('ground_truth_path', [
    P.pos('rate', 2.0, 'publishing rate', 'Hz'),
    P.pos('min_distance', 0.02, 'distance between kept poses (xy + |dz|)', 'm'),
    P.integer('max_poses', 20000, lo=1, unit='-', doc='poses kept'),
])


class GroundTruthPath(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.min_d = p.min_distance
        self.max_poses = p.max_poses
        self.path = Path()
        self.last_stamp = None
        self.pub = rospy.Publisher('ground_truth/path', Path, queue_size=1, latch=True)
        self.sub = rospy.Subscriber('ground_truth/state', Odometry, self.on_odom, queue_size=50)
        self.timer = rospy.Timer(rospy.Duration(1.0 / p.rate),
                                 quiet_at_shutdown(self.tick))

    def on_odom(self, m):
        if self.last_stamp is not None and m.header.stamp < self.last_stamp:
            self.path.poses = []          # a bag looped
        self.last_stamp = m.header.stamp
        p = m.pose.pose.position
        if self.path.poses:
            q = self.path.poses[-1].pose.position
            if math.hypot(p.x - q.x, p.y - q.y) + abs(p.z - q.z) < self.min_d:
                return
        ps = PoseStamped()
        ps.header = m.header
        ps.pose = m.pose.pose
        self.path.header.frame_id = m.header.frame_id
        self.path.poses.append(ps)
        if len(self.path.poses) > self.max_poses:
            del self.path.poses[0]

    def tick(self, event):
        if self.path.poses:
            self.path.header.stamp = self.path.poses[-1].header.stamp
            self.pub.publish(self.path)


def main():
    start('ground_truth_path', GroundTruthPath)
