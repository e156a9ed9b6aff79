"""scan_matcher: the tracker's pose from its 2D lidar, barometer, sonar and IMU.

Runs in the tracker's namespace; the logic is vision_tracking.estimation.localizer.
Subscribes: scan (sensor_msgs/LaserScan), raw_imu (sensor_msgs/Imu: roll and pitch),
            pressure_height (geometry_msgs/PointStamped), sonar_height (sensor_msgs/Range),
            tf: ~base_frame -> the scan's frame (static, from /tf_static only; taken from
            tf, not assumed; /tf itself only with an ~odom_frame)
            A scan is matched once the IMU has reached its stamp (roll and pitch are
            interpolated at the stamp), or when ~sync_depth - 1 more scans have come.
Publishes:  tf ~map_frame -> ~base_frame (x, y, yaw from the scan matcher, z from the
            altitude filter, roll and pitch from the IMU), at the scan's stamp; with an
            ~odom_frame, tf ~map_frame -> ~odom_frame instead (REP-105, hector_mapping's
            pub_map_odom_transform): the pose times the inverse of ~odom_frame ->
            ~base_frame, which another node (an odometry) publishes
            slam_out_pose (geometry_msgs/PoseStamped)
            poseupdate (geometry_msgs/PoseWithCovarianceStamped; a real covariance)
            trajectory (nav_msgs/Path), every ~trajectory_every scans: the poses
            ~trajectory_min_distance apart, the last ~max_trajectory
            localization_ok (std_msgs/Bool), every scan
            map_points (sensor_msgs/PointCloud2 in ~map_frame, every ~map_period while
            someone subscribes): the matcher's map as it grows (x, y of its points, z
            the lidar's height), for rviz
            map (nav_msgs/OccupancyGrid, latched), map_metadata (nav_msgs/MapMetaData,
            latched), every ~grid_period when it changed, while someone subscribes: the keyframes' beams cast into
            an occupancy grid (hector_mapping's; map_server's map_saver and rviz's Map
            display take it)
            /diagnostics (diagnostic_updater, every ~diagnostic_period): the inputs' rate
            and age, dropped messages by kind, and the localization's state
Also subscribes: initialpose (geometry_msgs/PoseWithCovarianceStamped in ~map_frame, as
            rviz's 2D Pose Estimate sends): start again there; syscommand (std_msgs/String,
            hector_mapping's): "reset" starts again at ~initial_pose
Services:   reset_map (std_srvs/Trigger, hector_mapping's): the map and the grid
            forgotten, start again at ~initial_pose
Params: SCHEMA below (doc/nodes.md's table is made from it); values in
config/localization.yaml.
Bad input is dropped, logged (throttled) and counted: scans whose range count does not
match the angles or whose angles are not finite (NaN ranges are ignored), IMU orientations
that are not unit quaternions, barometer and sonar readings outside the altitude filter's
plausible range or gate, any message stamped in the past or future (~max_stamp_age,
~max_stamp_lead), an initialpose that is not finite or not unit. Time going backwards (a
bag looping) gives a warning and a reset. Never a crash.
"""
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import MapMetaData, OccupancyGrid, Path
from sensor_msgs import point_cloud2
from sensor_msgs.msg import Imu, LaserScan, PointCloud2, Range
from std_msgs.msg import Bool, String
from std_srvs.srv import Trigger, TriggerResponse
from tf2_msgs.msg import TFMessage

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.config import ConfigError
from vision_tracking.estimation import grid, localizer
from vision_tracking.estimation.localizer import Localizer
from vision_tracking.evaluation.trail import Trail
from vision_tracking.geometry import Transform, rpy_to_quat, yaw_of_quat
from vision_tracking.health import ERROR, OK, WARN
from vision_tracking.nodes.common import (HEALTH, STAMPS, Health, StaticTfListener,
                                          Warnings, node_params, quiet_at_shutdown, start,
                                          sync_publisher)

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


def pose_covariance(res_cov, z_var, rp_var):
    """The 6x6 covariance (x, y, z, roll, pitch, yaw) of an Estimate, row-major (36,)."""
    C = np.zeros((6, 6))
    C[np.ix_([0, 1, 5], [0, 1, 5])] = res_cov
    C[2, 2] = z_var
    C[3, 3] = C[4, 4] = rp_var
    return C.reshape(-1).tolist()


class ScanMatcherNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.warn = Warnings('scan_matcher')
        self.loc = Localizer(p.section(''), warn=self.warn, on_reset=self.on_reset)
        ns = rospy.get_namespace().strip('/')
        self.map_frame = p.map_frame
        self.base_frame = p.base_frame or ('%s/base_link' % ns if ns else 'base_link')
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
        x0, y0 = p.initial_pose[:2]
        self.grid = grid.OccupancyGrid(p.grid_resolution, p.grid_size, (x0, y0))
        self.grid_pending = []           # (lidar xy, points (N, 2)) of keyframes not cast yet
        self.grid_pub = rospy.Publisher('map', OccupancyGrid, queue_size=1, latch=True)
        self.meta_pub = rospy.Publisher('map_metadata', MapMetaData, queue_size=1, latch=True)
        self.grid_subscribers = 0        # map's subscribers when it was last published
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
        self.grid_pending = []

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
        if not len(pts) or z is None:
            return
        header = conv.header(self.map_frame, rospy.Time.now())
        xyz = np.column_stack([pts[:, 0], pts[:, 1], np.full(len(pts), z, np.float32)])
        self.map_pub.publish(point_cloud2.create_cloud_xyz32(header, xyz.tolist()))

    def publish_grid(self, event):
        with self.lock:
            pending, self.grid_pending = self.grid_pending, []
        for origin, pts in pending:
            self.grid.insert(origin, pts)
        # made only while someone subscribes (map_server, rviz): 640 000 cells take some
        # 20 ms to serialize, held from the scans; a new subscriber has it within a period
        subscribers = self.grid_pub.get_num_connections()
        if not subscribers or not self.grid.inserts or \
                (not pending and subscribers == self.grid_subscribers):
            self.grid_subscribers = subscribers
            return
        self.grid_subscribers = subscribers
        m = OccupancyGrid()
        m.header = conv.header(self.map_frame, rospy.Time.now())
        info = m.info
        info.map_load_time = m.header.stamp
        info.resolution = self.grid.resolution
        info.width = info.height = self.grid.n
        info.origin.position.x, info.origin.position.y = self.grid.origin
        info.origin.orientation.w = 1.0
        m.data = self.grid.values().tolist()   # int8[]: -1, 0, 100
        self.grid_pub.publish(m)
        self.meta_pub.publish(info)

    def publish(self, estimates):
        for e in estimates:
            self.publish_one(e)

    def publish_one(self, e):
        res, stamp = e.result, e.stamp
        q = rpy_to_quat(*e.rpy)
        mount = next(iter(self.laser_T.values()), None)
        if res.keyframe and self.grid_on and self.loc.matcher.last_insert is not None:
            pose, pts = self.loc.matcher.last_insert
            off = mount.t[:2] if mount is not None else np.zeros(2)
            c, s = np.cos(pose[2]), np.sin(pose[2])
            lidar = (pose[0] + c * off[0] - s * off[1], pose[1] + s * off[0] + c * off[1])
            self.grid_pending.append((lidar, pts))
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
        """map -> odom = (map -> base) (odom -> base)^-1, odom -> base at the scan's stamp
        (or the latest one, if the odometry has not reached it)."""
        try:
            at = stamp if self.tf.can_transform(self.odom_frame, self.base_frame, stamp) \
                else rospy.Time(0)
            t = self.tf.lookup_transform(self.odom_frame, self.base_frame, at)
            T_odom_base = Transform.from_quat(*conv.transform_arrays(t))
        except (tf2_ros.TransformException, ValueError) as e:
            return self.warn('no tf %s -> %s: map -> %s not published (%s)'
                             % (self.odom_frame, self.base_frame, self.odom_frame, e))
        T = T_map_base * T_odom_base.inverse()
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
