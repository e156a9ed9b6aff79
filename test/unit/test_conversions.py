"""Messages <-> arrays, with hand-built messages (no master)."""
import math

import numpy as np
import pytest
from sensor_msgs.msg import Image, LaserScan

from vision_tracking import conversions as conv
from vision_tracking.sim.sensors import CameraModel, LidarModel


@pytest.mark.parametrize('enc, shape', [('rgb8', (4, 5, 3)), ('bgr8', (4, 5, 3)),
                                        ('mono8', (4, 5))])
def test_image_round_trip(enc, shape):
    a = np.arange(np.prod(shape), dtype=np.uint8).reshape(shape)
    m = conv.image_to_msg(a, enc, conv.header('f', None))
    b, e = conv.msg_to_image(m)
    assert e == enc and np.array_equal(a, b)


def test_image_with_row_padding():
    m = Image(height=2, width=3, encoding='mono8', step=4, data=bytes([1, 2, 3, 0, 4, 5, 6, 0]))
    a, _ = conv.msg_to_image(m)
    assert a.tolist() == [[1, 2, 3], [4, 5, 6]]


@pytest.mark.parametrize('msg', [
    Image(height=2, width=2, encoding='rgba8', step=8, data=bytes(16)),
    Image(height=2, width=2, encoding='16UC1', step=4, data=bytes(8)),
    Image(height=2, width=2, encoding='rgb8', step=6, data=bytes(5)),
    Image(height=2, width=2, encoding='mono8', step=1, data=bytes(4)),
    Image(height=0, width=0, encoding='mono8', step=0, data=b''),
])
def test_bad_images_raise(msg):
    with pytest.raises(conv.ImageError):
        conv.msg_to_image(msg)


def test_camera_info_matches_the_model():
    cam = CameraModel(640, 480, math.radians(100))
    m = conv.camera_info_msg(cam, conv.header('f', None))
    assert m.K[0] == pytest.approx(268.5, abs=0.05) and m.K[2] == 319.5 and m.K[5] == 239.5
    assert m.P[0] == m.K[0] and m.P[2] == m.K[2] and m.P[6] == m.K[5]


def test_scan_round_trip_and_mismatch():
    lid = LidarModel(1081, math.radians(-135), math.radians(135), 0.1, 30.0, 0.0, 2)
    r = np.linspace(1, 2, 1081).astype(np.float32)
    m = conv.scan_msg(lid, r, 40.0, conv.header('l', None))
    a, rr = conv.scan_to_arrays(m)
    assert len(a) == 1081 and a[0] == pytest.approx(math.radians(-135))
    assert a[-1] == pytest.approx(math.radians(135)) and np.allclose(rr, r)
    bad = LaserScan(angle_min=m.angle_min, angle_max=m.angle_max,
                    angle_increment=m.angle_increment, ranges=list(r[:1000]))
    with pytest.raises(ValueError):
        conv.scan_to_arrays(bad)
    # angles whose beam count is infinite or absurd: a ValueError too (not an OverflowError)
    for amax, inc in ((float('inf'), m.angle_increment), (m.angle_max, 1e-310),
                      (float('nan'), m.angle_increment)):
        bad = LaserScan(angle_min=m.angle_min, angle_max=amax, angle_increment=inc,
                        ranges=list(r))
        with pytest.raises(ValueError):
            conv.scan_to_arrays(bad)


def test_compressed_images_decode_and_bad_ones_raise():
    from sensor_msgs.msg import CompressedImage
    img = np.full((48, 64, 3), 200, np.uint8)
    img[10:20, 30:40] = 20
    for fmt in ('jpeg', 'png'):
        m = conv.image_to_compressed(img, 'rgb8', conv.header('cam', None), fmt)
        gray, enc = conv.compressed_to_image(m)
        assert enc == 'mono8' and gray.shape == (48, 64)
        assert gray[15, 35] < 60 and gray[40, 5] > 150
    for bad in (CompressedImage(format='jpeg', data=b''),
                CompressedImage(format='jpeg', data=b'not an image'),
                CompressedImage(format='tiff', data=b'II*')):
        with pytest.raises(conv.ImageError):
            conv.compressed_to_image(bad)


def test_a_twist_command_is_taken_or_refused_as_a_whole():
    from geometry_msgs.msg import Twist
    from vision_tracking.conversions import twist_command
    m = Twist()
    m.linear.x, m.linear.y, m.linear.z, m.angular.z = 0.5, -0.2, 0.1, 0.3
    assert twist_command(m, 100.0) == (0.5, -0.2, 0.1, 0.3)
    for bad in (float('nan'), 1e9):
        m.angular.x = bad               # not flown, but an absurd one spoils the message
        with pytest.raises(ValueError, match='absurd'):
            twist_command(m, 100.0)
    with pytest.raises(ValueError, match='malformed'):
        twist_command(object(), 100.0)


def test_a_raw_header_stamp_is_read_without_deserializing():
    import io
    from geometry_msgs.msg import PointStamped
    m = PointStamped()
    m.header.seq, m.header.frame_id = 7, 'map'
    m.header.stamp.secs, m.header.stamp.nsecs = 12, 500000000
    buff = io.BytesIO()
    m.serialize(buff)
    assert conv.raw_header_stamp(buff.getvalue()) == pytest.approx(12.5)
    assert conv.raw_header_stamp(b'\x00' * 11) is None and conv.raw_header_stamp(None) is None
