"""trajectory_follower as a node: its watchdog brakes when the poses stop, /diagnostics
says so and counts a dropped pose, and its services stop, start and reset it
(std_srvs/Trigger). The pose comes from tf (map -> fw_test/base_link, as any pose source
would publish it). Wall clock here (no /clock)."""
import pytest

from conftest import feed_follower, node_process, stop, tf_pose, wait_for
from vision_tracking.control.states import FollowerState as S


@pytest.fixture
def follower(master, ros_node):
    yield from node_process(master, 'trajectory_follower', '__ns:=/fw_test', '_mode:=live',
                            '_pose_timeout:=0.3', '_diagnostic_period:=0.2')


def test_watchdog_and_services(follower):
    import rospy
    from geometry_msgs.msg import PointStamped, Twist
    from tf2_msgs.msg import TFMessage
    from std_msgs.msg import String
    from std_srvs.srv import Trigger
    from diagnostic_msgs.msg import DiagnosticArray
    states, cmds, diags = [], [], []

    def on_diag(m):
        for st in m.status:
            if st.name == 'fw_test/trajectory_follower: inputs':
                diags.append((st.level, st.message, {v.key: v.value for v in st.values}))
    subs = [rospy.Subscriber('/fw_test/trajectory_follower/state', String,
                             lambda m: states.append(m.data), queue_size=20),
            rospy.Subscriber('/diagnostics', DiagnosticArray, on_diag, queue_size=20),
            rospy.Subscriber('/fw_test/cmd_vel', Twist, lambda m: cmds.append(m.linear.x),
                             queue_size=100)]
    pose = rospy.Publisher('/tf', TFMessage, queue_size=10)
    target = rospy.Publisher('/fw_test/target_position', PointStamped, queue_size=10)

    def feed(poses=True):
        return feed_follower(pose, target, 1.0, poses)
    assert wait_for(lambda: pose.get_num_connections() and target.get_num_connections() and
                    all(s.get_num_connections() for s in subs), 30)
    # a target 1 m ahead: the follower flies toward it
    assert wait_for(lambda: feed() or (cmds and cmds[-1] > 0.2 and states[-1] == S.LIVE), 15,
                    0.05), (states, cmds[-5:])
    assert wait_for(lambda: feed() or (diags and diags[-1][0] == 0), 5, 0.05), diags[-3:]
    # the poses stop (the scan matcher died): holding, zero command; /diagnostics names it
    assert wait_for(lambda: feed(poses=False) or (states[-1] == S.HOLDING and cmds[-1] == 0.0),
                    5, 0.05), (states, cmds[-5:])
    stale = 'stale: tf map -> fw_test/base_link'
    assert wait_for(lambda: feed(poses=False) or (diags and diags[-1][0] == 1 and
                                                   diags[-1][1] == stale),
                    5, 0.05), diags[-3:]
    # a pose that cannot be true is dropped and counted
    pose.publish(tf_pose(rospy.Time.now(), 'fw_test/base_link', z=float('nan')))
    # back: live again; then the services
    assert wait_for(lambda: feed() or states[-1] == S.LIVE, 5, 0.05)
    assert wait_for(lambda: feed() or (diags and diags[-1][0] == 0 and
                                       int(diags[-1][2]['rejected messages']) >= 1), 5,
                    0.05), diags[-3:]
    call = {n: rospy.ServiceProxy('/fw_test/trajectory_follower/' + n, Trigger)
            for n in ('stop', 'start', 'reset')}
    for n in call.values():
        n.wait_for_service(10)
    r = call['stop']()
    assert r.success and 'stopped' in r.message
    assert wait_for(lambda: feed() or states[-1] == S.STOPPED, 5, 0.05)
    assert call['start']().success
    assert wait_for(lambda: feed() or states[-1] == S.LIVE, 5, 0.05)
    assert call['reset']().success and follower.poll() is None
    out = stop(follower)
    assert 'holding (pose' in out, out


def test_the_geofence_comes_from_a_world_file(master, ros_node, tmp_path):
    """~world_file: the geofence is its outer walls' inside, ~geofence_margin in; a world
    file that is not there stops the node at start with a message naming ~world_file."""
    import subprocess
    from conftest import node_cmd
    world = tmp_path / 'room.yaml'
    wall = "{name: %s, center: [%g, %g, 1.5], size: [%g, %g, 3.0]}"
    world.write_text('boxes:\n' + ''.join('- %s\n' % w for w in (
        wall % ('w', -2.1, 0, 0.2, 6.0), wall % ('e', 3.1, 0, 0.2, 6.0),
        wall % ('s', 0.5, -3.1, 5.4, 0.2), wall % ('n', 0.5, 3.1, 5.4, 0.2))))
    proc = subprocess.Popen(node_cmd('trajectory_follower', '__ns:=/fence_test',
                                     '_world_file:=%s' % world, '_geofence_margin:=0.5'),
                            env=master, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    try:
        lines = []
        assert wait_for(lambda: lines.append(proc.stdout.readline()) or
                        'geofence' in lines[-1], 30), lines
        assert 'geofence -1.50, -2.50, 2.50, 2.50 from %s' % world in lines[-1], lines[-1]
    finally:
        # killed, not terminated: a SIGTERM this early (its start-up still logging) can
        # deadlock rospy (its signal handler waits for the XML-RPC lock the log call holds)
        proc.kill()
        proc.communicate(timeout=10)
    out = subprocess.run(node_cmd('trajectory_follower', '__ns:=/fence_test2',
                                  '_world_file:=/nonexistent/world.yaml'), env=master,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and '~world_file' in out.stdout + out.stderr
