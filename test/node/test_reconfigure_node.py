"""dynamic_reconfigure on the live follower and the detector: a gain changed while the
node runs is used at once (the follower's command follows it), a value the schema refuses
is clamped to the schema's range (dynamic_reconfigure's way) or, when the schema still
refuses it, leaves the old one; the detector's level and area window can be set (wall
clock here)."""
import pytest

from conftest import feed_follower, node_process, output, wait_for


@pytest.fixture
def follower(master, ros_node):
    # a plain proportional loop: no braking limit, no rate limit, no lag compensation
    yield from node_process(master, 'trajectory_follower', '__ns:=/rc_test', '_mode:=live',
                            '_live/approach_accel:=0.0', '_live/max_accel:=0.0',
                            '_live/vehicle_lag:=0.0', '_live/kd:=0.0', '_live/kp:=3.0')


def test_a_live_gain_changed_by_dynamic_reconfigure_is_used(follower):
    import rospy
    from dynamic_reconfigure.client import Client
    from geometry_msgs.msg import PointStamped, Twist
    from tf2_msgs.msg import TFMessage
    cmds = []
    sub = rospy.Subscriber('/rc_test/cmd_vel', Twist, lambda m: cmds.append(m.linear.x),
                           queue_size=100)
    pose = rospy.Publisher('/tf', TFMessage, queue_size=10)
    target = rospy.Publisher('/rc_test/target_position', PointStamped, queue_size=10)

    def feed():
        # 0.2 m ahead, still
        return feed_follower(pose, target, 0.2, base='rc_test/base_link')
    assert wait_for(lambda: pose.get_num_connections() and target.get_num_connections() and
                    sub.get_num_connections(), 30)
    # kp 3 on 0.2 m: 0.6 m/s
    assert wait_for(lambda: feed() or (len(cmds) > 5 and abs(cmds[-1] - 0.6) < 0.03), 15,
                    0.05), cmds[-5:]
    client = Client('/rc_test/trajectory_follower', timeout=20)
    assert client.get_configuration()['live/kp'] == pytest.approx(3.0)
    got = client.update_configuration({'live/kp': 1.0})
    assert got['live/kp'] == pytest.approx(1.0)
    assert wait_for(lambda: feed() or abs(cmds[-1] - 0.2) < 0.03, 10, 0.05), cmds[-5:]
    # out of range: dynamic_reconfigure clamps to the schema's bounds (kp >= 0) ...
    assert client.update_configuration({'live/kp': -2.0})['live/kp'] == 0.0
    assert wait_for(lambda: feed() or abs(cmds[-1]) < 0.01, 10, 0.05), cmds[-5:]
    client.update_configuration({'live/kp': 1.0})
    # ... and a value the schema still refuses (max_speed must be > 0: -1 clamps to 0)
    # leaves the old one, which is used
    got = client.update_configuration({'live/max_speed': -1.0})
    assert got['live/max_speed'] == pytest.approx(1.5)
    assert wait_for(lambda: feed() or abs(cmds[-1] - 0.2) < 0.03, 10, 0.05), cmds[-5:]
    assert rospy.get_param('/rc_test/trajectory_follower/live/kp') == pytest.approx(1.0)
    assert follower.poll() is None
    sub.unregister()


@pytest.fixture
def old_names(master, ros_node):
    yield from node_process(master, 'trajectory_follower', '__ns:=/rc_old', '_mode:=live',
                            '_live_kp:=2.5', '_live_target_noise:=0.02')


def test_the_old_flat_names_are_taken_with_a_warning_naming_the_new(old_names):
    from dynamic_reconfigure.client import Client
    client = Client('/rc_old/trajectory_follower', timeout=20)
    assert client.get_configuration()['live/kp'] == pytest.approx(2.5)
    text = output(old_names)
    for old, new in (('live_kp', 'live/kp'), ('live_target_noise', 'live/target/noise')):
        assert '~%s is deprecated: it is now ~%s' % (old, new) in text, text
    assert old_names.poll() is None


@pytest.fixture
def detector(master, ros_node):
    yield from node_process(master, 'target_detector', '__ns:=/rcd_test')


def test_the_detector_level_and_area_window_can_be_reconfigured(detector):
    from dynamic_reconfigure.client import Client
    client = Client('/rcd_test/target_detector', timeout=20)
    assert client.update_configuration({'level': 0.4})['level'] == pytest.approx(0.4)
    # area_max below area_min cannot hold: refused as a whole
    c = client.get_configuration()
    got = client.update_configuration({'area_max': c['area_min'] - 1})
    assert got['area_max'] == c['area_max']
    assert detector.poll() is None
