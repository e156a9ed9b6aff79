"""scan_matcher never crashes on bad scans: NaN ranges, a range count that does not match
the angles, time going backwards (a bag looping) give a warning (and a reset). Scans are
sent in lockstep with the node's poses (no counting after sleeps); each test runs its own
node."""
import os
import sys

import numpy as np
import pytest

from conftest import OPEN_GATE, node_process, output, stop, wait_for

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'unit'))
from scan_helpers import ANGLES, cast, room  # noqa: E402


def _run_matcher(master, ns, *args):
    """A scan_matcher in namespace ``ns``, started at (0, 0, 1); stopped afterwards."""
    yield from node_process(master, 'scan_matcher', '__ns:=' + ns,
                            '_initial_pose:=[0, 0, 1, 0]', *OPEN_GATE, *args)


@pytest.fixture
def matcher(master, ros_node):
    # scans alone (a 2D lidar without an IMU, as hector_mapping)
    yield from _run_matcher(master, '/sm_test', '_imu_required:=false', '_save_pose_rate:=10')


def _scan(ranges, stamp, n=None):
    import rospy
    from sensor_msgs.msg import LaserScan
    m = LaserScan()
    m.header.stamp = rospy.Time.from_sec(stamp)
    m.header.frame_id = 'sm_test/laser0_frame'
    m.angle_min, m.angle_max = float(ANGLES[0]), float(ANGLES[-1])
    m.angle_increment = float(ANGLES[1] - ANGLES[0])
    m.range_min, m.range_max = 0.1, 30.0
    m.ranges = [float(r) for r in ranges]
    return m


def test_bad_scans_warn_and_are_dropped_never_crash(matcher):
    import rospy
    import tf2_ros
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import LaserScan
    from vision_tracking import conversions as conv
    br = tf2_ros.StaticTransformBroadcaster()
    br.sendTransform(conv.transform_msg('sm_test/base_link', 'sm_test/laser0_frame',
                                        rospy.Time(0), [0, 0, 0], [0, 0, 0, 1]))
    poses = []
    sub = rospy.Subscriber('/sm_test/slam_out_pose', PoseStamped,
                           lambda m: poses.append((m.header.stamp.to_sec(), m.pose.position.x)),
                           queue_size=100)
    pub = rospy.Publisher('/sm_test/scan', LaserScan, queue_size=100)
    assert wait_for(lambda: pub.get_num_connections() > 0 and sub.get_num_connections() > 0,
                    30)

    def answered(stamp):
        return [p for p in poses if abs(p[0] - stamp) < 1e-6]

    def send(ranges, stamp, answer=True):
        pub.publish(_scan(ranges, stamp))
        if answer:
            assert wait_for(lambda: answered(stamp), 10), 'no pose for the scan at %s' % stamp
    # the scan matcher needs the laser's tf first: resend the first scan until it answers
    t = 100.0
    assert wait_for(lambda: poses or pub.publish(_scan(cast((0, 0, 0), room()), t)), 15, 0.3)
    for k in range(1, 10):                       # moving +x at 0.4 m/s
        send(cast((0.01 * k, 0, 0), room()), t + 0.025 * k)
    r = cast((0.1, 0, 0), room())
    r[::5] = np.nan                              # NaN ranges: ignored with a warning
    send(r, t + 0.25)
    send(r[:900], t + 0.275, answer=False)       # 900 ranges for 1081 angles: dropped
    # a stamp before the last while the clock goes on (wall clock here): out of order or a
    # copy, dropped (only a clock that goes back too, a bag looping, resets the matcher)
    send(cast((0.0, 0, 0), room()), t - 50.0, answer=False)
    # a malformed copy of the next scan, with its stamp, comes first (range limits that
    # drop every return): dropped before its stamp is taken, so the real one is matched
    bad = _scan(cast((0.11, 0, 0), room()), t + 0.3)
    bad.range_min = float('nan')
    pub.publish(bad)
    send(cast((0.11, 0, 0), room()), t + 0.3)    # and it goes on where it was
    if matcher.poll() is not None:
        pytest.fail('scan_matcher died: ' + output(matcher)[-3000:])
    # the scans are taken in order by one callback: the answer at t + 0.3 is the evidence
    # that the two before it were processed
    assert not answered(t + 0.275)               # the mismatched scan produced nothing
    assert not answered(t - 50.0)                # nor the one from the past
    assert abs(answered(t + 0.225)[0][1] - 0.09) < 0.005
    assert abs(answered(t + 0.25)[0][1] - 0.10) < 0.005      # the NaN scan still matched
    assert len(answered(t + 0.3)) == 1 and abs(answered(t + 0.3)[0][1] - 0.11) < 0.005
    # the last matched pose is kept where a respawned node starts from (10 Hz here): the
    # pose at t + 0.2 or t + 0.3 (x 0.09-0.11), z the initial 1 m, yaw 0
    def kept():
        return rospy.get_param('/sm_test/scan_matcher/initial_pose')
    assert wait_for(lambda: kept()[0] > 0.08, 5), kept()
    assert kept()[0] < 0.115 and abs(kept()[1]) < 0.005 and abs(kept()[2] - 1.0) < 0.01 and \
        abs(kept()[3]) < 0.01, kept()
    from std_msgs.msg import Bool
    oks = []
    ok_sub = rospy.Subscriber('/sm_test/localization_ok', Bool, lambda m: oks.append(m.data),
                              queue_size=10)
    assert wait_for(lambda: oks == [True], 10), oks            # latched
    rospy.set_param('/sm_test/scan_matcher/initial_pose', [9.0, 9.0, 9.0, 0.0])
    out = stop(matcher)
    assert 'NaN ranges' in out and 'scan dropped' in out and 'not after the last' in out, out
    assert 'scan range limits [nan, 30.0] are not a range' in out, out
    # going down it says so (the follower brakes at once) and keeps its last pose and map
    assert wait_for(lambda: oks[-1:] == [False], 5), oks
    assert abs(kept()[0] - 0.11) < 0.005, kept()                # the last matched, at once
    saved = rospy.get_param('/sm_test/scan_matcher/saved_map')
    assert len(saved) >= 4 * 200 and len(saved) % 4 == 0, len(saved)
    ok_sub.unregister()


@pytest.fixture
def imu_matcher(master, ros_node):
    yield from _run_matcher(master, '/sm_imu')


def test_a_scan_waits_for_the_imu_and_is_levelled_at_its_own_stamp(imu_matcher):
    """The IMU message after a scan's stamp may come after the scan: the scan waits for
    it, and its roll is interpolated at its stamp (not the latest sample's)."""
    import rospy
    import tf2_ros
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import Imu, LaserScan
    from vision_tracking import conversions as conv
    from vision_tracking.geometry import matrix_to_rpy, quat_to_matrix, rpy_to_quat
    br = tf2_ros.StaticTransformBroadcaster()
    br.sendTransform(conv.transform_msg('sm_imu/base_link', 'sm_imu/laser0_frame',
                                        rospy.Time(0), [0, 0, 0], [0, 0, 0, 1]))
    rolls = []
    sub = rospy.Subscriber('/sm_imu/slam_out_pose', PoseStamped, lambda m: rolls.append(
        (m.header.stamp.to_sec(), matrix_to_rpy(quat_to_matrix(
            [m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z,
             m.pose.orientation.w]))[0])), queue_size=100)
    scan_pub = rospy.Publisher('/sm_imu/scan', LaserScan, queue_size=100)
    imu_pub = rospy.Publisher('/sm_imu/raw_imu', Imu, queue_size=100)
    assert wait_for(lambda: scan_pub.get_num_connections() > 0 and sub.get_num_connections() > 0
                    and imu_pub.get_num_connections() > 0, 30)

    def imu(stamp, roll):
        m = Imu()
        m.header.stamp = rospy.Time.from_sec(stamp)
        m.header.frame_id = 'sm_imu/base_link'
        q = rpy_to_quat(roll, 0.0, 0.0)
        m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = q
        m.orientation_covariance[0] = 1e-4
        imu_pub.publish(m)

    ranges = cast((0.0, 0, 0), room())

    def scan(stamp):
        m = _scan(ranges, stamp)
        m.header.frame_id = 'sm_imu/laser0_frame'
        scan_pub.publish(m)
    # first a scan the IMU covers, resent until the node (its tf, its IMU) answers
    assert wait_for(lambda: rolls or (imu(9.0, 0.0), imu(9.1, 0.0), scan(9.05)), 15, 0.3)

    def at_10():
        return [r for r in rolls if abs(r[0] - 10.0) < 1e-6]
    imu(9.99, 0.0)
    scan(10.0)
    # a malformed copy of the next sample, with its stamp, first (a zero quaternion):
    # dropped before its stamp is taken, so the real one is not "not after the last"
    bad = Imu()
    bad.header.stamp = rospy.Time.from_sec(10.01)
    imu_pub.publish(bad)
    imu(10.01, 0.02)
    assert wait_for(at_10, 10)
    assert len(at_10()) == 1
    # the evidence that the scan waited for the IMU sample after its stamp: its roll is
    # the one halfway between 9.99 and 10.01 (matched at once it would have had 0.0, the
    # latest attitude then)
    assert at_10()[0][1] == pytest.approx(0.01, abs=1e-4)
    # the IMU stops: a scan 0.14 s after its last sample is not matched (the pose held,
    # localization lost) once sync_depth scans wait
    for k in range(3):
        scan(10.15 + 0.025 * k)
    assert wait_for(lambda: [r for r in rolls if abs(r[0] - 10.15) < 1e-6], 10)
    out = stop(imu_matcher)
    assert 'no IMU attitude within 0.10 s of the scan (the nearest 0.14 s away)' in out, out
    assert 'IMU sample dropped: IMU orientation quaternion is not unit (norm 0)' in out, out
    assert 'localization lost' in out, out


@pytest.fixture
def odom_matcher(master, ros_node):
    yield from node_process(master, 'scan_matcher', '__ns:=/sm_odom',
                            '_initial_pose:=[0, 0, 1, 0]', '_map_frame:=sm_odom/map',
                            '_odom_frame:=sm_odom/odom', '_imu_required:=false', *OPEN_GATE)


def test_with_an_odom_frame_it_publishes_map_to_odom_and_the_chain_is_the_pose(odom_matcher):
    """REP-105: map -> odom (the scan matcher) and odom -> base_link (an odometry) compose
    to the scan matcher's pose; map -> base_link itself is published by no one."""
    import rospy
    import tf2_ros
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import LaserScan
    from tf2_msgs.msg import TFMessage
    from vision_tracking import conversions as conv
    from vision_tracking.geometry import rpy_to_quat
    br = tf2_ros.StaticTransformBroadcaster()
    br.sendTransform([
        conv.transform_msg('sm_odom/base_link', 'sm_odom/laser0_frame', rospy.Time(0),
                           [0, 0, 0], [0, 0, 0, 1]),
        # the odometry's drift: 0.3 m, 0.2 m and 0.1 rad off
        conv.transform_msg('sm_odom/odom', 'sm_odom/base_link', rospy.Time(0),
                           [0.3, -0.2, 1.0], rpy_to_quat(0, 0, 0.1))])
    buf = tf2_ros.Buffer()
    tf2_ros.TransformListener(buf)
    children = {}
    tf_sub = rospy.Subscriber('/tf', TFMessage, lambda m: [children.setdefault(
        t.child_frame_id, t.header.frame_id) for t in m.transforms], queue_size=100)
    poses = {}
    sub = rospy.Subscriber('/sm_odom/slam_out_pose', PoseStamped, lambda m: poses.update(
        {round(m.header.stamp.to_sec(), 6): m.pose}), queue_size=100)
    pub = rospy.Publisher('/sm_odom/scan', LaserScan, queue_size=100)
    assert wait_for(lambda: pub.get_num_connections() > 0 and sub.get_num_connections() > 0
                    and tf_sub.get_num_connections() > 0, 30)

    def scan(x, stamp):
        m = _scan(cast((x, 0, 0), room()), stamp)
        m.header.frame_id = 'sm_odom/laser0_frame'
        pub.publish(m)
    t = 200.0
    assert wait_for(lambda: poses or scan(0.0, t), 15, 0.3)
    for k in range(1, 6):
        scan(0.02 * k, t + 0.025 * k)
        assert wait_for(lambda: round(t + 0.025 * k, 6) in poses, 10)
    stamp = round(t + 0.125, 6)
    got = wait_for(lambda: buf.can_transform('sm_odom/map', 'sm_odom/base_link',
                                             rospy.Time.from_sec(stamp)), 10)
    assert got, 'no map -> base_link through odom'
    tr = buf.lookup_transform('sm_odom/map', 'sm_odom/base_link', rospy.Time.from_sec(stamp))
    p = poses[stamp]
    assert abs(tr.transform.translation.x - p.position.x) < 1e-6
    assert abs(tr.transform.translation.y - p.position.y) < 1e-6
    assert abs(tr.transform.translation.z - p.position.z) < 1e-6
    assert abs(p.position.x - 0.1) < 0.005
    q = tr.transform.rotation
    assert abs(abs(q.w * p.orientation.w + q.x * p.orientation.x + q.y * p.orientation.y +
                   q.z * p.orientation.z) - 1.0) < 1e-6
    assert children.get('sm_odom/odom') == 'sm_odom/map'
    assert 'sm_odom/base_link' not in children      # only through odom
