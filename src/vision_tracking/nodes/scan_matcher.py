"""scan_matcher: the tracker's pose from its 2D lidar, barometer, sonar and IMU
(estimation.tracker_pose.Localizer), in the tracker's namespace. The reference, with every
topic, frame and param, is doc/nodes.md ("Localization: scan_matcher").

In:   scan, raw_imu, pressure_height, sonar_height; tf ~base_frame -> the scan's frame
      (/tf_static; /tf only with an ~odom_frame); initialpose, syscommand ("reset")
Out:  tf ~map_frame -> ~base_frame (or -> ~odom_frame, REP-105), slam_out_pose,
      poseupdate (a real covariance), trajectory, localization_ok, map_points, map and
      map_metadata (while subscribed), /diagnostics; service reset_map; params
      ~initial_pose and ~saved_map (what a respawned instance starts from)
Bad input is dropped, logged (throttled) and counted, never a crash; time going
backwards (a bag looping) resets.
"""
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseWithCovarianceStamped
from sensor_msgs.msg import Imu, LaserScan, Range
from std_msgs.msg import String
from std_srvs.srv import Trigger, TriggerResponse

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.estimation import tracker_pose
from vision_tracking.estimation.tracker_pose import Localizer
from vision_tracking.geometry import yaw_of_quat
from vision_tracking.health import ERROR, OK, WARN
from vision_tracking.ros import scan_outputs
from vision_tracking.ros.diagnostics import IMU_QUEUE, Health, Warnings
from vision_tracking.ros.lifecycle import start
from vision_tracking.ros.params import HEALTH, STAMPS, node_params
from vision_tracking.ros.transforms import StaticTfListener, base_frame, lookup

SCHEMA = P.Schema('scan_matcher', [
    P.text('map_frame', 'map', 'the frame of the poses (REP-105)'),
    P.text('base_frame', '', "the tracker's base frame ('': <ns>/base_link)"),
    P.text('odom_frame', '', "REP-105's odom frame: publish map -> odom from the pose and the "
           "odometry's odom -> base_frame ('': none, publish map -> base_frame)"),
    P.pos('scan_timeout', 0.5, 'no scan (or IMU) for this long is reported stale', 's'),
    P.nonneg('save_pose_rate', 1.0, "the last matched pose is written to ~initial_pose on the "
             'parameter server this often (sim time; 0: never) and at shutdown, so that a '
             "respawned node starts where the tracker is (amcl's save_pose_rate)", 'Hz'),
    P.nonneg('save_map_period', 5.0, 'the map is written to ~saved_map when it changed, at '
             'most this often (sim time; 0: never) and at shutdown: a respawned node matches '
             'its first scans against it (with save_pose_rate > 0)', 's'),
    P.items('saved_map', [], 'the map a respawned node starts in ([x, y, nx, ny] per point, '
            'written by the node; a launch sets it empty: a new run starts a new map)'),
] + scan_outputs.SCHEMA.prefixed('') + tracker_pose.SCHEMA.prefixed('') + HEALTH + STAMPS)


class ScanMatcherNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.warn = Warnings('scan_matcher')
        self.loc = Localizer(p.section(''), warn=self.warn, on_reset=self.on_reset)
        self.map_frame = p.map_frame
        self.base_frame = base_frame(p.base_frame)
        self.odom_frame = p.odom_frame.strip('/')
        if self.odom_frame in (self.map_frame, self.base_frame):
            raise ConfigError('~odom_frame must differ from ~map_frame and ~base_frame, got %r'
                              % p.odom_frame)
        self.lock = threading.Lock()
        self.laser_T = {}
        self.tf = tf2_ros.Buffer()
        # the laser's mount is static; /tf (every moving frame) only for an odom frame
        self.listener = tf2_ros.TransformListener(self.tf) if self.odom_frame else \
            StaticTfListener(self.tf)
        # per scan (40 Hz): written in this thread (sync_publisher), no hand-over
        self.pose_out = scan_outputs.PoseOutputs(self.map_frame, self.base_frame,
                                                 self.odom_frame, self.tf, self.warn)
        self.out = scan_outputs.MapOutputs(p, self.map_frame, self.loc.matcher, self.lock)
        self.kept = scan_outputs.KeptState(p, self.loc.matcher, self.lock, self.warn)
        self.kept.restore(p.saved_map)
        self.reset_srv = rospy.Service('reset_map', Trigger, self.on_reset_map)
        self.health = h = Health('scan_matcher', p, self.warn, self.state)
        self.subs = [
            h.subscribe('raw_imu', Imu, self.on_imu, queue_size=IMU_QUEUE, timeout=p.scan_timeout),
            h.subscribe('pressure_height', PointStamped, self.on_baro, queue_size=20,
                        timeout=1.0),
            h.subscribe('sonar_height', Range, self.on_sonar, queue_size=20, required=False),
            h.subscribe('scan', LaserScan, self.on_scan, queue_size=5, timeout=p.scan_timeout),
            h.subscribe('initialpose', PoseWithCovarianceStamped, self.on_initialpose,
                        queue_size=2, required=False),
            h.subscribe('syscommand', String, self.on_syscommand, queue_size=2,
                        required=False),
        ]

    def on_reset(self):
        self.out.reset()

    def restart(self, why, pose=None):
        """Start again (forget the map) at ``pose`` (x, y, yaw), or at ~initial_pose."""
        with self.lock:
            if pose is None:
                self.loc.reset()
            else:
                self.loc.set_pose(*pose)
            self.on_reset()
        rospy.loginfo('scan_matcher: %s' % why)

    def on_reset_map(self, req):
        self.restart('map reset (reset_map)')
        return TriggerResponse(True, 'map reset: starting again at ~initial_pose')

    # -- inputs ------------------------------------------------------------------
    # Each input is checked before its stamp is: a malformed copy of a message, with its
    # stamp, that comes first would otherwise take the stamp and the real one be dropped
    # as "not after the last" (tools that replay or fuzz topics do send such copies)
    def on_imu(self, m):
        try:
            quat, var = conv.imu_orientation(m)
        except ValueError as e:
            return self.warn('IMU sample dropped: %s' % e)
        if not self.health.fresh(m.header.stamp.to_sec(), 'IMU sample'):
            return
        with self.lock:
            self.publish(self.loc.imu(m.header.stamp.to_sec(), quat, var))

    def on_baro(self, m):
        try:
            t, xyz = conv.point_arrays(m)
        except ValueError as e:
            return self.warn('pressure_height dropped: %s' % e)
        if not self.health.fresh(t, 'pressure_height'):
            return
        with self.lock:
            self.loc.baro(t, xyz[2])

    def on_initialpose(self, m):
        if m.header.frame_id and m.header.frame_id.strip('/') != self.map_frame:
            return self.warn('initialpose in %s dropped (want %s)'
                             % (m.header.frame_id, self.map_frame))
        try:
            pos, quat = conv.pose_arrays(m.pose.pose)
        except ValueError as e:
            return self.warn('initialpose dropped: %s' % e)
        yaw = yaw_of_quat(quat)
        self.restart('started again at (%.2f, %.2f), yaw %.2f (initialpose)'
                     % (pos[0], pos[1], yaw), (pos[0], pos[1], yaw))

    def on_syscommand(self, m):
        if m.data == 'reset':
            self.restart('reset (syscommand)')

    def on_sonar(self, m):
        try:
            conv.range_check(m)
        except ValueError as e:
            return self.warn('sonar_height dropped: %s' % e)
        if not self.health.fresh(m.header.stamp.to_sec(), 'sonar_height'):
            return
        with self.lock:
            self.loc.sonar(m.header.stamp.to_sec(), m.range, m.min_range, m.max_range)

    def laser_transform(self, frame):
        T = self.laser_T.get(frame)
        if T is None:
            try:
                if not self.tf.can_transform(self.base_frame, frame, rospy.Time(0),
                                             rospy.Duration(0.5)):
                    raise tf2_ros.LookupException('not in tf')
                T = lookup(self.tf, self.base_frame, frame, rospy.Time(0))
            except (tf2_ros.TransformException, ValueError) as e:
                self.warn('no tf %s -> %s yet (%s)' % (self.base_frame, frame, e))
                return None
            self.laser_T[frame] = T
        return T

    def on_scan(self, m):
        try:
            angles, ranges = conv.scan_to_arrays(m)
        except ValueError as e:
            return self.warn('scan dropped: %s' % e)
        if not self.health.fresh(m.header.stamp.to_sec(), 'scan'):
            return
        n_nan = int(np.isnan(ranges).sum())
        if n_nan:
            self.warn('%d NaN ranges in a scan, ignored' % n_nan)
        T = self.laser_transform(m.header.frame_id)
        if T is None:
            return
        with self.lock:
            self.publish(self.loc.scan(m.header.stamp.to_sec(), angles, ranges, m.range_min,
                                       m.range_max, T, m.header.stamp))

    # -- outputs -----------------------------------------------------------------
    def publish(self, estimates):
        for e in estimates:
            self.publish_one(e)

    def publish_one(self, e):
        ps = self.pose_out.publish(e, self.loc.matcher.p.max_jump)
        self.out.estimate(e, ps, next(iter(self.laser_T.values()), None))
        self.kept.offer(e)

    def state(self):
        res = self.loc.last
        if res is None:
            return WARN, 'no scan yet', []
        level, text = (OK, 'ok') if res.ok else (ERROR, res.reason)
        return level, text, [
            ('valid returns', res.n_valid), ('matched', res.n_matched),
            ('residual rms [m]', '%.4f' % res.rms), ('degeneracy', '%.3f' % res.degeneracy),
            ('map points', len(self.loc.matcher.map)), ('altitude [m]', '%.3f' % self.loc.alt.z),
            ('frame', self.base_frame)]


def main():
    start('scan_matcher', ScanMatcherNode)
