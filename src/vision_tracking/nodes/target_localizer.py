"""target_localizer: detections to target positions in map and the desired trajectory
(perception.target_localizer), in the tracker's namespace; the reference is doc/nodes.md.
In:  target_detection, downward_cam/camera/camera_info, tf map -> the camera frame (scale
     mode: once), raw_imu (~predict_pose: when tf has not reached a detection's stamp)
Out: target_position, desired_point (per detection), desired_path (latched, every
     ~path_every), target_marker (rviz, while subscribed), /diagnostics
"""
import math
import threading
import time

import rospy
import tf2_ros
from nav_msgs.msg import Path
from geometry_msgs.msg import PointStamped
from sensor_msgs.msg import CameraInfo, Imu
from visualization_msgs.msg import Marker

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.estimation import prediction
from vision_tracking.estimation.prediction import MAX_RATE, PosePredictor
from vision_tracking.evaluation.trail import Trail
from vision_tracking.geometry import Transform
from vision_tracking.msg import TargetDetection
from vision_tracking.health import OK, WARN, Steady
from vision_tracking.ros.diagnostics import IMU_QUEUE, Health, Warnings
from vision_tracking.ros.lifecycle import start
from vision_tracking.ros.params import HEALTH, STAMPS, node_params
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.ros.transforms import base_frame, lookup
from vision_tracking.perception import target_localizer
from vision_tracking.perception.target_localizer import LocateError, TargetLocalizer

SCHEMA = P.Schema('target_localizer', target_localizer.SCHEMA.prefixed('') + [
    P.text('map_frame', 'map', 'the frame of the positions'),
    P.pos('tf_timeout', 0.2, "how long to wait for tf at a detection's stamp before dropping "
          'it', 's'),
    P.text('base_frame', '', "the tracker's base frame, the child of ~map_frame in tf "
           "('': <ns>/base_link)"),
    P.integer('max_path_length', 5000, lo=1, unit='-', doc='poses kept in desired_path'),
    P.integer('path_every', 10, lo=1, unit='-', doc='publish desired_path every n detections'),
    P.pos('detection_timeout', 0.5, 'no detection for this long is reported stale', 's'),
] + prediction.SCHEMA.prefixed('') + HEALTH + STAMPS)


class LocalizerNode(object):

    def __init__(self):
        self.p = p = node_params(SCHEMA)
        self.warn = Warnings('target_localizer')
        self.loc = TargetLocalizer(p.section(''), on_reset=self.on_reset)
        self.map_frame = p.map_frame
        self.base_frame = base_frame(p.base_frame)
        self.predictor = PosePredictor(p.max_prediction) \
            if p.predict_pose and p.transform == 'pinhole' else None
        self.imu_lock = threading.Lock()
        self.trail = Trail(0.0, p.max_path_length)     # the desired points, all of them
        self.count = self.dropped = self.predicted = 0   # positions, dropped, predicted poses
        self.last_target = None
        self.info = Steady(3)           # camera_info taken when three in a row agree
        self.lock = threading.Lock()
        self.path = conv.path_msg(self.map_frame, rospy.Time(0), [])
        self.tf = tf2_ros.Buffer(cache_time=rospy.Duration(30.0))
        self.listener = tf2_ros.TransformListener(self.tf)
        self.pos_pub = sync_publisher('target_position', PointStamped)
        self.path_pub = rospy.Publisher('desired_path', Path, queue_size=2, latch=True)
        self.point_pub = sync_publisher('desired_point', PointStamped)
        self.marker_pub = rospy.Publisher('target_marker', Marker, queue_size=20)
        self.health = Health('target_localizer', p, self.warn, self.state)
        h = self.health
        self.subs = [h.subscribe('downward_cam/camera/camera_info', CameraInfo, self.on_info,
                                 queue_size=1, timeout=1.0, required=p.transform == 'pinhole'),
                     h.subscribe('target_detection', TargetDetection, self.on_detection,
                                 queue_size=20, timeout=p.detection_timeout)] + \
            ([h.subscribe('raw_imu', Imu, self.on_imu, queue_size=IMU_QUEUE, timeout=0.5,
                          required=False)] if self.predictor is not None else [])

    def state(self):
        counts = [('positions', self.count), ('detections dropped', self.dropped),
                  ('camera poses predicted', self.predicted)]
        if self.last_target is None:
            return WARN, 'no target position yet', counts
        return OK, 'locating', counts + [
            ('last position [m]', '(%.3f, %.3f, %.3f)' % tuple(self.last_target[1])),
            ('last stamp [s]', '%.3f' % self.last_target[0])]

    def on_reset(self):
        rospy.logwarn('target_localizer: time went backwards, trajectory reset')
        self.trail.reset()
        if self.predictor is not None:
            self.predictor.clear()

    def on_imu(self, m):
        # checked before its stamp: a malformed copy that came first would take the real
        # sample's stamp, and the real one be dropped as "not after the last"
        w = m.angular_velocity
        try:
            quat, _ = conv.imu_orientation(m)
            if not all(math.isfinite(v) and abs(v) <= MAX_RATE for v in (w.x, w.y, w.z)):
                raise ValueError('angular velocity not finite or beyond %.0f rad/s' % MAX_RATE)
        except ValueError as e:
            return self.warn('IMU sample dropped: %s' % e)
        if not self.health.fresh(m.header.stamp.to_sec(), 'IMU sample'):
            return
        with self.imu_lock:              # not self.lock: a detection waiting holds it
            if not self.predictor.imu(m.header.stamp.to_sec(), quat, (w.x, w.y, w.z)):
                self.warn('IMU sample dropped: its orientation is not a unit quaternion or its '
                          'angular velocity not finite or beyond %.0f rad/s' % MAX_RATE)

    def on_info(self, msg):
        try:
            target_localizer.check_camera_info(msg.K, msg.width, msg.height, msg.D,
                                        msg.distortion_model)
        except LocateError as e:
            return self.warn('camera_info dropped: %s' % e)
        info = self.info.offer((tuple(msg.K), msg.width, msg.height, tuple(msg.D)))
        if self.info.changed:
            with self.lock:
                try:
                    self.loc.intrinsics(*info)
                except LocateError as e:
                    self.warn('camera_info dropped: %s' % e)

    def camera_pose(self, frame, stamp):
        """map -> ``frame`` at ``stamp`` (a Transform) or None: tf's, else (~predict_pose)
        the predicted base pose times base -> ``frame``, else tf's after waiting at most
        ~tf_timeout, polled every 0.5 ms wall (tf2's own wait sleeps until the next /clock,
        20 ms: that was most of an image's latency to its target_position)."""
        t_sim, t_wall = rospy.get_time(), time.monotonic()
        while not self.tf.can_transform(self.map_frame, frame, stamp):
            predicted = self.predict(frame, stamp)
            if predicted is not None:
                self.predicted += 1
                return predicted
            if rospy.get_time() - t_sim > self.p.tf_timeout or \
                    time.monotonic() - t_wall > self.p.tf_timeout or rospy.is_shutdown():
                break
            rospy.rostime.wallsleep(0.0005)
        try:
            return lookup(self.tf, self.map_frame, frame, stamp)
        except (tf2_ros.TransformException, ValueError) as e:
            self.warn('no tf %s -> %s at %.3f, detection dropped (%s)'
                      % (self.map_frame, frame, stamp.to_sec(), e))
            return None

    def predict(self, frame, stamp):
        """map -> ``frame`` at ``stamp`` from the predicted base pose (None: cannot)."""
        if self.predictor is None:
            return None
        try:
            latest = self.tf.lookup_transform(self.map_frame, self.base_frame, rospy.Time(0))
            t1 = latest.header.stamp
            t0 = t1 - rospy.Duration(0.01)   # tf interpolates: the last segment's velocity
            before = self.tf.lookup_transform(self.map_frame, self.base_frame, t0)
            mount = lookup(self.tf, self.base_frame, frame, rospy.Time(0))
            pose1 = Transform.from_quat(*conv.transform_arrays(latest))
            pose0 = Transform.from_quat(*conv.transform_arrays(before))
            with self.imu_lock:
                base = self.predictor.predict(stamp.to_sec(), t1.to_sec(), pose1, t0.to_sec(),
                                              pose0)
        except (tf2_ros.TransformException, ValueError):
            return None
        return None if base is None else base * mount

    def latest_pose(self, frame):
        try:
            return lookup(self.tf, self.map_frame, frame, rospy.Time(0))
        except (tf2_ros.TransformException, ValueError):
            return None

    def on_detection(self, det):
        if not det.found or not self.health.fresh(det.header.stamp.to_sec(), 'detection'):
            self.dropped += det.found
            return
        with self.lock:
            stamp, frame = det.header.stamp, det.header.frame_id
            camera = None
            if self.loc.needs_camera:
                camera = self.camera_pose(frame, stamp) if self.loc.p.transform == 'pinhole' \
                    else self.latest_pose(frame)
                if camera is None and self.loc.p.transform == 'pinhole':
                    self.dropped += 1            # (said by camera_pose, throttled)
                    return
            try:
                target, desired = self.loc.locate(stamp.to_sec(), det.u, det.v, camera,
                                                  (det.width, det.height), det.spread)
            except LocateError as e:
                self.dropped += 1
                return self.warn('detection dropped: %s' % e)
            self.last_target = (stamp.to_sec(), target)
            self.publish(stamp, target, desired)

    def publish(self, stamp, target, desired):
        self.pos_pub.publish(conv.point_stamped_msg(self.map_frame, stamp, target))
        if self.marker_pub.get_num_connections():
            self.marker_pub.publish(conv.marker_msg(
                self.map_frame, stamp, Marker.SPHERE, target, (0.3, 0.3, 0.3),
                (1.0, 0.5, 0.0, 0.9), ns='target_estimate', lifetime=1.0))
        self.point_pub.publish(conv.point_stamped_msg(self.map_frame, stamp, desired))
        self.trail.add(stamp.to_sec(), desired,
                       conv.pose_stamped_msg(self.map_frame, stamp, desired))
        self.count += 1
        if self.count % self.p.path_every == 0:
            self.path.poses, self.path.header.stamp = self.trail.items, stamp
            self.path_pub.publish(self.path)


def main():
    start('target_localizer', LocalizerNode)
