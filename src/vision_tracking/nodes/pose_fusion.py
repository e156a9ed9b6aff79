"""pose_fusion: another SLAM's 2D pose + barometer, sonar and IMU = the tracker's full pose.

For ``localization:=external_2d``: hector_mapping (or any 2D SLAM) gives x, y, yaw; this
node adds the altitude (the scan matcher's barometer + sonar filter) and roll and pitch
(the IMU at the 2D pose's stamp), as hector_quadrotor's pose estimation does. Runs in the
tracker's namespace; the logic is vision_tracking.estimation.pose_fusion.
Subscribes: slam_out_pose (geometry_msgs/PoseStamped in ~map_frame: x, y and yaw used; its
            z, roll and pitch are ignored); remap it to your SLAM's topic
            poseupdate (geometry_msgs/PoseWithCovarianceStamped, optional): its x, y, yaw
            covariance
            raw_imu (sensor_msgs/Imu: roll and pitch), pressure_height
            (geometry_msgs/PointStamped), sonar_height (sensor_msgs/Range)
Publishes:  tf ~map_frame -> ~base_frame at each 2D pose's stamp
            pose (geometry_msgs/PoseStamped, ~map_frame), pose_with_covariance
            (geometry_msgs/PoseWithCovarianceStamped): the full pose
            localization_ok (std_msgs/Bool, latched): with each pose, and false every
            ~check_period while no 2D pose came for ~pose_timeout (a stale or absent 2D
            pose is localization lost; the follower holds)
            /diagnostics: the inputs' rate and age, dropped messages, the state
A 2D pose waits for the IMU to reach its stamp (at most ~sync_depth 2D poses); one
without an IMU attitude near its stamp is not published (localization_ok false); bad input
is logged (throttled), counted and dropped. Params: SCHEMA below.
"""
import math
import threading

import rospy
from geometry_msgs.msg import PointStamped, PoseStamped, PoseWithCovarianceStamped
from sensor_msgs.msg import Imu, Range
from std_msgs.msg import Bool
from tf2_msgs.msg import TFMessage

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.estimation import pose_fusion
from vision_tracking.estimation.pose_fusion import PoseFusion
from vision_tracking.geometry import rpy_to_quat
from vision_tracking.health import ERROR, OK, WARN
from vision_tracking.ros.diagnostics import IMU_QUEUE, Health, Warnings
from vision_tracking.ros.lifecycle import quiet_at_shutdown, start
from vision_tracking.ros.params import HEALTH, STAMPS, node_params
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.ros.transforms import base_frame

SCHEMA = P.Schema('pose_fusion', [
    P.text('map_frame', 'map', 'the frame of the 2D pose and of the full pose (REP-105)'),
    P.text('base_frame', '', "the tracker's base frame ('': <ns>/base_link)"),
    P.pos('check_period', 0.1, 'how often the 2D pose stream is checked for staleness', 's'),
] + pose_fusion.SCHEMA.prefixed('') + HEALTH + STAMPS)


class PoseFusionNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.warn = Warnings('pose_fusion')
        self.fusion = PoseFusion(p.section(''), warn=self.warn)
        self.map_frame = p.map_frame.strip('/')
        self.base_frame = base_frame(p.base_frame)
        self.lock = threading.Lock()
        self.ok = None                   # the last localization_ok published
        self.reason = 'no 2D pose yet'
        self.tf_pub = sync_publisher('/tf', TFMessage)
        self.pose_pub = sync_publisher('pose', PoseStamped)
        self.cov_pub = sync_publisher('pose_with_covariance', PoseWithCovarianceStamped)
        self.ok_pub = sync_publisher('localization_ok', Bool, latch=True)
        self.health = h = Health('pose_fusion', p, self.warn, self.state)
        self.subs = [
            h.subscribe('raw_imu', Imu, self.on_imu, queue_size=IMU_QUEUE, timeout=0.5),
            h.subscribe('pressure_height', PointStamped, self.on_baro, queue_size=20,
                        timeout=1.0),
            h.subscribe('sonar_height', Range, self.on_sonar, queue_size=20, required=False),
            h.subscribe('poseupdate', PoseWithCovarianceStamped, self.on_cov, queue_size=5,
                        required=False),
            h.subscribe('slam_out_pose', PoseStamped, self.on_pose2d, queue_size=5,
                        timeout=p.pose_timeout),
        ]
        self.timer = rospy.Timer(rospy.Duration(p.check_period), quiet_at_shutdown(self.check))
        rospy.on_shutdown(self.at_shutdown)

    def at_shutdown(self):
        """Going down (``rosnode kill``): localization_ok false (the follower brakes now),
        and the altitude, once anchored, in ~initial_z, where a respawned node starts (a
        launch sets it at each launch)."""
        try:
            self.ok_pub.publish(Bool(False))
        except Exception:  # the topic already closed
            pass
        with self.lock:
            x = self.fusion.alt.x
        if x is not None and math.isfinite(x[0]):
            try:
                rospy.set_param('~initial_z', round(float(x[0]), 4))
            except Exception as e:  # the master gone first
                rospy.logwarn('pose_fusion: altitude not kept at shutdown: %s' % e)

    # each input checked before its stamp (scan_matcher's inputs: a malformed copy that
    # came first would take the real message's stamp)
    def on_imu(self, m):
        try:
            quat, var = conv.imu_orientation(m)
        except ValueError as e:
            return self.warn('IMU sample dropped: %s' % e)
        if self.health.fresh(m.header.stamp.to_sec(), 'IMU sample'):
            with self.lock:
                self.publish(self.fusion.imu(m.header.stamp.to_sec(), quat, var) or [])

    def on_baro(self, m):
        try:
            t, xyz = conv.point_arrays(m)
        except ValueError as e:
            return self.warn('pressure_height dropped: %s' % e)
        if self.health.fresh(t, 'pressure_height'):
            with self.lock:
                self.fusion.baro(t, xyz[2])

    def on_sonar(self, m):
        try:
            conv.range_check(m)
        except ValueError as e:
            return self.warn('sonar_height dropped: %s' % e)
        if self.health.fresh(m.header.stamp.to_sec(), 'sonar_height'):
            with self.lock:
                self.fusion.sonar(m.header.stamp.to_sec(), m.range, m.min_range, m.max_range)

    def on_cov(self, m):
        if self.frame_ok(m.header.frame_id, 'poseupdate') and \
                self.health.fresh(m.header.stamp.to_sec(), 'poseupdate'):
            with self.lock:
                self.fusion.covariance(m.header.stamp.to_sec(), list(m.pose.covariance))

    def frame_ok(self, frame, what):
        if frame and frame.strip('/') != self.map_frame:
            self.warn('%s in %s dropped (want %s)' % (what, frame, self.map_frame))
            return False
        return True

    def on_pose2d(self, m):
        if not self.frame_ok(m.header.frame_id, '2D pose'):
            return
        try:
            t, pos, quat = conv.pose_stamped_arrays(m)
        except ValueError as e:
            return self.warn('2D pose dropped: %s' % e)
        if not self.health.fresh(t, '2D pose'):
            return
        with self.lock:                  # published in order, under the lock
            self.publish(self.fusion.pose2d(t, pos, quat, m.header.stamp))

    def publish(self, fused):
        for f in fused:
            self.publish_one(f)

    def publish_one(self, f):
        if not f.ok:
            return self.set_ok(False, f.reason)
        q = rpy_to_quat(*f.rpy)
        self.tf_pub.publish(TFMessage([conv.transform_msg(self.map_frame, self.base_frame,
                                                          f.stamp, f.xyz, q)]))
        ps = conv.pose_stamped_msg(self.map_frame, f.stamp, f.xyz, q)
        self.pose_pub.publish(ps)
        pc = PoseWithCovarianceStamped()
        pc.header, pc.pose.pose, pc.pose.covariance = ps.header, ps.pose, f.cov
        self.cov_pub.publish(pc)
        self.set_ok(True, '')

    def set_ok(self, ok, reason):
        if ok != self.ok:
            if ok:
                rospy.loginfo('pose_fusion: localization ok')
            else:
                rospy.logwarn('pose_fusion: localization lost: %s' % reason)
        self.ok, self.reason = ok, reason
        self.ok_pub.publish(Bool(ok))

    def check(self, event):
        with self.lock:
            ok, reason = self.fusion.status(rospy.get_time())
        if not ok:
            self.set_ok(False, reason)

    def state(self):
        if self.ok is None:
            return WARN, self.reason, []
        level, text = (OK, 'ok') if self.ok else (ERROR, self.reason)
        return level, text, [
            ('2D poses', self.fusion.count), ('altitude [m]', '%.3f' % self.fusion.alt.z),
            ('frame', self.base_frame)]


def main():
    start('pose_fusion', PoseFusionNode)
