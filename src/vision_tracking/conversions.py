"""Conversions between ROS messages and numpy arrays (no cv_bridge: Debian's is built
for numpy 1.x only and pulls in boost; these are a few lines each).

Uses the message classes only; no rospy, no master.
"""
import math

import numpy as np
from geometry_msgs.msg import (Point, PointStamped, Pose, PoseStamped, Quaternion,
                               TransformStamped, Twist, Vector3)
from nav_msgs.msg import OccupancyGrid, Path
from sensor_msgs.msg import CameraInfo, Image, Imu, LaserScan, Range
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker

ENCODING_CHANNELS = {'rgb8': 3, 'bgr8': 3, 'mono8': 1}


class ImageError(ValueError):
    """An Image message that cannot be turned into an array."""


def stamp_from_ns(ns):
    """(secs, nsecs) of a time in integer nanoseconds."""
    return int(ns // 1000000000), int(ns % 1000000000)


def header(frame_id, stamp):
    """std_msgs/Header with ``stamp`` a rospy.Time/genpy.Time (anything with secs/nsecs)."""
    h = Header()
    h.frame_id = frame_id
    h.stamp = stamp
    return h


def image_to_msg(img, encoding, hdr):
    """sensor_msgs/Image of ``img``: (H, W, 3) uint8 for rgb8/bgr8, (H, W) for mono8."""
    img = np.ascontiguousarray(img, dtype=np.uint8)
    ch = ENCODING_CHANNELS[encoding]
    if (ch == 1 and img.ndim != 2) or (ch == 3 and (img.ndim != 3 or img.shape[2] != 3)):
        raise ImageError('array of shape %s does not fit encoding %s' % (img.shape, encoding))
    m = Image()
    m.header = hdr
    m.height, m.width = img.shape[:2]
    m.encoding = encoding
    m.is_bigendian = 0
    m.step = m.width * ch
    m.data = img.tobytes()
    return m


def msg_to_image(msg):
    """(array, encoding) of a sensor_msgs/Image in rgb8, bgr8 or mono8.

    Raises ImageError for another encoding, an empty image, or a size that does not fit
    the data. The array is (H, W, 3) or (H, W) uint8 and shares nothing with ``msg``.
    """
    enc = msg.encoding
    if enc not in ENCODING_CHANNELS:
        raise ImageError('unsupported encoding %r (rgb8, bgr8, mono8 only)' % enc)
    ch = ENCODING_CHANNELS[enc]
    h, w, step = int(msg.height), int(msg.width), int(msg.step)
    if h <= 0 or w <= 0:
        raise ImageError('empty image (%d x %d)' % (w, h))
    if step < w * ch:
        raise ImageError('step %d is less than width %d x %d channels' % (step, w, ch))
    if len(msg.data) < step * h:
        raise ImageError('data has %d bytes, %d x %d needs %d'
                         % (len(msg.data), h, step, step * h))
    buf = np.frombuffer(msg.data, dtype=np.uint8, count=step * h).reshape(h, step)
    buf = buf[:, :w * ch]
    arr = buf.reshape(h, w, ch) if ch == 3 else buf.reshape(h, w)
    return arr.copy(), enc


def compressed_to_image(msg):
    """(grey array (H, W) uint8, 'mono8') of a sensor_msgs/CompressedImage (image_transport's
    ``compressed``: jpeg or png); ImageError when it does not decode."""
    import cv2
    fmt = (msg.format or '').lower()
    if fmt and not any(k in fmt for k in ('jpeg', 'jpg', 'png')):
        raise ImageError('unsupported compressed format %r (jpeg, png only)' % msg.format)
    buf = np.frombuffer(msg.data, dtype=np.uint8)
    img = cv2.imdecode(buf, cv2.IMREAD_GRAYSCALE) if len(buf) else None
    if img is None or not img.size:
        raise ImageError('compressed image does not decode (%d bytes)' % len(buf))
    return img, 'mono8'


def image_to_compressed(img, encoding, hdr, fmt='jpeg', quality=90):
    """sensor_msgs/CompressedImage of an rgb8 / bgr8 / mono8 array (a bag's or a test's)."""
    import cv2
    from sensor_msgs.msg import CompressedImage
    if encoding == 'rgb8':
        img = cv2.cvtColor(img, cv2.COLOR_RGB2BGR)
    ok, data = cv2.imencode('.jpg' if fmt == 'jpeg' else '.png', img,
                            [cv2.IMWRITE_JPEG_QUALITY, quality] if fmt == 'jpeg' else [])
    m = CompressedImage()
    m.header = hdr
    m.format = ('%s; %s compressed bgr8' % (encoding, fmt)) if img.ndim == 3 else \
        ('mono8; %s compressed mono8' % fmt)
    m.data = data.tobytes()
    return m


def camera_info_msg(model, hdr, D=None):
    """sensor_msgs/CameraInfo of a CameraModel, plumb_bob with D (k1, k2, p1, p2, k3;
    None: no distortion); P = K (the undistorted image's projection)."""
    m = CameraInfo()
    m.header = hdr
    m.width, m.height = model.width, model.height
    m.distortion_model = 'plumb_bob'
    m.D = [float(x) for x in D] if D is not None else [0.0] * 5
    m.K = [model.fx, 0.0, model.cx, 0.0, model.fy, model.cy, 0.0, 0.0, 1.0]
    m.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    m.P = [model.fx, 0.0, model.cx, 0.0, 0.0, model.fy, model.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return m


def scan_msg(model, ranges, rate, hdr):
    """sensor_msgs/LaserScan of a LidarModel reading ``ranges`` (beams,) m at ``rate`` Hz."""
    m = LaserScan()
    m.header = hdr
    m.angle_min, m.angle_max = model.angle_min, model.angle_max
    m.angle_increment = model.increment
    m.scan_time = 1.0 / rate
    m.time_increment = m.scan_time / model.beams * (model.angle_max - model.angle_min) \
        / (2 * math.pi)
    m.range_min, m.range_max = model.range_min, model.range_max
    m.ranges = np.asarray(ranges, dtype=np.float32).tolist()
    return m


#: how far (in increments) a LaserScan's angle_max may lie beyond its beams' span
SCAN_SPAN_SLACK = 1e-3


def scan_to_arrays(msg):
    """(angles (N,), ranges (N,)) float64 of a LaserScan: beam i at angle_min + i *
    angle_increment (the message's convention: counter-clockwise for a positive increment,
    about the laser frame's z), as many beams as ranges. Drivers differ in angle_max: the
    last beam's angle (hokuyo, this testbed), one increment past it (a 360 deg scanner:
    angle_max - angle_min = N increments), or in between (a span that is not a whole
    number of increments); all are taken. ValueError when the ranges do not fill the span
    (more than one increment short or over), the angles are not finite, or the range
    limits are not 0 <= range_min < range_max, both finite."""
    n = len(msg.ranges)
    if n < 2:
        raise ValueError('scan has %d ranges' % n)
    if not (math.isfinite(msg.angle_min) and math.isfinite(msg.angle_increment)
            and msg.angle_increment != 0.0):
        raise ValueError('scan angles are not finite')
    span = (msg.angle_max - msg.angle_min) / msg.angle_increment
    if not math.isfinite(span) or abs(span) > 1e7:      # (angle_max inf, a denormal step)
        raise ValueError('scan angles give no beam count (angle_max %r, increment %r)'
                         % (msg.angle_max, msg.angle_increment))
    if not n - 1 - SCAN_SPAN_SLACK <= span <= n + SCAN_SPAN_SLACK:
        raise ValueError('scan has %d ranges but its angles give %d' % (n, int(round(span)) + 1))
    if not (math.isfinite(msg.range_min) and math.isfinite(msg.range_max)
            and 0.0 <= msg.range_min < msg.range_max):
        # every return would be dropped (or none, with a range_min of -inf): not a scan
        raise ValueError('scan range limits [%r, %r] are not a range' % (msg.range_min,
                                                                        msg.range_max))
    angles = msg.angle_min + msg.angle_increment * np.arange(n)
    return angles, np.asarray(msg.ranges, dtype=float)


def imu_orientation(msg):
    """(quaternion [x, y, z, w], its variance rad^2) of a sensor_msgs/Imu; ValueError
    when the orientation is not finite or not a unit quaternion (the variance is as given:
    the estimators take a non-finite or non-positive one as unknown)."""
    q = msg.orientation
    return _unit('IMU orientation', _finite('IMU orientation', (q.x, q.y, q.z, q.w))), \
        float(msg.orientation_covariance[0])


def range_check(msg):
    """ValueError when a sensor_msgs/Range cannot be a reading: limits that are not
    0 <= min_range < max_range, both finite, or a range that is NaN (+-inf is REP-117's
    "no return" and "too close")."""
    if not (math.isfinite(msg.min_range) and math.isfinite(msg.max_range)
            and 0.0 <= msg.min_range < msg.max_range):
        raise ValueError('range limits [%r, %r] are not a range' % (msg.min_range,
                                                                   msg.max_range))
    if math.isnan(msg.range):
        raise ValueError('range is NaN')


def range_msg(model, value, hdr):
    """sensor_msgs/Range (ULTRASOUND) of a SonarModel reading ``value`` m."""
    m = Range()
    m.header = hdr
    m.radiation_type = Range.ULTRASOUND
    m.field_of_view = model.fov
    m.min_range, m.max_range = model.range_min, model.range_max
    m.range = value
    return m


def imu_msg(reading, model, hdr):
    """sensor_msgs/Imu of an ImuReading with diagonal covariances from the noise model."""
    m = Imu()
    m.header = hdr
    m.orientation = Quaternion(*[float(x) for x in reading.quat])
    m.angular_velocity = Vector3(*[float(x) for x in reading.gyro])
    m.linear_acceleration = Vector3(*[float(x) for x in reading.accel])
    on = max(model.orientation_noise, 1e-6) ** 2
    m.orientation_covariance = [on, 0, 0, 0, on, 0, 0, 0, on]
    g = model.gyro_noise ** 2
    a = model.accel_noise ** 2
    m.angular_velocity_covariance = [g[0], 0, 0, 0, g[1], 0, 0, 0, g[2]]
    m.linear_acceleration_covariance = [a[0], 0, 0, 0, a[1], 0, 0, 0, a[2]]
    return m


def pose_msg(pos, quat):
    """geometry_msgs/Pose from pos (3,) and quat (x, y, z, w)."""
    return Pose(Point(*[float(x) for x in pos]), Quaternion(*[float(x) for x in quat]))


def transform_msg(parent, child, stamp, t, quat):
    """geometry_msgs/TransformStamped parent -> child."""
    m = TransformStamped()
    m.header = header(parent, stamp)
    m.child_frame_id = child
    m.transform.translation = Vector3(*[float(x) for x in t])
    m.transform.rotation = Quaternion(*[float(x) for x in quat])
    return m


def _finite(name, values):
    vals = [float(v) for v in values]
    if not all(math.isfinite(v) for v in vals):
        raise ValueError('%s is not finite' % name)
    return vals


#: |x² + y² + z² + w² - 1| beyond this is not a rotation (tf2's own tolerance)
QUATERNION_TOLERANCE = 1e-2


def _unit(name, q):
    n2 = sum(v * v for v in q)
    if abs(n2 - 1.0) > QUATERNION_TOLERANCE:
        raise ValueError('%s quaternion is not unit (norm %.3g)' % (name, math.sqrt(n2)))
    return q


def pose_arrays(pose):
    """(position (3,), quaternion (4,) x, y, z, w) of a geometry_msgs/Pose; ValueError
    when a value is not finite or the quaternion is not unit."""
    p, q = pose.position, pose.orientation
    v = _finite('pose', (p.x, p.y, p.z, q.x, q.y, q.z, q.w))
    return np.array(v[:3]), np.array(_unit('pose', v[3:]))


def odometry_arrays(msg):
    """(stamp s, position (3,), quaternion (4,)) of a nav_msgs/Odometry (frame as given);
    ValueError when a value is not finite."""
    pos, quat = pose_arrays(msg.pose.pose)
    return msg.header.stamp.to_sec(), pos, quat


def pose_stamped_arrays(msg):
    """(stamp s, position (3,), quaternion (4,)) of a geometry_msgs/PoseStamped."""
    pos, quat = pose_arrays(msg.pose)
    return msg.header.stamp.to_sec(), pos, quat


def point_arrays(msg):
    """(stamp s, point (3,)) of a geometry_msgs/PointStamped; ValueError if not finite."""
    p = msg.point
    return msg.header.stamp.to_sec(), np.array(_finite('point', (p.x, p.y, p.z)))


def transform_arrays(msg):
    """(translation (3,), quaternion (4,)) of a geometry_msgs/TransformStamped."""
    t, q = msg.transform.translation, msg.transform.rotation
    v = _finite('transform', (t.x, t.y, t.z, q.x, q.y, q.z, q.w))
    return np.array(v[:3]), np.array(_unit('transform', v[3:]))


def point_stamped_msg(frame_id, stamp, xyz):
    """geometry_msgs/PointStamped at ``xyz`` (3,)."""
    m = PointStamped()
    m.header = header(frame_id, stamp)
    m.point.x, m.point.y, m.point.z = (float(v) for v in xyz)
    return m


def pose_stamped_msg(frame_id, stamp, xyz, quat=(0.0, 0.0, 0.0, 1.0)):
    """geometry_msgs/PoseStamped at ``xyz`` (3,) with ``quat`` (x, y, z, w)."""
    m = PoseStamped()
    m.header = header(frame_id, stamp)
    m.pose = pose_msg(xyz, quat)
    return m


def path_msg(frame_id, stamp, points, quat=(0.0, 0.0, 0.0, 1.0)):
    """nav_msgs/Path through ``points`` (N, 3)."""
    m = Path()
    m.header = header(frame_id, stamp)
    m.poses = [pose_stamped_msg(frame_id, stamp, p, quat) for p in points]
    return m


def twist_msg(vx, vy, vz, wz):
    """geometry_msgs/Twist with linear (vx, vy, vz) m/s and angular z ``wz`` rad/s."""
    m = Twist()
    m.linear.x, m.linear.y, m.linear.z, m.angular.z = (float(v) for v in (vx, vy, vz, wz))
    return m


def marker_msg(frame_id, stamp, kind, xyz, scale, rgba, ns='', marker_id=0, text='',
               lifetime=0.0):
    """visualization_msgs/Marker of type ``kind`` (Marker.SPHERE, Marker.TEXT_VIEW_FACING,
    ...) at ``xyz`` (3,) m in ``frame_id``; ``scale`` (3,) m (a text's height is scale[2]);
    ``rgba`` (4,) in [0, 1]; ``lifetime`` s (0: until replaced)."""
    m = Marker()
    m.header = header(frame_id, stamp)
    m.ns, m.id, m.type, m.action = ns, int(marker_id), int(kind), Marker.ADD
    m.pose.position.x, m.pose.position.y, m.pose.position.z = (float(v) for v in xyz)
    m.pose.orientation.w = 1.0
    m.scale.x, m.scale.y, m.scale.z = (float(v) for v in scale)
    m.color = ColorRGBA(*(float(v) for v in rgba))
    m.text = text
    import genpy
    m.lifetime = genpy.Duration.from_sec(float(lifetime))
    return m


def raw_header_secs_nsecs(buff):
    """(secs, nsecs) of the header stamp of a serialized message that begins with a
    std_msgs/Header (seq uint32, then stamp secs and nsecs uint32, little-endian), or None
    when ``buff`` is too short: a stamp without deserializing the message."""
    import struct
    if buff is None or len(buff) < 12:
        return None
    return struct.unpack_from('<II', buff, 4)


def raw_after_header(buff, fmt):
    """The first fields after the std_msgs/Header of a serialized Header-first message,
    unpacked with struct format ``fmt`` (little-endian, e.g. '<?' for a bool), or None when
    ``buff`` is too short: a TargetDetection's ``found`` without deserializing it."""
    import struct
    if buff is None or len(buff) < 16:
        return None
    at = 16 + struct.unpack_from('<I', buff, 12)[0]          # seq, stamp, frame_id's length
    if len(buff) < at + struct.calcsize(fmt):
        return None
    return struct.unpack_from(fmt, buff, at)


def raw_header_stamp(buff):
    """The header stamp (s) of a serialized Header-first message, or None
    (:func:`raw_header_secs_nsecs`)."""
    st = raw_header_secs_nsecs(buff)
    return None if st is None else st[0] + 1e-9 * st[1]
def occupancy_grid_msg(grid, frame_id, stamp):
    """nav_msgs/OccupancyGrid of an estimation.grid.OccupancyGrid (its info is the
    map_metadata), stamped ``stamp`` in ``frame_id``."""
    m = OccupancyGrid()
    m.header = header(frame_id, stamp)
    info = m.info
    info.map_load_time = stamp
    info.resolution = grid.resolution
    info.width = info.height = grid.n
    info.origin.position.x, info.origin.position.y = grid.origin
    info.origin.orientation.w = 1.0
    m.data = grid.values().tolist()   # int8[]: -1, 0, 100
    return m


def cloud_xyz_msg(frame_id, stamp, xy, z):
    """sensor_msgs/PointCloud2 (x, y, z float32) of points ``xy`` (N, 2) m at height ``z``."""
    from sensor_msgs import point_cloud2
    xy = np.asarray(xy, np.float32)
    xyz = np.column_stack([xy[:, 0], xy[:, 1], np.full(len(xy), z, np.float32)])
    return point_cloud2.create_cloud_xyz32(header(frame_id, stamp), xyz.tolist())


def twist_command(msg, absurd):
    """(vx, vy, vz, wz) of a geometry_msgs/Twist command; ValueError for one that is
    malformed, not finite or beyond ``absurd`` (m/s, rad/s) in a component, the unflown
    angular x and y included (a message carrying an absurd one is malformed as a whole)."""
    try:
        cmd = (float(msg.linear.x), float(msg.linear.y), float(msg.linear.z),
               float(msg.angular.z))
        unused = (float(msg.angular.x), float(msg.angular.y))
    except (TypeError, ValueError, AttributeError):
        raise ValueError('malformed')
    if not all(math.isfinite(v) and abs(v) <= absurd for v in unused):
        raise ValueError('an absurd angular x or y')
    return cmd


def path_arrays(msg):
    """The positions (N, 3) m of a nav_msgs/Path's poses; ValueError for one that is not
    finite."""
    return np.array([pose_arrays(q.pose)[0] for q in msg.poses], float).reshape(-1, 3)


def vector3_stamped_msg(frame_id, stamp, v):
    """geometry_msgs/Vector3Stamped of ``v`` (3,) in ``frame_id``."""
    from geometry_msgs.msg import Vector3Stamped
    m = Vector3Stamped()
    m.header = header(frame_id, stamp)
    m.vector = Vector3(*(float(x) for x in v))
    return m


def point_covariance_msg(frame_id, stamp, xyz, cov_xy):
    """geometry_msgs/PoseWithCovarianceStamped of a position ``xyz`` (3,) m with its xy
    covariance ``cov_xy`` (2, 2) m² (the rest zero, orientation identity), for rviz."""
    from geometry_msgs.msg import PoseWithCovarianceStamped
    m = PoseWithCovarianceStamped()
    m.header = header(frame_id, stamp)
    m.pose.pose = pose_msg(xyz, (0.0, 0.0, 0.0, 1.0))
    cov = [0.0] * 36
    cov[0], cov[1], cov[6], cov[7] = (float(v) for v in np.asarray(cov_xy).reshape(-1))
    m.pose.covariance = cov
    return m


def text_marker_msg(frame_id, text, ns, height=0.6, size=0.25):
    """visualization_msgs/Marker: ``text`` facing the viewer ``height`` m above the origin
    of ``frame_id`` (stamp 0: the latest tf), dark grey, ``size`` m high."""
    import genpy
    return marker_msg(frame_id, genpy.Time(0), Marker.TEXT_VIEW_FACING, (0.0, 0.0, height),
                      (0.0, 0.0, size), (0.1, 0.1, 0.1, 1.0), ns=ns, text=text)


def pose_covariance_msg(pose_stamped, covariance):
    """geometry_msgs/PoseWithCovarianceStamped of a PoseStamped and its 6x6 ``covariance``
    (36,) (x, y, z, roll, pitch, yaw; row-major)."""
    from geometry_msgs.msg import PoseWithCovarianceStamped
    m = PoseWithCovarianceStamped()
    m.header, m.pose.pose = pose_stamped.header, pose_stamped.pose
    m.pose.covariance = [float(v) for v in covariance]
    return m
