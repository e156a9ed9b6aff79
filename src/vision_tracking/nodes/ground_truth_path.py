"""ground_truth_path: a vehicle's ground truth as a nav_msgs/Path, for rviz.

Subscribes: ground_truth/state (nav_msgs/Odometry)
Publishes:  ground_truth/path (nav_msgs/Path, frame of the odometry), at ~rate
            /diagnostics: the input's rate and age, dropped poses
A pose that is not finite, not a unit quaternion, stamped in the past or future or not after
the last is dropped and counted.
Params: SCHEMA below (doc/nodes.md's table is made from it).
"""
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.evaluation.trail import Trail
from vision_tracking.ros.diagnostics import Health, Warnings
from vision_tracking.ros.lifecycle import quiet_at_shutdown, start
from vision_tracking.ros.params import HEALTH, STAMPS, node_params

SCHEMA = P.Schema('ground_truth_path', [
    P.pos('rate', 2.0, 'publishing rate', 'Hz'),
    P.pos('min_distance', 0.02, 'distance between kept poses (xy + |dz|)', 'm'),
    P.integer('max_poses', 5000, lo=1, unit='-', doc='poses kept (the oldest go first: memory '
              'stays bounded on a long run)'),
] + HEALTH + STAMPS)


class GroundTruthPath(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.trail = Trail(p.min_distance, p.max_poses)
        self.path = Path()
        self.pub = rospy.Publisher('ground_truth/path', Path, queue_size=1, latch=True)
        self.warn = Warnings('ground_truth_path')
        self.health = Health('ground_truth_path', p, self.warn)
        self.sub = self.health.subscribe('ground_truth/state', Odometry, self.on_odom,
                                         queue_size=50, timeout=0.5)
        self.timer = rospy.Timer(rospy.Duration(1.0 / p.rate), quiet_at_shutdown(self.tick))

    def on_odom(self, m):
        try:
            t, pos, _ = conv.odometry_arrays(m)
        except ValueError as e:
            return self.warn('pose dropped: %s' % e)
        if not self.health.fresh(t, 'pose'):     # (also: not after the last)
            return
        ps = PoseStamped()
        ps.header = m.header
        ps.pose = m.pose.pose
        if self.trail.add(t, pos, ps):
            self.path.header.frame_id = m.header.frame_id

    def tick(self, event):
        if self.trail.items:
            self.path.poses = list(self.trail.items)
            self.path.header.stamp = self.path.poses[-1].header.stamp
            self.pub.publish(self.path)


def main():
    start('ground_truth_path', GroundTruthPath)
