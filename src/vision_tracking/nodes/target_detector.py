"""target_detector: the paper's Algorithm 1 on each camera image.

Subscribes: downward_cam/camera/image (sensor_msgs/Image: rgb8, bgr8 or mono8), or with
            ~image_transport compressed its .../image/compressed (sensor_msgs/
            CompressedImage, jpeg or png: image_transport's, as a real drone's bag has)
            downward_cam/camera/camera_info (sensor_msgs/CameraInfo): the image size (an
            image of another size than the camera's is dropped) and fx, fy
            tf ~map_frame -> the image's frame (selection expected): the camera's height
            above the floor, for the target's expected size, whoever publishes the pose
            (the scan matcher, pose_fusion, mocap); without it no target can be expected:
            a throttled warning and the diagnostics say so; its pose at each image's
            stamp (~track_motion: the last detection carried into the new image; an
            image that comes before its instant's pose, tf's latest at most VIEW_SLACK
            older, waits for it)
Publishes:  target_detection (vision_tracking/TargetDetection), the image's stamp, frame
            and size
            ~debug_image (sensor_msgs/Image rgb8): the image with a red cross on the
            target (the paper's Fig. 4), rendered only while someone subscribes
            /diagnostics: the inputs' rate and age, dropped images, detections
dynamic_reconfigure: the threshold and the windows (level, min_area, area_min, area_max,
            max_jump, target_area, size_tolerance, max_aspect, max_fill, target_width),
            checked by the schema (rqt_reconfigure, or `rosrun vision_tracking reconfigure`)
Params: SCHEMA below (doc/nodes.md's table is made from it);
values in config/paper.yaml and config/live.yaml, section target_detector.
A malformed image (other encoding, size not matching the data or the camera_info, empty, a
stamp that cannot be now) is logged (throttled), counted and dropped; no target gives
found = false.
"""
import math
import threading

import numpy as np
import rospy
import tf2_ros
from sensor_msgs.msg import CameraInfo, CompressedImage, Image

from vision_tracking import conversions as conv
from vision_tracking import params as P
from vision_tracking.geometry import quat_to_matrix
from vision_tracking.msg import TargetDetection
from vision_tracking.health import OK, WARN, Steady
from vision_tracking.ros.diagnostics import Health, Warnings
from vision_tracking.ros.lifecycle import start
from vision_tracking.ros.params import HEALTH, STAMPS, node_params
from vision_tracking.ros.publishers import sync_publisher
from vision_tracking.ros.transforms import TfPoses, base_frame
from vision_tracking.perception import detector
from vision_tracking.perception import target_localizer
from vision_tracking.perception.detector import (TargetDetector, View, ViewWait, draw_cross,
                                                 expected_area, to_gray, to_rgb)

#: s a camera pose may be off an image's stamp and still be its view (~track_motion): the
#: testbed lidar's period, within which a pose of tf is the latest at each image; an image
#: whose latest pose is that near before it waits for the pose at its stamp (ViewWait)
VIEW_SLACK = 0.03
#: s: until the lens is known, an image waits for its camera_info while the latest one
#: came within this of it (the camera_info stream is alive, its message on its way)
LENS_SLACK = 0.5

SCHEMA = P.Schema('target_detector', detector.SCHEMA.prefixed('') + [
    P.integer('image_queue_size', 1, lo=1, unit='-', doc='images waiting for the detector '
              '(1: a late image is dropped for the newest; more for a bag replay that must '
              'not drop frames)'),
    P.pos('image_timeout', 0.5, 'no image for this long is reported stale', 's'),
    P.choice('image_transport', 'raw', ('raw', 'compressed'), "raw: sensor_msgs/Image on "
             "downward_cam/camera/image | compressed: CompressedImage on its /compressed"),
    target_localizer.TARGET_HEIGHT,
    P.text('map_frame', 'map', "selection expected: the frame whose z = 0 is the floor, the "
           "tracker's pose's parent in tf"),
    P.text('base_frame', '', "selection expected: the tracker's base frame ('': "
           '<ns>/base_link)'),
    P.pos('pose_timeout', 0.5, 'selection expected: a camera pose in tf older than this '
          '(sim time) is not used (no target expected)', 's'),
] + HEALTH + STAMPS)


class DetectorNode(object):

    def __init__(self):
        p = node_params(SCHEMA)
        self.warn = Warnings('target_detector')
        self.detector = TargetDetector(p)
        self.dropped = 0
        self.frozen = 0                  # images of a frozen camera (~frozen_images)
        self.seen = None                 # found in the last image (None: no image yet)
        self.size = None                 # (width, height) px of camera_info
        self.camera_size = Steady(3)     # taken when three camera_infos in a row agree
        self.info_t = None               # s: the latest camera_info's stamp
        self.lens_wait = None            # an image waiting for its camera_info (at start)
        self.focal = None                # (fx, fy) px of camera_info
        self.K = None                    # its intrinsics (3, 3)
        self.pose_timeout = p.pose_timeout
        self.target_height = p.target_height
        self.target_area = p.target_area
        self.counts = [0, 0]             # images, detections
        self.pub = sync_publisher('target_detection', TargetDetection)
        self.debug = rospy.Publisher('~debug_image', Image, queue_size=1)
        self.health = Health('target_detector', p, self.warn, self.state)
        self.info_sub = self.health.subscribe('downward_cam/camera/camera_info', CameraInfo,
                                              self.on_info, queue_size=1, required=False)
        self.poses = None
        # ~track_motion: an image waits for the pose at its stamp (in the tf thread)
        self.wait = ViewWait(VIEW_SLACK) if p.track_motion and p.selection == 'expected' \
            else None
        self.lock = threading.Lock()
        if p.selection == 'expected':
            self.poses = TfPoses(p.map_frame, base_frame(p.base_frame),
                                 self.on_pose if self.wait else None, self.health,
                                 p.pose_timeout)
        raw = p.image_transport == 'raw'
        self.sub = self.health.subscribe(
            'downward_cam/camera/image' + ('' if raw else '/compressed'),
            Image if raw else CompressedImage, self.on_image, queue_size=p.image_queue_size,
            timeout=p.image_timeout, buff_size=2 ** 24)
        from vision_tracking.ros.reconfigure import Reconfigure
        self.reconfigure = Reconfigure(SCHEMA, TargetDetector.TUNABLE,
                                       {n: p[n] for n in TargetDetector.TUNABLE},
                                       self.on_reconfigure)

    def on_reconfigure(self, changes):
        self.detector.tune(changes)          # a ConfigError refuses the whole change
        self.target_area = self.detector.p.target_area

    def state(self):
        level = OK if self.seen else WARN
        what = 'camera frozen' if self.detector.frozen else {
            None: 'no image yet', True: 'target in view', False: 'no target in view'}[self.seen]
        return level, what, [
            ('images', self.counts[0]), ('detections', self.counts[1]),
            ('images dropped', self.dropped), ('frozen images', self.frozen)]

    def on_info(self, msg):
        fx, fy, cx, cy = float(msg.K[0]), float(msg.K[4]), float(msg.K[2]), float(msg.K[5])
        good = msg.width > 0 and msg.height > 0 and 0 < fx < 1e6 and 0 < fy < 1e6
        held = None
        if good and math.isfinite(cx) and math.isfinite(cy):
            with self.lock:
                cam = self.camera_size.offer((msg.width, msg.height, fx, fy, cx, cy))
                if cam is not None:
                    self.size, self.focal = cam[:2], cam[2:4]
                    self.K = np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
                self.info_t = msg.header.stamp.to_sec()
                if self.lens_wait is not None and \
                        self.lens_wait[0].header.stamp.to_sec() <= self.info_t + 1e-9:
                    held, self.lens_wait = self.lens_wait, None
        else:
            self.warn('camera_info with an empty image size or a bad K dropped')
        if held is not None:                     # the image that waited for this info
            self.take(*held)

    def camera_pose(self, frame, stamp):
        """((stamp s, pos, quat) of map -> the camera ``frame``, at): at the image's
        ``stamp`` (rospy.Time) in tf, or its latest when tf has not reached it; ``at``: the
        pose stands for the image's (at its stamp, or within :data:`VIEW_SLACK` of it);
        (None, False): none."""
        if self.poses is None:
            return None, False
        try:
            if self.poses.buffer.can_transform(self.poses.map_frame, frame, stamp):
                tr = self.poses.buffer.lookup_transform(self.poses.map_frame, frame, stamp)
                pos, quat = conv.transform_arrays(tr)
                return (stamp.to_sec(), pos, quat), True
        except (tf2_ros.TransformException, ValueError):
            pass
        pose = self.poses.latest(frame)
        # the latest pose stands for the image's when it is within one scan period of it
        # (tf has not reached the image's stamp: the scan at that instant is still being
        # matched); not a delayed image's (its camera has moved on since)
        return pose, pose is not None and abs(pose[0] - stamp.to_sec()) <= VIEW_SLACK

    def view(self, pose, at):
        """The detector's View (~track_motion) of an image taken from ``pose`` (stamp, pos,
        quat of its optical frame in map), or None: not known at the image's stamp (``at``
        False: a pose of another time would carry the last detection by the wrong motion)."""
        if pose is None or not at or self.K is None:
            return None
        return View(self.K, quat_to_matrix(pose[2]), np.asarray(pose[1], dtype=float),
                    self.target_height)

    def expected(self, frame, pose):
        """The target's expected area (px) in an image of the camera ``frame`` seen from
        ``pose`` (see :meth:`camera_pose`), or None (no camera_info or no recent camera pose
        in tf yet: said, throttled)."""
        if self.poses is None:
            return None
        if self.focal is None:
            self.warn('no camera_info yet: no target size to expect')
            return None
        age = None if pose is None else rospy.get_time() - pose[0]
        if pose is None or age > self.pose_timeout:
            self.warn('no camera pose: tf %s -> %s %s; no target size to expect, nothing '
                      'detected (is a localization running?)' % (
                          self.poses.map_frame, frame,
                          'not known' if pose is None else '%.2f s old' % age))
            return None
        height = float(pose[1][2])
        if not -100.0 < height < 100.0:
            self.warn('camera height %.1f m cannot be true: no target size to expect' % height)
            return None
        return expected_area(self.target_area, self.focal[0], self.focal[1],
                             height - self.target_height)

    def on_image(self, msg):
        try:
            img, enc = conv.msg_to_image(msg) if isinstance(msg, Image) else \
                conv.compressed_to_image(msg)
            size = (img.shape[1], img.shape[0])
            if self.size is not None and size != self.size:
                raise conv.ImageError('%dx%d, camera_info says %dx%d' % (size + self.size))
        except conv.ImageError as e:
            self.dropped += 1
            self.warn('image dropped (%s)' % e)
            return
        if not self.health.fresh(msg.header.stamp.to_sec(), 'image'):
            self.dropped += 1
            return
        # until the lens is known, an image whose camera_info (of its stamp) is on its way
        # waits for it (its own connection: the third in a row that gives the lens raced
        # the third image, and the run's first detection came one image early or late)
        t = msg.header.stamp.to_sec()
        with self.lock:
            before, self.lens_wait = self.lens_wait, None
            if self.K is None and self.info_t is not None and t - LENS_SLACK <= self.info_t < t:
                self.lens_wait, msg = (msg, img, enc, size), None
        if before is not None:
            self.take(*before)
        if msg is not None:
            self.take(msg, img, enc, size)

    def take(self, msg, img, enc, size):
        """An image checked by :meth:`on_image`: detected now, or once the camera's pose
        at its stamp has come (~track_motion)."""
        if self.wait is None:
            self.detect(msg, img, enc, size)
            return
        frame, stamp = msg.header.frame_id, msg.header.stamp
        # under the lock: a pose that comes between the look at tf and the hold would find
        # nothing held, and the image would wait for the next one (in lockstep the clock
        # waits for this image's detection: it would stall until ~answer_timeout)
        with self.lock:
            latest = self.poses.latest(frame)
            try:
                reached = self.poses.buffer.can_transform(self.poses.map_frame, frame, stamp)
            except tf2_ros.TransformException:
                reached = False
            for item in self.wait.offer(stamp.to_sec(), (msg, img, enc, size), reached,
                                        None if latest is None else latest[0]):
                self.detect(*item)

    def on_pose(self, t, pos, quat):
        """A new pose of the tracker at ``t`` s (tf): the image waiting for it, detected."""
        with self.lock:
            for item in self.wait.pose(t):
                self.detect(*item)

    def detect(self, msg, img, enc, size):
        """Detect in an image checked by :meth:`on_image` (``img`` its array of encoding
        ``enc`` and ``size`` (width, height) px) and publish the detection."""
        self.counts[0] += 1
        # the size expected from the latest pose; the camera's view at the image's stamp
        # only for ~track_motion (a tf lookup per image that nothing else needs)
        expected = self.expected(msg.header.frame_id,
                                 self.poses.latest(msg.header.frame_id) if self.poses else None)
        view = None
        if expected and self.detector.p.track_motion:
            view = self.view(*self.camera_pose(msg.header.frame_id, msg.header.stamp))
        det, back = self.detector.step(msg.header.stamp.to_sec(), to_gray(img, enc), expected,
                                       view)
        self.counts[1] += int(det.found)
        if back:
            rospy.logwarn('target_detector: time went backwards, detector reset')
        if self.detector.frozen:
            self.frozen += 1
            rospy.logwarn_throttle(2.0, 'target_detector: the camera is frozen (%d images in '
                                   'a row the same): no target until it moves'
                                   % (self.detector.repeats + 1))
        if det.found != self.seen:
            if det.found:
                rospy.loginfo('target_detector: target %s at (%.0f, %.0f) px, %d px area'
                              % ('found' if self.seen is None else 'back', det.u, det.v,
                                 det.area))
            elif self.seen:
                rospy.logwarn_throttle(2.0, 'target_detector: target lost (%d dark areas)'
                                       % det.num_areas)
            self.seen = det.found
        out = TargetDetection()
        out.header = msg.header
        out.found = det.found
        out.u, out.v, out.area, out.num_areas = det.u, det.v, det.area, det.num_areas
        out.spread = list(det.spread)
        out.width, out.height = size
        self.pub.publish(out)
        if self.debug.get_num_connections() > 0:
            rgb = to_rgb(img, enc)
            if det.found:
                draw_cross(rgb, det.u, det.v)
            self.debug.publish(conv.image_to_msg(rgb, 'rgb8', msg.header))


def main():
    start('target_detector', DetectorNode)
