"""The scan matcher node's outputs: its pose (:class:`PoseOutputs`: tf, slam_out_pose,
poseupdate, localization_ok) and, for display (:class:`MapOutputs`), its map as points
(map_points), as an occupancy grid (map, map_metadata; hector_mapping's) and its trajectory
(a decimated nav_msgs/Path), made only while someone subscribes; what a respawned instance
starts from (:class:`KeptState`)."""
import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import MapMetaData, OccupancyGrid, Path
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Bool
from tf2_msgs.msg import TFMessage

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.estimation import grid
from vision_tracking.estimation.tracker_pose import PoseMemory, pose_covariance
from vision_tracking.estimation.scan_matcher import PointMap
from vision_tracking.evaluation.trail import Trail
from vision_tracking.geometry import Transform, rpy_to_quat
from vision_tracking.ros.lifecycle import quiet_at_shutdown
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.ros.transforms import map_to_odom


class KeptState(object):
    """What a respawned scan matcher starts from (estimation.tracker_pose.PoseMemory), on the
    parameter server: the last matched pose in ``~initial_pose`` (every 1/save_pose_rate s)
    and the map in ``~saved_map`` (when it changed, every save_map_period s at most), both
    again at shutdown (``rosnode kill``, the launch's end). ``restore(record)`` at start
    seeds ``matcher`` with a kept map; ``offer(e)`` per estimate, under ``lock``."""

    def __init__(self, p, matcher, lock, warn):
        self.memory = PoseMemory(p.save_pose_rate, p.save_map_period)
        self.matcher, self.lock, self.warn = matcher, lock, warn
        rospy.on_shutdown(self.at_shutdown)

    def restore(self, record):
        if not record:
            return
        try:
            pts, nrm = PointMap.from_record(record)
        except ValueError as e:
            return self.warn('~saved_map ignored: %s' % e)
        self.matcher.seed(pts, nrm)
        rospy.loginfo('scan_matcher: starting at (%s) in the kept map (%d points)'
                      % (', '.join('%.2f' % v for v in self.matcher.pose), len(pts)))

    def offer(self, e):
        t = e.stamp.to_sec()
        kept = self.memory.offer(t, e)
        if kept is not None:
            rospy.set_param('~initial_pose', kept)
        if self.memory.map_due(t, len(self.matcher.map)):
            rospy.set_param('~saved_map', self.matcher.map.record())

    def at_shutdown(self):
        with self.lock:
            pose = self.memory.latest
            record = self.matcher.map.record() if self.memory.map_period else None
        try:
            if pose is not None:
                rospy.set_param('~initial_pose', pose)
            if record:
                rospy.set_param('~saved_map', record)
        except Exception as e:  # the master gone first: nothing to keep it in
            rospy.logwarn('scan_matcher: pose and map not kept at shutdown: %s' % e)


class PoseOutputs(object):
    """Each estimate as tf ``map_frame`` -> ``base_frame`` (or, with an ``odom_frame``,
    map -> odom from the odometry's odom -> base in ``tf_buffer``: REP-105), slam_out_pose,
    poseupdate (a real covariance) and localization_ok, per scan in the caller's thread;
    the localization's state changes logged."""

    def __init__(self, map_frame, base_frame, odom_frame, tf_buffer, warn):
        self.map_frame, self.base_frame, self.odom_frame = map_frame, base_frame, odom_frame
        self.tf, self.warn, self.ok = tf_buffer, warn, None
        self.tf_pub = sync_publisher('/tf', TFMessage)
        self.pose_pub = sync_publisher('slam_out_pose', PoseStamped)
        self.cov_pub = sync_publisher('poseupdate', PoseWithCovarianceStamped)
        self.ok_pub = sync_publisher('localization_ok', Bool, latch=True)
        self.down = False                # shutting down: localization_ok stays false
        rospy.on_shutdown(self.at_shutdown)

    def at_shutdown(self):
        """Going down (``rosnode kill``, the launch's end): localization_ok false, so that
        the follower brakes now, not a ~pose_timeout after the last pose."""
        self.down = True
        try:
            self.ok_pub.publish(Bool(False))
        except Exception:  # the topic already closed: the pose's age will tell
            pass

    def publish(self, e, max_jump):
        """Estimate ``e`` (tracker_pose.Estimate); a jump beyond ``max_jump`` m is logged as a
        relocalization. Returns its PoseStamped."""
        res, stamp, q = e.result, e.stamp, rpy_to_quat(*e.rpy)
        if not self.odom_frame:
            self.tf_pub.publish(TFMessage([conv.transform_msg(self.map_frame, self.base_frame,
                                                              stamp, e.xyz, q)]))
        else:
            self.publish_map_to_odom(Transform.from_quat(e.xyz, q), stamp)
        ps = conv.pose_stamped_msg(self.map_frame, stamp, e.xyz, q)
        self.pose_pub.publish(ps)
        self.cov_pub.publish(conv.pose_covariance_msg(
            ps, pose_covariance(res.cov, e.z_var, e.rp_var)))
        if res.ok != self.ok:
            if res.ok:
                rospy.loginfo('scan_matcher: localization ok')
            self.ok = res.ok
        if not res.ok:
            rospy.logwarn_throttle(2.0, 'scan_matcher: localization lost: %s; holding the '
                                   'pose' % res.reason)
        elif res.jump > max_jump:
            rospy.logwarn('scan_matcher: relocalized: the pose jumped %.2f m' % res.jump)
        self.ok_pub.publish(Bool(bool(res.ok) and not self.down))
        return ps

    def publish_map_to_odom(self, T_map_base, stamp):
        try:
            T = map_to_odom(self.tf, self.odom_frame, self.base_frame, T_map_base, stamp)
        except (tf2_ros.TransformException, ValueError) as e:
            return self.warn('no tf %s -> %s: map -> %s not published (%s)'
                             % (self.odom_frame, self.base_frame, self.odom_frame, e))
        self.tf_pub.publish(TFMessage([conv.transform_msg(self.map_frame, self.odom_frame,
                                                          stamp, T.t, T.quat())]))

SCHEMA = P.Schema('map_outputs', [
    P.integer('trajectory_every', 10, lo=1, unit='-', doc='publish trajectory every n scans'),
    P.integer('max_trajectory', 5000, lo=1, unit='-', doc='poses kept in trajectory (the '
              'oldest go first: memory stays bounded on a long run)'),
    P.nonneg('trajectory_min_distance', 0.02, 'a pose joins trajectory this far (xy + |dz|) '
             'from the last kept one', 'm'),
    P.nonneg('map_period', 2.0, 'period of map_points while subscribed (0: never)', 's'),
] + grid.SCHEMA.prefixed(''))


class MapOutputs(object):
    """``p`` the node's checked params, ``matcher`` the scan matcher (its map and last
    keyframe), ``lock`` the node's lock (held by ``estimate``'s caller)."""

    def __init__(self, p, map_frame, matcher, lock):
        self.frame, self.matcher, self.lock, self.every = map_frame, matcher, lock, \
            p.trajectory_every
        self.trail = Trail(p.trajectory_min_distance, p.max_trajectory)
        self.path, self.count = conv.path_msg(map_frame, rospy.Time(0), []), 0
        self.path_pub = rospy.Publisher('trajectory', Path, queue_size=1, latch=True)
        self.map_pub = rospy.Publisher('map_points', PointCloud2, queue_size=1, latch=True)
        self.map_height = None           # m: the lidar's height at the latest pose
        self.grid = grid.GridMaker(p.grid_resolution, p.grid_size, p.initial_pose[:2])
        self.grid_pub = rospy.Publisher('map', OccupancyGrid, queue_size=1, latch=True)
        self.meta_pub = rospy.Publisher('map_metadata', MapMetaData, queue_size=1, latch=True)
        self.grid_on = p.grid_period > 0
        self.timers = [rospy.Timer(rospy.Duration(period), quiet_at_shutdown(callback))
                       for period, callback in ((p.map_period, self.publish_map),
                                                (p.grid_period, self.publish_grid))
                       if period > 0]

    def reset(self):
        self.trail.reset()
        self.grid.reset()

    def estimate(self, e, pose_msg, mount):
        """A new estimate ``e`` (tracker_pose.Estimate), its ``pose_msg`` (PoseStamped), the
        lidar ``mount`` (Transform in the base frame, or None)."""
        if e.result.keyframe and self.grid_on and self.matcher.last_insert is not None:
            self.grid.keyframe(*self.matcher.last_insert,
                               mount=mount.t[:2] if mount is not None else None)
        self.map_height = float(e.xyz[2]) + (float(mount.t[2]) if mount is not None else 0.0)
        self.count += 1
        self.trail.add(e.stamp.to_sec(), e.xyz, pose_msg)
        if self.count % self.every == 0:
            self.path.poses, self.path.header.stamp = self.trail.items, e.stamp
            self.path_pub.publish(self.path)

    def publish_map(self, event):
        if self.map_pub.get_num_connections() == 0:
            return
        with self.lock:
            pts = np.array(self.matcher.map.points, dtype=np.float32)
            z = self.map_height
        if len(pts) and z is not None:
            self.map_pub.publish(conv.cloud_xyz_msg(self.frame, rospy.Time.now(), pts, z))

    def publish_grid(self, event):
        # made only while someone subscribes (map_server, rviz): 640 000 cells take some
        # 20 ms to serialize, held from the scans; a new subscriber has it within a period
        with self.lock:
            pending = self.grid.take()
        if self.grid.update(self.grid_pub.get_num_connections(), pending):
            m = conv.occupancy_grid_msg(self.grid.grid, self.frame, rospy.Time.now())
            self.grid_pub.publish(m)
            self.meta_pub.publish(m.info)
