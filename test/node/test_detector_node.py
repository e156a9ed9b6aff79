"""target_detector never dies on a malformed image: it logs, drops it and goes on."""
import subprocess
import time

import numpy as np
import pytest

from conftest import node_cmd


@pytest.fixture(scope='module')
def detector(master, ros_node):
    proc = subprocess.Popen(node_cmd('target_detector', '__ns:=/cam_test'), env=master,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    yield proc
    if proc.poll() is None:
        proc.terminate()
        proc.communicate(timeout=10)


def _image(enc, h, w, data, step=None):
    from sensor_msgs.msg import Image
    m = Image()
    m.encoding, m.height, m.width = enc, h, w
    ch = 1 if enc == 'mono8' else 3
    m.step = step if step is not None else w * ch
    m.data = bytes(data)
    m.header.frame_id = 'bad_test'
    return m


def test_debug_image_has_the_red_cross(detector):
    import rospy
    from sensor_msgs.msg import Image
    got = []
    sub = rospy.Subscriber('/cam_test/target_detector/debug_image', Image, got.append,
                           queue_size=5)
    pub = rospy.Publisher('/cam_test/downward_cam/camera/image', Image, queue_size=5)
    deadline = time.time() + 30
    while (pub.get_num_connections() == 0 or sub.get_num_connections() == 0) \
            and time.time() < deadline:
        time.sleep(0.1)
    img = np.full((96, 128), 220, np.uint8)
    img[80:, :] = 10
    img[30:50, 40:60] = 10
    for _ in range(3):
        pub.publish(_image('mono8', 96, 128, img.tobytes()))
        time.sleep(0.2)
    deadline = time.time() + 10
    while not got and time.time() < deadline:
        time.sleep(0.05)
    sub.unregister()
    pub.unregister()
    assert got and got[0].encoding == 'rgb8'
    rgb = np.frombuffer(got[0].data, np.uint8).reshape(96, 128, 3)
    red = (rgb[..., 0] == 255) & (rgb[..., 1] == 0) & (rgb[..., 2] == 0)
    vv, uu = np.nonzero(red)
    assert red.sum() > 20 and abs(uu.mean() - 49.5) < 1.5 and abs(vv.mean() - 39.5) < 1.5


def test_bad_images_are_dropped_and_good_ones_detected(detector):
    import rospy
    from sensor_msgs.msg import Image
    from vision_tracking.msg import TargetDetection
    got = []
    sub = rospy.Subscriber('/cam_test/target_detection', TargetDetection,
                           lambda m: got.append(m) if m.header.frame_id == 'bad_test' else None,
                           queue_size=50)
    pub = rospy.Publisher('/cam_test/downward_cam/camera/image', Image, queue_size=50)
    deadline = time.time() + 30
    while (pub.get_num_connections() == 0 or sub.get_num_connections() == 0) \
            and time.time() < deadline:
        time.sleep(0.1)
    good = np.full((48, 64), 220, np.uint8)
    good[40:, :] = 10                       # wall band
    good[10:20, 20:30] = 10                 # target square, centroid (24.5, 14.5)
    bad = [
        _image('rgba8', 48, 64, b'\0' * 48 * 64 * 4, step=64 * 4),   # unsupported encoding
        _image('32FC1', 48, 64, b'\0' * 48 * 64 * 4, step=64 * 4),
        _image('rgb8', 48, 64, b'\0' * 100),                         # data too short
        _image('mono8', 48, 64, b'\0' * 48 * 64, step=10),           # step < width
        _image('mono8', 0, 0, b''),                                  # empty
    ]
    for m in bad:
        pub.publish(m)
        time.sleep(0.05)
    for enc in ('mono8', 'rgb8', 'bgr8'):
        data = good if enc == 'mono8' else np.dstack([good] * 3)
        pub.publish(_image(enc, 48, 64, data.tobytes()))
        time.sleep(0.1)
    blank = np.full((48, 64), 220, np.uint8)
    pub.publish(_image('mono8', 48, 64, blank.tobytes()))
    deadline = time.time() + 10
    while len(got) < 4 and time.time() < deadline:
        time.sleep(0.05)
    assert detector.poll() is None, 'the detector died'
    assert len(got) == 4, 'bad images must be dropped, good ones detected'
    for d in got[:3]:
        assert d.found and abs(d.u - 24.5) < 1e-6 and abs(d.v - 14.5) < 1e-6 and d.area == 100
    assert not got[3].found and got[3].num_areas == 0
    detector.terminate()
    out = detector.communicate(timeout=10)[0]
    assert 'image dropped' in out, out
