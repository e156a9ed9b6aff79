"""static_frames: publishes fixed transforms on /tf_static (Debian's ROS has no
static_transform_publisher binary).

Params: ~transforms: list of [parent, child, x, y, z, yaw, pitch, roll] (m, rad).
"""
import rospy
import tf2_ros

from vision_tracking import conversions as conv
from vision_tracking.config import ConfigError, finite
from vision_tracking.geometry import rpy_to_quat
from vision_tracking.nodes.common import private_params, start


class StaticFrames(object):

    def __init__(self):
        p = private_params({'transforms': None}, 'static_frames')
        items = p.get('transforms', [])
        if not isinstance(items, list):
            raise ConfigError('~transforms must be a list, got %r' % (items,))
        msgs = []
        for i, t in enumerate(items):
            if not isinstance(t, (list, tuple)) or len(t) != 8:
                raise ConfigError('~transforms[%d] must be [parent, child, x, y, z, yaw, '
                                  'pitch, roll], got %r' % (i, t))
            x, y, z, yaw, pitch, roll = [finite('~transforms[%d]' % i, v) for v in t[2:]]
            msgs.append(conv.transform_msg(str(t[0]), str(t[1]), rospy.Time(0), [x, y, z],
                                           rpy_to_quat(roll, pitch, yaw)))
        self.br = tf2_ros.StaticTransformBroadcaster()
        self.br.sendTransform(msgs)


def main():
    start('static_frames', StaticFrames)
