"""tf for the nodes: the tracker's base frame, lookups as geometry.Transform, REP-105's
map -> odom, a /tf_static-only listener, and poses from tf (TfPoses)."""

import rospy
import tf2_ros

from vision_tracking import conversions as conv
from vision_tracking.ros.lifecycle import quiet_at_shutdown


def base_frame(given):
    """The tracker's base frame: ``given`` (a ~base_frame param), or '' for this node's
    namespace's ``<ns>/base_link`` (``base_link`` in the root namespace)."""
    ns = rospy.get_namespace().strip('/')
    return given or ('%s/base_link' % ns if ns else 'base_link')


def lookup(buffer, parent, child, stamp):
    """``parent`` -> ``child`` at ``stamp`` (rospy.Time(0): the latest) from the tf
    ``buffer``, a geometry.Transform; tf2_ros.TransformException or ValueError (not
    finite, not a unit quaternion) when there is none."""
    from vision_tracking.geometry import Transform
    return Transform.from_quat(*conv.transform_arrays(
        buffer.lookup_transform(parent, child, stamp)))


def map_to_odom(buffer, odom_frame, base_frame, T_map_base, stamp):
    """REP-105's map -> ``odom_frame`` (a geometry.Transform): the pose ``T_map_base`` times
    the inverse of the odometry's ``odom_frame`` -> ``base_frame`` from tf ``buffer`` at
    ``stamp`` (or its latest, when the odometry has not reached it). Raises
    tf2_ros.TransformException or ValueError when there is none."""
    at = stamp if buffer.can_transform(odom_frame, base_frame, stamp) else rospy.Time(0)
    return T_map_base * lookup(buffer, odom_frame, base_frame, at).inverse()


class StaticTfListener(object):
    """Fills a tf2_ros.Buffer from /tf_static only: for a node that needs only the sensor
    mounts (its /tf subscription would deserialize every moving frame of every vehicle,
    at 100 Hz each, for nothing)."""

    def __init__(self, buffer):
        from tf2_msgs.msg import TFMessage
        self.buffer = buffer
        self.sub = rospy.Subscriber('/tf_static', TFMessage, self.on_tf, queue_size=100)

    def on_tf(self, m):
        for t in m.transforms:
            try:
                self.buffer.set_transform_static(t, 'static_tf_listener')
            except Exception as e:  # a malformed transform: tf2 refuses it, the rest stays
                rospy.logwarn_throttle(5.0, 'a /tf_static transform refused: %s' % e)


class TfPoses(object):
    """The tracker's pose ``map_frame -> base_frame`` from tf, whoever publishes it: this
    package's scan_matcher or pose_fusion, mocap, VIO, another SLAM (directly or through
    an odom frame). Fills its own tf2_ros.Buffer from /tf and /tf_static (``buffer``).

    ``on_pose(t, pos, quat)`` (s, m, (x, y, z, w)) is called for each new pose: whenever a
    transform whose child is ``base_frame`` arrives, at its stamp (or, through a chain whose
    other links have not reached that stamp yet, at the latest time all of them have).
    ``health`` (a :class:`Health`) gets the pose as an input named 'tf <map> -> <base>'
    (its age judged against ``timeout`` s). ``latest(frame)`` is the latest map -> frame."""

    def __init__(self, map_frame, base_frame, on_pose=None, health=None, timeout=0.5,
                 required=True, cache_time=10.0):
        from tf2_msgs.msg import TFMessage
        self.map_frame, self.base_frame = map_frame.strip('/'), base_frame.strip('/')
        self.on_pose, self.health = on_pose, health
        self.name = 'tf %s -> %s' % (self.map_frame, self.base_frame)
        if health is not None:
            health.streams.add(self.name, timeout, required, False)
        self.buffer = tf2_ros.Buffer(cache_time=rospy.Duration(cache_time))
        self.last_t = None               # stamp of the last pose handed on (s)
        self.count = 0
        self.subs = [rospy.Subscriber('/tf', TFMessage, quiet_at_shutdown(self.on_tf),
                                      queue_size=100),
                     rospy.Subscriber('/tf_static', TFMessage,
                                      quiet_at_shutdown(lambda m: self.on_tf(m, True)),
                                      queue_size=100)]

    def on_tf(self, m, static=False):
        stamp = None
        for t in m.transforms:
            if not static and self.last_t is not None and \
                    t.header.stamp.to_sec() < self.last_t - 1.0:
                self.buffer.clear()      # time went back (a bag looped): start over
                self.last_t = None
            try:
                conv.transform_arrays(t)         # finite, a unit quaternion (tf2 only logs)
                if static:
                    self.buffer.set_transform_static(t, 'tf_poses')
                else:
                    self.buffer.set_transform(t, 'tf_poses')
            except Exception as e:  # a malformed transform: refused, the rest stays
                if self.health is not None:
                    self.health.warn('a tf transform %s -> %s refused: %s'
                                     % (t.header.frame_id, t.child_frame_id, e))
                else:
                    rospy.logwarn_throttle(5.0, 'a tf transform refused: %s' % e)
                continue
            if t.child_frame_id.strip('/') == self.base_frame:
                stamp = t.header.stamp
        if stamp is None:
            return
        if self.on_pose is not None:
            self._hand_on(stamp)
        elif self.health is not None:
            self.health.streams.heard(self.name, rospy.get_time())

    def _hand_on(self, stamp):
        try:
            at = stamp if self.buffer.can_transform(self.map_frame, self.base_frame, stamp) \
                else rospy.Time(0)
            tr = self.buffer.lookup_transform(self.map_frame, self.base_frame, at)
        except tf2_ros.TransformException:
            return
        t = tr.header.stamp.to_sec()
        if self.last_t is not None and t <= self.last_t and t > self.last_t - 0.5:
            return                       # not newer (time going back far: a bag looped)
        try:
            pos, quat = conv.transform_arrays(tr)
        except ValueError:
            return
        self.last_t = t
        self.count += 1
        if self.health is not None:
            self.health.streams.heard(self.name, rospy.get_time())
        self.on_pose(t, pos, quat)

    def latest(self, frame=None):
        """(stamp s, pos, quat) of the latest ``map_frame -> frame`` (``base_frame`` by
        default), or None (tf has no such chain)."""
        try:
            tr = self.buffer.lookup_transform(self.map_frame, (frame or self.base_frame).strip('/'),
                                              rospy.Time(0))
            pos, quat = conv.transform_arrays(tr)
        except (tf2_ros.TransformException, ValueError):
            return None
        return (tr.header.stamp.to_sec(), pos, quat)
