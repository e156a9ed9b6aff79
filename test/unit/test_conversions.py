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
                    angle_increment=m.angle_increment, range_min=0.1, range_max=30.0,
                    ranges=list(r[:1000]))
    with pytest.raises(ValueError, match='1000 ranges but its angles give 1081'):
        conv.scan_to_arrays(bad)
    # angles whose beam count is infinite or absurd: a ValueError too (not an OverflowError)
    for amax, inc in ((float('inf'), m.angle_increment), (m.angle_max, 1e-310),
                      (float('nan'), m.angle_increment)):
        bad = LaserScan(angle_min=m.angle_min, angle_max=amax, angle_increment=inc,
                        range_min=0.1, range_max=30.0, ranges=list(r))
        with pytest.raises(ValueError, match='no beam count'):
            conv.scan_to_arrays(bad)


def test_a_scan_whose_range_limits_are_not_a_range_is_refused():
    """Range limits that would drop every return (range_min NaN, inf or huge; range_max
    NaN or -inf; range_min >= range_max) or none (range_min -inf): not a scan. A scan
    matcher that took one would lose its pose on a good scan's stamp."""
    lid = LidarModel(1081, math.radians(-135), math.radians(135), 0.1, 30.0, 0.0, 2)
    m = conv.scan_msg(lid, np.linspace(1, 2, 1081), 40.0, conv.header('l', None))
    conv.scan_to_arrays(m)
    for rmin, rmax in ((float('nan'), 30.0), (float('inf'), 30.0), (1e12, 30.0),
                       (float('-inf'), 30.0), (-0.1, 30.0), (0.1, float('nan')),
                       (0.1, float('-inf')), (0.1, float('inf')), (30.0, 30.0), (0.1, 0.05)):
        m.range_min, m.range_max = rmin, rmax
        with pytest.raises(ValueError, match='range limits'):
            conv.scan_to_arrays(m)
    m.range_min, m.range_max = 0.0, 1e3               # 0: no lower limit; a long range
    conv.scan_to_arrays(m)


def test_an_imu_orientation_and_a_range_are_checked():
    from sensor_msgs.msg import Imu, Range
    m = Imu()
    m.orientation.w = 1.0
    m.orientation_covariance[0] = 1e-4
    assert conv.imu_orientation(m) == ([0.0, 0.0, 0.0, 1.0], 1e-4)
    for q in ((0, 0, 0, 0), (0, 0, 0, 2.0), (float('nan'), 0, 0, 1), (1e12, 0, 0, 1)):
        m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = q
        with pytest.raises(ValueError, match='IMU orientation'):
            conv.imu_orientation(m)
    r = Range(min_range=0.03, max_range=3.0, range=1.2)
    conv.range_check(r)
    for v in (float('inf'), float('-inf')):          # REP-117: no return, too close
        r.range = v
        conv.range_check(r)
    r.range = float('nan')
    with pytest.raises(ValueError, match='NaN'):
        conv.range_check(r)
    r.range = 1.2
    for lo, hi in ((float('nan'), 3.0), (0.03, float('inf')), (3.0, 3.0), (-1.0, 3.0)):
        r.min_range, r.max_range = lo, hi
        with pytest.raises(ValueError, match='range limits'):
            conv.range_check(r)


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


def _one_return(n, angle_min, increment, angle_max, k, r=1.0):
    """A LaserScan of ``n`` beams with a return of ``r`` m on beam ``k`` only."""
    ranges = [float('inf')] * n
    ranges[k] = r
    return LaserScan(angle_min=angle_min, angle_max=angle_max, angle_increment=increment,
                     range_min=0.1, range_max=30.0, ranges=ranges)


def _point(angles, ranges):
    k = int(np.argmax(np.isfinite(ranges)))
    return ranges[k] * math.cos(angles[k]), ranges[k] * math.sin(angles[k])


def test_other_lidars_conventions_are_taken():
    """A 360 deg scanner (angle_max = angle_min + N increments: rplidar, sick), a span that
    is not a whole number of increments, another field of view and a clockwise driver
    (negative increment) all give N beams at angle_min + i * increment."""
    n = 360
    inc = 2 * math.pi / n
    full = _one_return(n, -math.pi, inc, math.pi, 270)       # beam 270: +90 deg
    a, r = conv.scan_to_arrays(full)
    assert len(a) == n and a[0] == pytest.approx(-math.pi) and a[-1] == pytest.approx(math.pi - inc)
    assert _point(a, r) == pytest.approx((0.0, 1.0), abs=1e-9)      # left of the laser: +y
    # 1081 beams over 270 deg with angle_max 0.4 of an increment past the last beam
    inc = math.radians(270) / 1080
    odd = _one_return(1081, math.radians(-135), inc, math.radians(135) + 0.4 * inc, 540)
    a, r = conv.scan_to_arrays(odd)
    assert len(a) == 1081 and _point(a, r) == pytest.approx((1.0, 0.0), abs=1e-9)   # ahead
    # 180 deg, 0.5 deg steps: beam 0 on the right (-y), the last on the left (+y)
    inc = math.radians(0.5)
    for k, xy in ((0, (0.0, -1.0)), (360, (0.0, 1.0)), (180, (1.0, 0.0))):
        a, r = conv.scan_to_arrays(_one_return(361, -math.pi / 2, inc, math.pi / 2, k))
        assert _point(a, r) == pytest.approx(xy, abs=1e-9), k
    # counter-clockwise from angle_min: a clockwise driver's beams are where it says
    cw = _one_return(361, math.pi / 2, -inc, -math.pi / 2, 0)
    a, r = conv.scan_to_arrays(cw)
    assert _point(a, r) == pytest.approx((0.0, 1.0), abs=1e-9)
    # still refused: more than one increment short or over
    for m in (360 - 2, 360 + 2):
        with pytest.raises(ValueError):
            conv.scan_to_arrays(_one_return(m, -math.pi, 2 * math.pi / 360, math.pi, 0))


def test_the_simulated_lidar_s_beams_turn_counter_clockwise():
    """The testbed's lidar, another field of view: a box on the laser's left (+y) is seen
    by the beam at +90 deg, beam i at angle_min + i * increment, and its LaserScan says so."""
    from vision_tracking.geometry import Transform
    from vision_tracking.sim.raycast import BoxScene
    lid = LidarModel(181, math.radians(-90), math.radians(90), 0.1, 30.0, 0.0, 1)
    scene = BoxScene([[0.0, 3.0, 1.0]], [[0.2, 0.5, 1.0]], [0.0], ground=False)
    ranges = lid.scan(None, None, Transform(np.eye(3), [0.0, 0.0, 1.0]), 0,
                      np.random.default_rng(0), scene)
    hit = np.flatnonzero(np.isfinite(ranges))
    assert hit.min() >= 170 and hit.max() == 180, hit          # the last beams: up to +90
    assert ranges[180] == pytest.approx(2.5, abs=1e-3)
    a, r = conv.scan_to_arrays(conv.scan_msg(lid, ranges, 40.0, conv.header('l', None)))
    k = int(np.argmin(np.where(np.isfinite(r), r, np.inf)))
    assert r[k] * math.sin(a[k]) == pytest.approx(2.5, abs=0.01)
    assert abs(r[k] * math.cos(a[k])) < 0.02
