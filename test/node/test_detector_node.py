"""target_detector never dies on a malformed image: it logs, drops it and goes on. Each
test runs its own detector; messages are sent in lockstep with the detector's answers
(no counting after sleeps)."""
import itertools

import numpy as np
import pytest

from conftest import OPEN_GATE, node_process, stop, wait_for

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
    out = stop(proc)
    for reason in ("unsupported encoding 'rgba8'", "unsupported encoding '32FC1'",
                   'data has 100 bytes', 'step 10 is less', 'empty image'):
        assert reason in out, (reason, out)


@pytest.fixture
def expecting(master, ros_node):
    """A target_detector with selection expected, on a /tf of its own: a 500 px '+' is
    what it expects at 2 m (target_area 500 * 4 / 268.5^2 m², target plane at z = 0)."""
    ns = '/cam_exp'
    for proc in node_process(master, 'target_detector', '__ns:=' + ns, '/tf:=/cam_exp_tf',
                             '_selection:=expected', '_target_height:=0.0',
                             '_target_area:=%r' % (500 * 4 / 268.5 ** 2),
                             '_border_completion:=false', *OPEN_GATE):
        yield ns, proc


def _plus_image():
    """A 64 x 48 grey image with a dark '+' of 30 x 10 and 10 x 30 px (500 px)."""
    img = np.full((48, 64), 220, np.uint8)
    img[10:40, 25:35] = 10
    img[20:30, 15:45] = 10
    return img


def _camera_info(f):
    from sensor_msgs.msg import CameraInfo
    ci = CameraInfo(width=64, height=48)
    ci.K = [f, 0, 31.5, 0, f, 23.5, 0, 0, 1]
    return ci


def _expecting_io(ns, img):
    """(detections heard, send(camera_info, seq)) for the ``expecting`` detector: send
    publishes the camera_info, the camera's pose 2 m up (now) and ``img`` stamped seq."""
    import rospy
    from sensor_msgs.msg import CameraInfo, Image
    from tf2_msgs.msg import TFMessage
    from conftest import tf_pose
    from vision_tracking.msg import TargetDetection
    got = []
    sub = rospy.Subscriber(ns + '/target_detection', TargetDetection, got.append,
                           queue_size=50)
    pub = rospy.Publisher(ns + '/downward_cam/camera/image', Image, queue_size=5)
    info = rospy.Publisher(ns + '/downward_cam/camera/camera_info', CameraInfo, queue_size=5)
    tf = rospy.Publisher('/cam_exp_tf', TFMessage, queue_size=5)
    _connect(pub, sub)
    assert wait_for(lambda: info.get_num_connections() and tf.get_num_connections(), 30)

    def send(ci, seq):
        info.publish(ci)
        tf.publish(tf_pose(rospy.Time.now(), 'cam_exp/cam', z=2.0))
        m = _image('mono8', 48, 64, img.tobytes(), seq)
        m.header.frame_id = 'cam_exp/cam'
        pub.publish(m)
    return got, send


def test_expected_selection_publishes_the_targets_spread(expecting):
    """The detection carries the area's second central moments (the localizer takes the
    centroid on the target's plane with them): those of the '+' it found."""
    ns, proc = expecting
    img = _plus_image()
    got, send = _expecting_io(ns, img)
    rows, cols = np.nonzero(img == 10)
    want = [np.mean((cols - cols.mean()) ** 2), np.mean((cols - cols.mean()) *
            (rows - rows.mean())), np.mean((rows - rows.mean()) ** 2)]
    ci = _camera_info(268.5)

    def feed():
        send(ci, len(got))
        return [d for d in got if d.found]
    assert wait_for(feed, 20, 0.1), 'no target found: %r' % got[-1:]
    d = [d for d in got if d.found][0]
    assert d.area == 500 and abs(d.u - cols.mean()) < 1e-6 and abs(d.v - rows.mean()) < 1e-6
    assert list(d.spread) == pytest.approx(want, abs=1e-3)
    assert want[0] > 40 and want[2] > 40          # not zeros: a spread that says something


def test_a_camera_info_with_an_absurd_focal_length_is_dropped(expecting):
    """Three camera_infos with fx = fy = 2e6 px (a driver's unset or corrupted K): each
    dropped with a warning; the K before them stays, and the target is still expected and
    found (taken, the expected size would be 10^8 times the target's)."""
    ns, proc = expecting
    got, send = _expecting_io(ns, _plus_image())
    good, bad = _camera_info(268.5), _camera_info(2e6)
    seq = [0]

    def answers(ci, since):
        """Send one more image after ``ci``; the answers to those sent from ``since``
        (a slow detector answers an image after the next is sent: any of them counts)."""
        seq[0] += 1
        send(ci, seq[0])
        return [d for d in got if d.header.stamp.secs - 1000 >= since]
    assert wait_for(lambda: [d for d in answers(good, 1) if d.found], 20, 0.1), got[-1:]
    for _ in range(5):
        n = seq[0] + 1
        assert wait_for(lambda: answers(bad, n), 10, 0.1)
        answer = [d for d in got if d.header.stamp.secs - 1000 >= n]
        assert answer and answer[-1].found, 'the target lost after a bad camera_info'
    out = stop(proc)
    assert 'camera_info with an empty image size or a bad K dropped' in out, out[-2000:]
