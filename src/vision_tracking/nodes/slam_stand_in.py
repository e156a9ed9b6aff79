"""slam_stand_in: hector_mapping's 2D pose from the testbed's ground truth (with noise).

What ``localization:=external_2d external_pose:=stand_in`` runs in place of another SLAM:
nothing of it is needed on a robot, where the user's SLAM publishes the 2D pose.
Subscribes: ground_truth/state (nav_msgs/Odometry, world = map)
Publishes:  slam_out_pose (geometry_msgs/PoseStamped in ~map_frame: x, y, yaw; z = 0, roll =
            pitch = 0, as hector_mapping's), poseupdate (geometry_msgs/
            PoseWithCovarianceStamped: the same pose with the noise's covariance), at ~rate
Params: SCHEMA below. A ground truth that is not finite or not a unit quaternion is dropped.
"""
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Odometry

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.geometry import rpy_to_quat, yaw_of_quat
from vision_tracking.ros.diagnostics import Health, Warnings
from vision_tracking.ros.lifecycle import start
from vision_tracking.ros.params import HEALTH, node_params
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.sim import slam_stand_in
from vision_tracking.sim.slam_stand_in import SlamStandIn

SCHEMA = P.Schema('slam_stand_in', [
    P.text('map_frame', 'map', 'the frame of the 2D pose'),
] + slam_stand_in.SCHEMA.prefixed('') + HEALTH)


class SlamStandInNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.map_frame = p.map_frame
        self.slam = SlamStandIn(p.section(''))
        self.warn = Warnings('slam_stand_in')
        self.pose_pub = sync_publisher('slam_out_pose', PoseStamped)
        self.cov_pub = sync_publisher('poseupdate', PoseWithCovarianceStamped)
        self.health = Health('slam_stand_in', p, self.warn)
        self.sub = self.health.subscribe('ground_truth/state', Odometry, self.on_odom,
                                         queue_size=20, timeout=0.5)

    def on_odom(self, m):
        try:
            t, pos, quat = conv.odometry_arrays(m)
        except ValueError as e:
            return self.warn('ground truth dropped: %s' % e)
        out = self.slam.pose(t, pos[0], pos[1], yaw_of_quat(quat))
        if out is None:
            return
        x, y, yaw = out
        ps = conv.pose_stamped_msg(self.map_frame, m.header.stamp, (x, y, 0.0),
                                   rpy_to_quat(0.0, 0.0, yaw))
        self.pose_pub.publish(ps)
        pc = PoseWithCovarianceStamped()
        pc.header, pc.pose.pose, pc.pose.covariance = ps.header, ps.pose, self.slam.covariance()
        self.cov_pub.publish(pc)


def main():
    start('slam_stand_in', SlamStandInNode)
