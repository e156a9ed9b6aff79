"""target_localizer: detections to target positions in map and the desired trajectory.

Subscribes: target_detection (vision_tracking/TargetDetection)
            downward_cam/camera/camera_info (sensor_msgs/CameraInfo; pinhole mode)
            tf: map -> <camera frame of the detection> (pinhole mode)
Publishes:  target_position (geometry_msgs/PointStamped, frame ~map_frame), per detection
            desired_point (geometry_msgs/PointStamped, ~map_frame): the tracker's desired
            position for each detection
            desired_path (nav_msgs/Path, ~map_frame, latched): the desired trajectory so
            far, every ~path_every detections (a growing message: for display)
Params (config/paper.yaml, section target_localizer):
  ~transform (str, scale)    scale: the paper's Eq. (1) | pinhole: camera_info + tf
  ~tf_scale (32.0), ~tf_resolution (3780.0 px/m)    Eq. (1)'s constants
  ~initial_position ([-2.3744, -0.6065, 2.68734] m)  the tracker's initial position
  ~target_height (0.3 m)     height of the plane the target flies in
  ~desired_path (relative)   pinhole mode: relative (initial position + the target's
                             displacement, the paper's sense) | above (over the target)
  ~map_frame (map)
  ~tf_timeout (0.2 s)        how long to wait for tf at a detection's stamp before
                             dropping it (throttled warning)
  ~max_path_length (5000)    poses kept in desired_path
  ~path_every (10)           publish desired_path every n detections
"""
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseStamped
from nav_msgs.msg import Path
from sensor_msgs.msg import CameraInfo

from vision_tracking.config import ConfigError, one_of, positive, vector
from vision_tracking.geometry import Transform
from vision_tracking.msg import TargetDetection
from vision_tracking.nodes.common import node_params, start
from vision_tracking.perception.transform import PinholeTransform, ScaleTransform

DEFAULTS = {'transform': 'scale', 'tf_scale': 32.0, 'tf_resolution': 3780.0,
            'initial_position': [-2.3744, -0.6065, 2.68734], 'target_height': 0.3,
            'desired_path': 'relative', 'map_frame': 'map', 'tf_timeout': 0.2,
            'max_path_length': 5000, 'path_every': 10}


class LocalizerNode(object):

    def __init__(self):
        p = node_params(DEFAULTS, 'target_localizer')
        self.mode = one_of('~transform', p['transform'], ('scale', 'pinhole'))
        origin = vector('~initial_position', p['initial_position'], 3)
        self.scale = ScaleTransform(p['tf_scale'], p['tf_resolution'], origin,
                                    target_height=p['target_height'])
        self.pinhole = PinholeTransform(p['target_height'], origin, p['desired_path'])
        self.map_frame = str(p['map_frame'])
        self.tf_timeout = rospy.Duration(positive('~tf_timeout', p['tf_timeout']))
        self.max_len = int(positive('~max_path_length', p['max_path_length']))
        self.path_every = int(positive('~path_every', p['path_every']))
        self.count = 0
        self.K = None
        self.lock = threading.Lock()
        self.last_stamp = None
        self.path = Path()
        self.path.header.frame_id = self.map_frame
        self.tf = tf2_ros.Buffer(cache_time=rospy.Duration(30.0))
        self.listener = tf2_ros.TransformListener(self.tf)
        self.pos_pub = rospy.Publisher('target_position', PointStamped, queue_size=20)
        self.path_pub = rospy.Publisher('desired_path', Path, queue_size=2, latch=True)
        self.point_pub = rospy.Publisher('desired_point', PointStamped, queue_size=20)
        self.info_sub = rospy.Subscriber('downward_cam/camera/camera_info', CameraInfo,
                                         self.on_info, queue_size=1)
        self.det_sub = rospy.Subscriber('target_detection', TargetDetection, self.on_detection,
                                        queue_size=20)

    def on_info(self, msg):
        K = np.array(msg.K, dtype=float).reshape(3, 3) if len(msg.K) == 9 else None
        if K is None or not np.all(np.isfinite(K)) or K[0, 0] <= 0 or K[1, 1] <= 0:
            rospy.logwarn_throttle(5.0, 'target_localizer: camera_info with a bad K dropped')
            return
        self.K = K
        self.scale.center = (K[0, 2], K[1, 2])

    def reset(self):
        self.scale.reset()
        self.pinhole.reset()
        self.path.poses = []

    def anchor_scale(self, frame):
        """Eq. (1) places the target relative to the point under the image centre (the
        camera is not at the base): take that point from the latest tf, once it is there
        (the tracker is static while Eq. (1) is used); until then, the initial position."""
        try:
            t = self.tf.lookup_transform(self.map_frame, frame, rospy.Time(0))
            self.scale.center_xy = (t.transform.translation.x, t.transform.translation.y)
        except tf2_ros.TransformException:
            pass

    def camera_pose(self, frame, stamp):
        """map -> camera frame at ``stamp`` as a Transform, or None (after the bounded wait)."""
        try:
            if self.tf.can_transform(self.map_frame, frame, stamp):
                t = self.tf.lookup_transform(self.map_frame, frame, stamp)
            else:
                t = self.tf.lookup_transform(self.map_frame, frame, stamp, self.tf_timeout)
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException, tf2_ros.TransformException) as e:
            rospy.logwarn_throttle(5.0, 'target_localizer: no tf %s -> %s at %.3f, detection '
                                   'dropped (%s)' % (self.map_frame, frame, stamp.to_sec(), e))
            return None
        tr, q = t.transform.translation, t.transform.rotation
        return Transform.from_quat([tr.x, tr.y, tr.z], [q.x, q.y, q.z, q.w])

    def on_detection(self, det):
        if not det.found:
            return
        if not (np.isfinite(det.u) and np.isfinite(det.v)):
            rospy.logwarn_throttle(5.0, 'target_localizer: detection with a non-finite pixel')
            return
        with self.lock:
            stamp = det.header.stamp
            if self.last_stamp is not None and stamp < self.last_stamp:
                rospy.logwarn('target_localizer: time went backwards, trajectory reset')
                self.reset()
            self.last_stamp = stamp
            if self.mode == 'scale':
                if self.scale.center_xy is None:
                    self.anchor_scale(det.header.frame_id)
                target = self.scale.target(det.u, det.v)
                desired = self.scale.desired(det.u, det.v)
            else:
                if self.K is None:
                    rospy.logwarn_throttle(5.0, 'target_localizer: no camera_info yet, '
                                           'detection dropped')
                    return
                T = self.camera_pose(det.header.frame_id, stamp)
                if T is None:
                    return
                try:
                    target = self.pinhole.target(self.K, T.R, T.t, det.u, det.v)
                except ValueError as e:
                    rospy.logwarn_throttle(5.0, 'target_localizer: %s' % e)
                    return
                desired = self.pinhole.desired(target)
            self.publish(stamp, target, desired)

    def publish(self, stamp, target, desired):
        m = PointStamped()
        m.header.stamp, m.header.frame_id = stamp, self.map_frame
        m.point.x, m.point.y, m.point.z = [float(x) for x in target]
        self.pos_pub.publish(m)
        pose = PoseStamped()
        pose.header = m.header
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = \
            [float(x) for x in desired]
        pose.pose.orientation.w = 1.0
        self.path.poses.append(pose)
        if len(self.path.poses) > self.max_len:
            del self.path.poses[:len(self.path.poses) - self.max_len]
        d = PointStamped()
        d.header = m.header
        d.point.x, d.point.y, d.point.z = [float(x) for x in desired]
        self.point_pub.publish(d)
        self.count += 1
        if self.count % self.path_every == 0:
            self.path.header.stamp = stamp
            self.path_pub.publish(self.path)


def main():
    start('target_localizer', LocalizerNode)
