"""target_detector never dies on a malformed image: it logs, drops it and goes on. Each
test runs its own detector; messages are sent in lockstep with the detector's answers
(no counting after sleeps)."""
import itertools

import numpy as np
import pytest

from conftest import OPEN_GATE, node_process, wait_for

_ns = itertools.count()


@pytest.fixture
def detector(master, ros_node):
    """(namespace, process) of a fresh target_detector (queue of 10 images: none dropped)."""
    ns = '/cam_test_%d' % next(_ns)
    for proc in node_process(master, 'target_detector', '__ns:=' + ns,
                             '_image_queue_size:=10', *OPEN_GATE):
        yield ns, proc


def _image(enc, h, w, data, seq, step=None):
    import rospy
    from sensor_msgs.msg import Image
    m = Image()
    m.encoding, m.height, m.width = enc, h, w
    ch = 1 if enc == 'mono8' else 3
    m.step = step if step is not None else w * ch
    m.data = bytes(data)
    m.header.frame_id = 'bad_test'
    m.header.stamp = rospy.Time(1000 + seq)
    return m


def _connect(pub, sub):
    assert wait_for(lambda: pub.get_num_connections() > 0 and sub.get_num_connections() > 0,
                    30), 'the detector did not connect'


def test_debug_image_has_the_red_cross(detector):
    import rospy
    from sensor_msgs.msg import Image
    ns, _ = detector
    got = []
    sub = rospy.Subscriber(ns + '/target_detector/debug_image', Image, got.append,
                           queue_size=5)
    pub = rospy.Publisher(ns + '/downward_cam/camera/image', Image, queue_size=5)
    _connect(pub, sub)
    img = np.full((96, 128), 220, np.uint8)
    img[80:, :] = 10
    img[30:50, 40:60] = 10
    # the detector renders the debug image only once it sees our subscriber: resend until
    assert wait_for(lambda: got or pub.publish(_image('mono8', 96, 128, img.tobytes(), 0)),
                    15, 0.2)
    sub.unregister()
    pub.unregister()
    assert got[0].encoding == 'rgb8'
    rgb = np.frombuffer(got[0].data, np.uint8).reshape(96, 128, 3)
    red = (rgb[..., 0] == 255) & (rgb[..., 1] == 0) & (rgb[..., 2] == 0)
    vv, uu = np.nonzero(red)
    assert red.sum() > 20 and abs(uu.mean() - 49.5) < 1.5 and abs(vv.mean() - 39.5) < 1.5


def test_bad_images_are_dropped_and_good_ones_detected(detector):
    import rospy
    from sensor_msgs.msg import Image
    from vision_tracking.msg import TargetDetection
    ns, proc = detector
    got = {}
    sub = rospy.Subscriber(ns + '/target_detection', TargetDetection,
                           lambda m: got.setdefault(m.header.stamp.secs - 1000, m),
                           queue_size=50)
    pub = rospy.Publisher(ns + '/downward_cam/camera/image', Image, queue_size=50)
    _connect(pub, sub)
    good = np.full((48, 64), 220, np.uint8)
    good[40:, :] = 10                       # wall band
    good[10:20, 20:30] = 10                 # target square, centroid (24.5, 14.5)
    bad = [
        ('rgba8', 48, 64, b'\0' * 48 * 64 * 4, 64 * 4),   # unsupported encoding
        ('32FC1', 48, 64, b'\0' * 48 * 64 * 4, 64 * 4),
        ('rgb8', 48, 64, b'\0' * 100, None),               # data too short
        ('mono8', 48, 64, b'\0' * 48 * 64, 10),            # step < width
        ('mono8', 0, 0, b'', None),                        # empty
    ]
    seq = 0
    sent_good = []
    for enc, h, w, data, step in bad:
        # each bad image, then a good one: its answer shows the bad one was handled first
        pub.publish(_image(enc, h, w, data, seq, step))
        seq += 1
        enc_g = ('mono8', 'rgb8', 'bgr8')[seq % 3]
        g = good if enc_g == 'mono8' else np.dstack([good] * 3)
        pub.publish(_image(enc_g, 48, 64, g.tobytes(), seq))
        sent_good.append(seq)
        assert wait_for(lambda: seq in got, 10), 'no answer to image %d' % seq
        seq += 1
    blank = np.full((48, 64), 220, np.uint8)
    pub.publish(_image('mono8', 48, 64, blank.tobytes(), seq))
    assert wait_for(lambda: seq in got, 10)
    assert proc.poll() is None, 'the detector died'
    assert sorted(got) == sent_good + [seq], 'a bad image gave a detection'
    for k in sent_good:
        d = got[k]
        assert d.found and abs(d.u - 24.5) < 1e-6 and abs(d.v - 14.5) < 1e-6 and d.area == 100
    assert not got[seq].found and got[seq].num_areas == 0
    proc.terminate()
    out = proc.communicate(timeout=10)[0]
    for reason in ("unsupported encoding 'rgba8'", "unsupported encoding '32FC1'",
                   'data has 100 bytes', 'step 10 is less', 'empty image'):
        assert reason in out, (reason, out)
