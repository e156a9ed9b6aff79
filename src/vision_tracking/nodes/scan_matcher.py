"""scan_matcher: the tracker's pose from its 2D lidar, barometer, sonar and IMU.

Runs in the tracker's namespace.
Subscribes: scan (sensor_msgs/LaserScan), raw_imu (sensor_msgs/Imu: roll and pitch),
            pressure_height (geometry_msgs/PointStamped), sonar_height (sensor_msgs/Range),
            tf: ~base_frame -> the scan's frame (static; taken from tf, not assumed)
            A scan is matched once the IMU has reached its stamp (roll and pitch are
            interpolated at the stamp), or when two more scans have come.
Publishes:  tf ~map_frame -> ~base_frame (x, y, yaw from the scan matcher, z from the
            altitude filter, roll and pitch from the IMU), at the scan's stamp
            slam_out_pose (geometry_msgs/PoseStamped)
            poseupdate (geometry_msgs/PoseWithCovarianceStamped; a real covariance)
            trajectory (nav_msgs/Path), every ~trajectory_every scans
            localization_ok (std_msgs/Bool), every scan
            diagnostics (diagnostic_msgs/DiagnosticArray, 1 Hz; remap to /diagnostics)
Params: ~initial_pose ([x, y, z, yaw]), ~map_frame (map), ~base_frame (<ns>/base_link),
  ~baro_noise (0.1 m), ~sonar_noise (0.01 m), ~altitude_q (0.001 m^2/s),
  ~trajectory_every (10), ~max_trajectory (20000), and the matcher's params (see
  vision_tracking.localization.scan_matcher.DEFAULTS and config/localization.yaml).
Bad scans (NaN ranges, a range count that does not match the angles) give a throttled
warning; time going backwards (a bag looping) gives a warning and a reset. Never a crash.
"""
import collections
import math
import threading

import numpy as np
import rospy
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PointStamped, PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Path
from sensor_msgs.msg import Imu, LaserScan, Range
from std_msgs.msg import Bool

from vision_tracking import conversions as conv
from vision_tracking.config import non_negative, positive, vector
from vision_tracking.geometry import (Transform, matrix_to_rpy, quat_to_matrix,
                                      rpy_to_quat)
from vision_tracking.localization.altitude import AltitudeFilter
from vision_tracking.localization.attitude import AttitudeHistory
from vision_tracking.localization.scan_matcher import (DEFAULTS as MATCHER_DEFAULTS,
                                                       MatcherParams, ScanMatcher,
                                                       level_points)
from vision_tracking.nodes.common import private_params, quiet_at_shutdown, start

NODE_DEFAULTS = {'initial_pose': [-2.3744, -0.6065, 2.68734, 1.5708], 'map_frame': 'map',
                 'base_frame': '', 'baro_noise': 0.1, 'sonar_noise': 0.01,
                 'altitude_q': 0.001, 'trajectory_every': 10, 'max_trajectory': 20000}


class ScanMatcherNode(object):

    def __init__(self):
        known = dict(MATCHER_DEFAULTS, **NODE_DEFAULTS)
        given = private_params(known, 'scan_matcher')
        p = dict(NODE_DEFAULTS)
        p.update({k: v for k, v in given.items() if k in NODE_DEFAULTS})
        mp = MatcherParams({k: v for k, v in given.items() if k in MATCHER_DEFAULTS})
        x, y, z, yaw = vector('~initial_pose', p['initial_pose'], 4)
        self.matcher = ScanMatcher(mp, (x, y, yaw))
        self.alt = AltitudeFilter(z, positive('~baro_noise', p['baro_noise']),
                                  positive('~sonar_noise', p['sonar_noise']),
                                  q_z=positive('~altitude_q', p['altitude_q']))
        ns = rospy.get_namespace().strip('/')
        self.map_frame = str(p['map_frame'])
        self.base_frame = str(p['base_frame']) or ('%s/base_link' % ns if ns else 'base_link')
        self.traj_every = int(positive('~trajectory_every', p['trajectory_every']))
        self.max_traj = int(positive('~max_trajectory', p['max_trajectory']))
        self.lock = threading.Lock()
        self.rp = None                     # (roll, pitch, var), the latest IMU sample
        self.attitude = AttitudeHistory(1.0)   # and the last second of them
        self.pending = collections.deque()     # scans waiting for the IMU to catch up
        self.laser_T = {}
        self.last_stamp = None
        self.count = 0
        self.last = None
        self.ok = None
        self.path = Path()
        self.path.header.frame_id = self.map_frame
        self.tf = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.tf)
        self.br = tf2_ros.TransformBroadcaster()
        self.pose_pub = rospy.Publisher('slam_out_pose', PoseStamped, queue_size=10)
        self.cov_pub = rospy.Publisher('poseupdate', PoseWithCovarianceStamped, queue_size=10)
        self.path_pub = rospy.Publisher('trajectory', Path, queue_size=1, latch=True)
        self.ok_pub = rospy.Publisher('localization_ok', Bool, queue_size=10, latch=True)
        self.diag_pub = rospy.Publisher('diagnostics', DiagnosticArray, queue_size=5)
        self.subs = [
            rospy.Subscriber('raw_imu', Imu, quiet_at_shutdown(self.on_imu), queue_size=20),
            rospy.Subscriber('pressure_height', PointStamped, self.on_baro, queue_size=20),
            rospy.Subscriber('sonar_height', Range, self.on_sonar, queue_size=20),
            rospy.Subscriber('scan', LaserScan, quiet_at_shutdown(self.on_scan), queue_size=5),
        ]
        self.diag_timer = rospy.Timer(rospy.Duration(1.0), quiet_at_shutdown(self.diagnostics))

    # -- auxiliary sensors -------------------------------------------------------
    def on_imu(self, m):
        q = [m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w]
        n = math.sqrt(sum(v * v for v in q)) if all(math.isfinite(v) for v in q) else 0.0
        if abs(n - 1.0) > 0.1:
            rospy.logwarn_throttle(5.0, 'scan_matcher: IMU orientation is not a unit '
                                   'quaternion, dropped')
            return
        roll, pitch, _ = matrix_to_rpy(quat_to_matrix(q))
        var = m.orientation_covariance[0] if m.orientation_covariance[0] > 0 else 1e-4
        with self.lock:
            self.rp = (roll, pitch, var)
            self.attitude.add(m.header.stamp.to_sec(), roll, pitch, var)
            self._drain()

    def on_baro(self, m):
        with self.lock:
            self._check_time(m.header.stamp)
            if not self.alt.baro(m.header.stamp.to_sec(), m.point.z):
                rospy.logwarn_throttle(5.0, 'scan_matcher: non-finite pressure_height dropped')

    def on_sonar(self, m):
        with self.lock:
            tilt = math.cos(self.rp[0]) * math.cos(self.rp[1]) if self.rp else 1.0
            self.alt.sonar(m.header.stamp.to_sec(), m.range, tilt, m.min_range, m.max_range)

    def _check_time(self, stamp):
        if self.last_stamp is not None and stamp.to_sec() < self.last_stamp.to_sec() - 0.5:
            rospy.logwarn('scan_matcher: time went backwards (%.3f -> %.3f s): reset'
                          % (self.last_stamp.to_sec(), stamp.to_sec()))
            self.matcher.reset()
            self.alt.reset()
            self.path.poses = []
            self.last_stamp = None
            return True
        return False

    def laser_transform(self, frame):
        T = self.laser_T.get(frame)
        if T is None:
            try:
                t = self.tf.lookup_transform(self.base_frame, frame, rospy.Time(0),
                                             rospy.Duration(0.5))
            except tf2_ros.TransformException as e:
                rospy.logwarn_throttle(5.0, 'scan_matcher: no tf %s -> %s yet (%s)'
                                       % (self.base_frame, frame, e))
                return None
            tr, q = t.transform.translation, t.transform.rotation
            T = Transform.from_quat([tr.x, tr.y, tr.z], [q.x, q.y, q.z, q.w])
            self.laser_T[frame] = T
        return T

    # -- scans -----------------------------------------------------------------
    def on_scan(self, m):
        try:
            angles, ranges = conv.scan_to_arrays(m)
        except ValueError as e:
            rospy.logwarn_throttle(5.0, 'scan_matcher: scan dropped: %s' % e)
            return
        n_nan = int(np.isnan(ranges).sum())
        if n_nan:
            rospy.logwarn_throttle(5.0, 'scan_matcher: %d NaN ranges in a scan, ignored'
                                   % n_nan)
        T = self.laser_transform(m.header.frame_id)
        if T is None:
            return
        with self.lock:
            if self._check_time(m.header.stamp):
                self.pending.clear()
            self.last_stamp = m.header.stamp
            self.pending.append((m, angles, ranges, T))
            self._drain()

    def _drain(self):
        """Match the waiting scans whose stamp the IMU history has reached (so each is
        levelled with the attitude at its own stamp, interpolated); a scan waits at most
        until two more have arrived (50 ms at 40 Hz), or not at all while there is no IMU."""
        while self.pending:
            m, angles, ranges, T = self.pending[0]
            t = m.header.stamp.to_sec()
            behind = len(self.attitude) > 0 and not self.attitude.covers(t)
            if behind and len(self.pending) < 3:
                return
            self.pending.popleft()
            if behind:
                rospy.logwarn_throttle(5.0, 'scan_matcher: the IMU is behind the scans; '
                                       'levelling with its latest attitude')
            roll, pitch, rp_var = self.attitude.at(t) or (0.0, 0.0, 1e-2)
            pts = level_points(angles, ranges, m.range_min, m.range_max, T.R, T.t, roll, pitch)
            res = self.matcher.process(t, pts)
            self.last = res
            self.publish(m.header.stamp, res, roll, pitch, rp_var)

    def publish(self, stamp, res, roll, pitch, rp_var):
        x, y, yaw = res.pose
        z = self.alt.z
        q = rpy_to_quat(roll, pitch, yaw)
        self.br.sendTransform(conv.transform_msg(self.map_frame, self.base_frame, stamp,
                                                 [x, y, z], q))
        ps = PoseStamped()
        ps.header.stamp, ps.header.frame_id = stamp, self.map_frame
        ps.pose = conv.pose_msg([x, y, z], q)
        self.pose_pub.publish(ps)
        pc = PoseWithCovarianceStamped()
        pc.header = ps.header
        pc.pose.pose = ps.pose
        C = np.zeros((6, 6))
        c = res.cov
        C[np.ix_([0, 1, 5], [0, 1, 5])] = c
        C[2, 2] = self.alt.variance
        C[3, 3] = C[4, 4] = rp_var
        pc.pose.covariance = C.reshape(-1).tolist()
        self.cov_pub.publish(pc)
        if res.ok != self.ok:
            if res.ok:
                rospy.loginfo('scan_matcher: localization ok')
            self.ok = res.ok
        if not res.ok:
            rospy.logwarn_throttle(2.0, 'scan_matcher: localization lost: %s; holding the '
                                   'pose' % res.reason)
        elif res.jump > self.matcher.p.max_jump:
            rospy.logwarn('scan_matcher: relocalized: the pose jumped %.2f m' % res.jump)
        self.ok_pub.publish(Bool(bool(res.ok)))
        self.count += 1
        self.path.poses.append(ps)
        if len(self.path.poses) > self.max_traj:
            del self.path.poses[:len(self.path.poses) - self.max_traj]
        if self.count % self.traj_every == 0:
            self.path.header.stamp = stamp
            self.path_pub.publish(self.path)

    def diagnostics(self, event):
        res = self.last
        st = DiagnosticStatus()
        st.name = 'scan_matcher: localization'
        st.hardware_id = self.base_frame
        if res is None:
            st.level, st.message = DiagnosticStatus.WARN, 'no scan yet'
        elif res.ok:
            st.level, st.message = DiagnosticStatus.OK, 'ok'
        else:
            st.level, st.message = DiagnosticStatus.ERROR, res.reason
        if res is not None:
            st.values = [KeyValue('valid returns', str(res.n_valid)),
                         KeyValue('matched', str(res.n_matched)),
                         KeyValue('residual rms [m]', '%.4f' % res.rms),
                         KeyValue('degeneracy', '%.3f' % res.degeneracy),
                         KeyValue('map points', str(len(self.matcher.map))),
                         KeyValue('altitude [m]', '%.3f' % self.alt.z)]
        a = DiagnosticArray()
        a.header.stamp = rospy.Time.now()
        a.status = [st]
        self.diag_pub.publish(a)


def main():
    start('scan_matcher', ScanMatcherNode)
