"""target_localizer (pinhole) before the scan's pose of a detection's stamp is in tf: with
~predict_pose it places the target at once from the latest pose at its velocity, turned
by the gyro, and the IMU's roll and pitch at the stamp, within 0.1 mm of where the true
pose puts it; without,
or too far ahead of the latest pose, it waits for tf and drops the detection. Each test
runs its own node."""
import math

import numpy as np
import pytest

from conftest import OPEN_GATE, node_process, stop, wait_for

K = (400.0, 0.0, 319.5, 0.0, 400.0, 239.5, 0.0, 0.0, 1.0)
#: base_link -> the downward camera's optical frame: 10 cm below, looking down, image
#: x along the base's -y, image y along its -x
MOUNT_T, MOUNT_Q = (0.0, 0.0, -0.1), (0.7071067811865476, -0.7071067811865476, 0.0, 0.0)
T_IMAGE = 20.05                              # the detection's stamp (s)


def truth(t, roll=None):
    """The tracker at ``t``: 0.5 m/s along x, -0.2 along y, 2 m up; turning at 0.3 rad/s
    at 20 s, 2 rad/s^2 faster each second (a yaw carried on at the last poses' rate is
    then 1.25 mrad off 25 ms ahead: the target 0.4 mm off here); roll 0.4 rad/s ramp (the
    IMU's), pitch 0.05 rad. (xyz, rpy)."""
    dt = t - 20.0
    return ((1.0 + 0.5 * dt, -0.5 - 0.2 * dt, 2.0),
            (0.4 * dt if roll is None else roll, 0.05, 0.2 + 0.3 * dt + dt * dt))


def body_rates(t):
    """The gyro's (x, y, z) rad/s at ``t``: truth's Euler rates in base_link's axes."""
    (_, (roll, pitch, _)), droll, dyaw = truth(t), 0.4, 0.3 + 2.0 * (t - 20.0)
    return (droll - dyaw * math.sin(pitch), dyaw * math.sin(roll) * math.cos(pitch),
            dyaw * math.cos(roll) * math.cos(pitch))


def _run(master, ns, *args):
    # /tf of its own: a test's publisher is connected to this node, not to the last one's
    yield from node_process(master, 'target_localizer', '__ns:=' + ns, '/tf:=%s_tf' % ns,
                            '_transform:=pinhole',
                            '_initial_position:=[1, -0.5, 2]', *(OPEN_GATE + args))


@pytest.fixture
def predicting(master, ros_node):
    yield from _run(master, '/loc_pred')


@pytest.fixture
def waiting(master, ros_node):
    yield from _run(master, '/loc_wait', '_predict_pose:=false', '_tf_timeout:=0.3')


def _feed(ns, stamps_tf, detections, imu_heard=True, dropped=0):
    """Camera info, the camera's mount, map -> base_link at ``stamps_tf`` (s), the IMU at
    100 Hz up to the last detection, then the detections (stamp, u, v); returns
    {stamp: (x, y, z)} of the target positions heard once all but ``dropped`` of them
    are (10 s at most)."""
    import rospy
    import tf2_ros
    from geometry_msgs.msg import PointStamped
    from sensor_msgs.msg import CameraInfo, Imu
    from tf2_msgs.msg import TFMessage
    from vision_tracking import conversions as conv
    from vision_tracking.geometry import rpy_to_quat
    from vision_tracking.msg import TargetDetection
    base, cam = ns[1:] + '/base_link', ns[1:] + '/cam_optical'
    got = {}
    sub = rospy.Subscriber(ns + '/target_position', PointStamped, lambda m: got.setdefault(
        round(m.header.stamp.to_sec(), 6), (m.point.x, m.point.y, m.point.z)), queue_size=20)
    info = rospy.Publisher(ns + '/downward_cam/camera/camera_info', CameraInfo, queue_size=5)
    imu = rospy.Publisher(ns + '/raw_imu', Imu, queue_size=200)
    tf = rospy.Publisher(ns + '_tf', TFMessage, queue_size=20)
    det = rospy.Publisher(ns + '/target_detection', TargetDetection, queue_size=20)
    static = tf2_ros.StaticTransformBroadcaster()
    static.sendTransform(conv.transform_msg(base, cam, rospy.Time(0), MOUNT_T, MOUNT_Q))
    pubs = (info, tf, det, sub) + ((imu,) if imu_heard else ())
    assert wait_for(lambda: all(p.get_num_connections() for p in pubs), 30)
    for _ in range(6):                        # its queue holds one: paced (3 must agree)
        m = CameraInfo(width=640, height=480, K=K, distortion_model='plumb_bob', D=[0.0] * 5)
        m.header.frame_id = cam
        info.publish(m)
        rospy.rostime.wallsleep(0.05)
    for t in stamps_tf:
        xyz, rpy = truth(t)
        tf.publish(TFMessage([conv.transform_msg('map', base, rospy.Time.from_sec(t), xyz,
                                                 rpy_to_quat(*rpy))]))
    last = max(d[0] for d in detections)
    for k in range(1990, int(round(last * 100)) + 1):
        t = 0.01 * k
        m = Imu()
        m.header.stamp, m.header.frame_id = rospy.Time.from_sec(t), base
        _, rpy = truth(t)
        # the IMU's yaw is its own (drifting): only roll and pitch are taken from it
        (m.orientation.x, m.orientation.y, m.orientation.z,
         m.orientation.w) = rpy_to_quat(rpy[0], rpy[1], 1.3)
        m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = body_rates(t)
        imu.publish(m)
    rospy.rostime.wallsleep(0.5)             # the node has them all
    for t, u, v in detections:
        d = TargetDetection(found=True, u=u, v=v, area=400, width=640, height=480)
        d.header.stamp, d.header.frame_id = rospy.Time.from_sec(t), cam
        det.publish(d)
    wait_for(lambda: len(got) == len(detections) - dropped, 10.0)
    sub.unregister()
    return got


def _dropped(ns):
    """The localizer's latest 'detections dropped' of /diagnostics (a list: [n] once
    heard); the evidence that it processed a detection that gave nothing."""
    import rospy
    from diagnostic_msgs.msg import DiagnosticArray
    heard = []

    def on_diag(m):
        for st in m.status:
            if st.hardware_id.strip('/') == ns.strip('/') + '/target_localizer':
                for kv in st.values:
                    if kv.key == 'detections dropped':
                        heard[:] = [int(kv.value)]
    return heard, rospy.Subscriber('/diagnostics', DiagnosticArray, on_diag, queue_size=10)


def _expected(t, u, v):
    """Where the true camera pose at ``t`` puts the detection (u, v)."""
    from vision_tracking.geometry import Transform, rpy_to_matrix
    from vision_tracking.perception.target_localizer import TargetLocalizer
    loc = TargetLocalizer({'transform': 'pinhole', 'initial_position': [1.0, -0.5, 2.0]})
    loc.intrinsics(K, 640, 480, (0.0,) * 5)
    xyz, rpy = truth(t)
    camera = Transform(rpy_to_matrix(*rpy), np.array(xyz)) * Transform.from_quat(MOUNT_T,
                                                                               MOUNT_Q)
    return loc.locate(t, u, v, camera, (640, 480))[0]


def test_predicts_the_pose_before_the_scans_and_not_too_far(predicting):
    # poses in tf at 25 ms steps up to 25 ms before the image; one detection 25 ms ahead
    # of the latest pose, one 150 ms ahead (beyond ~max_prediction 0.06 s: dropped)
    heard, diag = _dropped('/loc_pred')
    got = _feed('/loc_pred', [19.975, 20.0, 20.025],
                [(T_IMAGE, 400.0, 180.0), (20.175, 300.0, 200.0)], dropped=1)
    # the evidence that the second was processed and gave nothing: the drop counted
    assert wait_for(lambda: heard and heard[0] >= 1, 10), heard
    diag.unregister()
    assert predicting.poll() is None, 'the localizer died'
    want = _expected(T_IMAGE, 400.0, 180.0)
    assert T_IMAGE in got, 'no target position before the pose of its stamp: %r' % got
    err = float(np.linalg.norm(np.subtract(got[T_IMAGE], want)))
    assert err < 1e-4, 'predicted target %.6f m from the true pose\'s' % err
    # the same detection with the latest pose held (no velocity, the old roll) is far off:
    # the test sees what the prediction does
    held = np.subtract(got[T_IMAGE], _expected_held(T_IMAGE, 400.0, 180.0))
    assert float(np.linalg.norm(held)) > 0.01
    assert 20.175 not in got, 'a pose carried 150 ms ahead was used'


def _expected_held(t, u, v):
    from vision_tracking.geometry import Transform, rpy_to_matrix
    from vision_tracking.perception.target_localizer import TargetLocalizer
    loc = TargetLocalizer({'transform': 'pinhole', 'initial_position': [1.0, -0.5, 2.0]})
    loc.intrinsics(K, 640, 480, (0.0,) * 5)
    xyz, rpy = truth(20.025)
    camera = Transform(rpy_to_matrix(*rpy), np.array(xyz)) * Transform.from_quat(MOUNT_T,
                                                                               MOUNT_Q)
    return loc.locate(t, u, v, camera, (640, 480))[0]


def test_without_prediction_it_waits_for_tf_and_drops(waiting):
    got = _feed('/loc_wait', [19.975, 20.0, 20.025, 20.1], [(T_IMAGE, 400.0, 180.0)],
                imu_heard=False)
    # tf has poses either side of the stamp here: interpolated, not predicted
    want = _expected(T_IMAGE, 400.0, 180.0)
    assert T_IMAGE in got
    # between 20.025 and 20.1 tf slerps the rotation (the truth's angles are linear): 0.1 mm
    assert float(np.linalg.norm(np.subtract(got[T_IMAGE], want))) < 1e-3
    heard, diag = _dropped('/loc_wait')
    assert wait_for(lambda: heard, 10) and heard[0] == 0, heard
    got = _feed('/loc_wait', [], [(20.15, 400.0, 180.0)], imu_heard=False, dropped=1)
    assert wait_for(lambda: heard[0] >= 1, 10), heard     # processed: dropped, counted
    diag.unregister()
    assert waiting.poll() is None
    assert 20.15 not in got, 'a target position without a pose at its stamp'
    out = stop(waiting)
    assert 'detection dropped' in out and 'extrapolation' in out.lower(), out[-2000:]
