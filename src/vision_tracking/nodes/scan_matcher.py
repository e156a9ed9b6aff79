"""scan_matcher: the tracker's pose from its 2D lidar, barometer, sonar and IMU
(estimation.localizer.Localizer), in the tracker's namespace. The reference, with every
topic, frame and param, is doc/nodes.md ("Localization: scan_matcher").

In:   scan, raw_imu, pressure_height, sonar_height; tf ~base_frame -> the scan's frame
      (/tf_static; /tf only with an ~odom_frame); initialpose, syscommand ("reset")
Out:  tf ~map_frame -> ~base_frame (or -> ~odom_frame, REP-105), slam_out_pose,
      poseupdate (a real covariance), trajectory, localization_ok, map_points, map and
      map_metadata (while subscribed), /diagnostics; service reset_map
Bad input is dropped, logged (throttled) and counted, never a crash; time going
backwards (a bag looping) resets.
"""
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import MapMetaData, OccupancyGrid, Path
from sensor_msgs.msg import Imu, LaserScan, PointCloud2, Range
from std_msgs.msg import Bool, String
from std_srvs.srv import Trigger, TriggerResponse
from tf2_msgs.msg import TFMessage

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.estimation import grid, localizer
from vision_tracking.estimation.localizer import Localizer, pose_covariance
from vision_tracking.evaluation.trail import Trail
from vision_tracking.geometry import Transform, rpy_to_quat, yaw_of_quat
from vision_tracking.health import ERROR, OK, WARN
from vision_tracking.nodes.common import (HEALTH, STAMPS, Health, StaticTfListener, Warnings,
                                          base_frame, map_to_odom, node_params, quiet_at_shutdown,
                                          start, sync_publisher)

SCHEMA = P.Schema('scan_matcher', [
    P.text('map_frame', 'map', 'the frame of the poses (REP-105)'),
    P.text('base_frame', '', "the tracker's base frame ('': <ns>/base_link)"),
    P.text('odom_frame', '', "REP-105's odom frame: publish map -> odom from the pose and the "
           "odometry's odom -> base_frame ('': none, publish map -> base_frame)"),
    P.integer('trajectory_every', 10, lo=1, unit='-', doc='publish trajectory every n scans'),
    P.integer('max_trajectory', 5000, lo=1, unit='-', doc='poses kept in trajectory (the '
              'oldest go first: memory stays bounded on a long run)'),
    P.nonneg('trajectory_min_distance', 0.02, 'a pose joins trajectory this far (xy + |dz|) '
             'from the last kept one', 'm'),
    P.nonneg('map_period', 2.0, 'period of map_points while subscribed (0: never)', 's'),
    P.pos('scan_timeout', 0.5, 'no scan (or IMU) for this long is reported stale', 's'),
] + grid.SCHEMA.prefixed('') + localizer.SCHEMA.prefixed('') + HEALTH + STAMPS)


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
        self.traj_every = p.trajectory_every
        self.trail = Trail(p.trajectory_min_distance, p.max_trajectory)
        self.lock = threading.Lock()
        self.laser_T = {}
        self.count = 0
        self.ok = None
        self.path = Path()
        self.path.header.frame_id = self.map_frame
        self.tf = tf2_ros.Buffer()
        # the laser's mount is static; /tf (every moving frame) only for an odom frame
        self.listener = tf2_ros.TransformListener(self.tf) if self.odom_frame else \
            StaticTfListener(self.tf)
        # per scan (40 Hz): written in this thread (sync_publisher), no hand-over
        self.tf_pub = sync_publisher('/tf', TFMessage)
        self.pose_pub = sync_publisher('slam_out_pose', PoseStamped)
        self.cov_pub = sync_publisher('poseupdate', PoseWithCovarianceStamped)
        self.path_pub = rospy.Publisher('trajectory', Path, queue_size=1, latch=True)
        self.ok_pub = sync_publisher('localization_ok', Bool, latch=True)
        self.map_pub = rospy.Publisher('map_points', PointCloud2, queue_size=1, latch=True)
        self.map_height = None           # m: the lidar's height at the latest pose
        if p.map_period > 0:
            self.map_timer = rospy.Timer(rospy.Duration(p.map_period),
                                         quiet_at_shutdown(self.publish_map))
        self.grid = grid.GridMaker(p.grid_resolution, p.grid_size, p.initial_pose[:2])
        self.grid_pub = rospy.Publisher('map', OccupancyGrid, queue_size=1, latch=True)
        self.meta_pub = rospy.Publisher('map_metadata', MapMetaData, queue_size=1, latch=True)
        self.grid_on = p.grid_period > 0
        if p.grid_period > 0:
            self.grid_timer = rospy.Timer(rospy.Duration(p.grid_period),
                                          quiet_at_shutdown(self.publish_grid))
        self.reset_srv = rospy.Service('reset_map', Trigger, self.on_reset_map)
        self.health = h = Health('scan_matcher', p, self.warn, self.state)
        self.subs = [
            h.subscribe('raw_imu', Imu, self.on_imu, queue_size=20, timeout=p.scan_timeout),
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
        self.trail.items, self.trail.last = [], None
        self.grid.reset()

    def on_reset_map(self, req):
        with self.lock:
            self.loc.reset()
            self.on_reset()
        rospy.loginfo('scan_matcher: map reset (reset_map)')
        return TriggerResponse(True, 'map reset: starting again at ~initial_pose')

    # -- inputs ------------------------------------------------------------------
    def on_imu(self, m):
        q = m.orientation
        if not self.health.fresh(m.header.stamp.to_sec(), 'IMU sample'):
            return
        with self.lock:
            out = self.loc.imu(m.header.stamp.to_sec(), [q.x, q.y, q.z, q.w],
                               m.orientation_covariance[0])
            self.publish(out)

    def on_baro(self, m):
        if not self.health.fresh(m.header.stamp.to_sec(), 'pressure_height'):
            return
        with self.lock:
            self.loc.baro(m.header.stamp.to_sec(), m.point.z)

    def on_initialpose(self, m):
        if m.header.frame_id and m.header.frame_id.strip('/') != self.map_frame:
            return self.warn('initialpose in %s dropped (want %s)'
                             % (m.header.frame_id, self.map_frame))
        try:
            pos, quat = conv.pose_arrays(m.pose.pose)
        except ValueError as e:
            return self.warn('initialpose dropped: %s' % e)
        with self.lock:
            self.loc.set_pose(pos[0], pos[1], yaw_of_quat(quat))
            self.on_reset()
        rospy.loginfo('scan_matcher: started again at (%.2f, %.2f), yaw %.2f (initialpose)'
                      % (pos[0], pos[1], yaw_of_quat(quat)))

    def on_syscommand(self, m):
        if m.data == 'reset':
            with self.lock:
                self.loc.reset()
                self.on_reset()
            rospy.loginfo('scan_matcher: reset (syscommand)')

    def on_sonar(self, m):
        if not self.health.fresh(m.header.stamp.to_sec(), 'sonar_height'):
            return
        with self.lock:
            self.loc.sonar(m.header.stamp.to_sec(), m.range, m.min_range, m.max_range)

    def laser_transform(self, frame):
        T = self.laser_T.get(frame)
        if T is None:
            try:
                t = self.tf.lookup_transform(self.base_frame, frame, rospy.Time(0),
                                             rospy.Duration(0.5))
                T = Transform.from_quat(*conv.transform_arrays(t))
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
    def publish_map(self, event):
        if self.map_pub.get_num_connections() == 0:
            return
        with self.lock:
            pts = np.array(self.loc.matcher.map.points, dtype=np.float32)
            z = self.map_height
        if len(pts) and z is not None:
            self.map_pub.publish(conv.cloud_xyz_msg(self.map_frame, rospy.Time.now(), pts, z))

    def publish_grid(self, event):
        # made only while someone subscribes (map_server, rviz): 640 000 cells take some
        # 20 ms to serialize, held from the scans; a new subscriber has it within a period
        with self.lock:
            pending = self.grid.take()
        if self.grid.update(self.grid_pub.get_num_connections(), pending):
            m = conv.occupancy_grid_msg(self.grid.grid, self.map_frame, rospy.Time.now())
            self.grid_pub.publish(m)
            self.meta_pub.publish(m.info)

    def publish(self, estimates):
        for e in estimates:
            self.publish_one(e)

    def publish_one(self, e):
        res, stamp = e.result, e.stamp
        q = rpy_to_quat(*e.rpy)
        mount = next(iter(self.laser_T.values()), None)
        if res.keyframe and self.grid_on and self.loc.matcher.last_insert is not None:
            self.grid.keyframe(*self.loc.matcher.last_insert,
                               mount=mount.t[:2] if mount is not None else None)
        self.map_height = float(e.xyz[2]) + (float(mount.t[2]) if mount is not None else 0.0)
        if not self.odom_frame:
            self.tf_pub.publish(TFMessage([conv.transform_msg(self.map_frame, self.base_frame,
                                                              stamp, e.xyz, q)]))
        else:
            self.publish_map_to_odom(Transform.from_quat(e.xyz, q), stamp)
        ps = conv.pose_stamped_msg(self.map_frame, stamp, e.xyz, q)
        self.pose_pub.publish(ps)
        pc = PoseWithCovarianceStamped()
        pc.header = ps.header
        pc.pose.pose = ps.pose
        pc.pose.covariance = pose_covariance(res.cov, e.z_var, e.rp_var)
        self.cov_pub.publish(pc)
        if res.ok != self.ok:
            if res.ok:
                rospy.loginfo('scan_matcher: localization ok')
            self.ok = res.ok
        if not res.ok:
            rospy.logwarn_throttle(2.0, 'scan_matcher: localization lost: %s; holding the '
                                   'pose' % res.reason)
        elif res.jump > self.loc.matcher.p.max_jump:
            rospy.logwarn('scan_matcher: relocalized: the pose jumped %.2f m' % res.jump)
        self.ok_pub.publish(Bool(bool(res.ok)))
        self.count += 1
        self.trail.add(stamp.to_sec(), e.xyz, ps)
        if self.count % self.traj_every == 0:
            self.path.poses = self.trail.items
            self.path.header.stamp = stamp
            self.path_pub.publish(self.path)

    def publish_map_to_odom(self, T_map_base, stamp):
        try:
            T = map_to_odom(self.tf, self.odom_frame, self.base_frame, T_map_base, stamp)
        except (tf2_ros.TransformException, ValueError) as e:
            return self.warn('no tf %s -> %s: map -> %s not published (%s)'
                             % (self.odom_frame, self.base_frame, self.odom_frame, e))
        self.tf_pub.publish(TFMessage([conv.transform_msg(self.map_frame, self.odom_frame,
                                                          stamp, T.t, T.quat())]))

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
