"""A private rosmaster per test module, and helpers to run nodes against it."""
import os
import subprocess
import sys
import tempfile
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
#: tests of the checkout's make path (env.sh, make install): skipped in a catkin workspace
#: of the ROS user's own (catkin_make run_tests), where no `make build` made .build/
built_by_make = pytest.mark.skipif(
    not os.path.exists(os.path.join(ROOT, '.build', 'ws', 'devel', 'setup.bash')),
    reason="the make path's own test (./env.sh, make install): this checkout was not "
           "built by make build")


#: node args that open the stamp gate (~max_stamp_age, ~max_stamp_lead): for tests that
#: stamp their messages freely, as recorded data is (the gate has its own tests)
OPEN_GATE = ('_max_stamp_age:=1e12', '_max_stamp_lead:=1e12')


from vision_tracking.launching import free_port  # noqa: E402,F401 (the tests' one)


def wait_for(condition, timeout, step=0.05):
    """Poll ``condition()`` until it is true or ``timeout`` s (wall) pass; its last value."""
    deadline = time.time() + timeout
    value = condition()
    while not value and time.time() < deadline:
        time.sleep(step)
        value = condition()
    return value


def _start_master(env, port):
    """rosmaster on ``port``: the process once it answers, or None (port taken, died)."""
    proc = subprocess.Popen(['rosmaster', '--core', '-p', str(port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    from xmlrpc.client import ServerProxy

    def up():
        if proc.poll() is not None:
            return 'died'
        try:
            ServerProxy('http://127.0.0.1:%d' % port).getPid('/probe')
            return 'up'
        except OSError:
            return None
    if wait_for(up, 20, 0.1) == 'up':
        return proc
    proc.kill()
    return None


@pytest.fixture(scope='session')
def master():
    """Environment (dict) whose ROS_MASTER_URI points at a fresh rosmaster (one per test
    session: rospy can join only one master, once, per process). The master binds its
    port itself; a port taken meanwhile is retried with another."""
    for _ in range(5):
        port = free_port()
        env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
        proc = _start_master(env, port)
        if proc is not None:
            break
    else:
        pytest.fail('no rosmaster could be started')
    old = os.environ.get('ROS_MASTER_URI')
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    yield env
    if old is None:
        os.environ.pop('ROS_MASTER_URI', None)
    else:
        os.environ['ROS_MASTER_URI'] = old
    proc.terminate()
    proc.wait(10)


def node_cmd(script, *args):
    """Command line that runs scripts/<script> with ``args``, its output unbuffered (-u):
    a test that reads what a running node logs must not wait for a block of it (a
    shell with PYTHONUNBUFFERED set hid that: without it a pipe's reader waited forever)."""
    return [sys.executable, '-u', os.path.join(ROOT, 'scripts', script)] + list(args)


def node_process(env, script, *args):
    """A fixture body: the node scripts/<script> with ``args`` running against the master
    of ``env`` (yielded: its Popen, its output in the file ``proc.log``: a pipe nobody reads
    would block the node once full), stopped afterwards."""
    log = tempfile.NamedTemporaryFile('w', prefix='%s-' % script, suffix='.log', delete=False)
    with log:
        proc = subprocess.Popen(node_cmd(script, *args), env=env, stdout=log,
                                stderr=subprocess.STDOUT)
    proc.log = log.name
    yield proc
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
    os.unlink(log.name)


def output(proc):
    """What a :func:`node_process` node has written so far (stdout and stderr)."""
    with open(proc.log) as f:
        return f.read()


def stop(proc, timeout=10):
    """Terminate a :func:`node_process` node, wait for it (``timeout`` s, then kill) and
    return its whole output."""
    proc.terminate()
    try:
        proc.wait(timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout)
    return output(proc)


@pytest.fixture(scope='session')
def ros_node(master):
    """This test process as a rospy node (init_node once per process)."""
    import rospy
    rospy.init_node('vision_tracking_node_tests', anonymous=True, disable_signals=True)
    return rospy


def tf_pose(stamp, child, z=2.5, parent='map'):
    """A /tf message (tf2_msgs/TFMessage): ``parent`` -> ``child`` at (0, 0, ``z``), level."""
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.z, t.transform.rotation.w = z, 1.0
    return TFMessage([t])


def feed_follower(tf_pub, target_pub, target_x, poses=True, base='fw_test/base_link'):
    """Publish, stamped now in map, a tracker pose at the origin 2.5 m up on /tf (``base``
    its frame; unless not ``poses``) and a target position ``target_x`` m ahead at 0.3 m;
    returns False (for wait_for conditions: ``feed() or condition``)."""
    import rospy
    from geometry_msgs.msg import PointStamped
    now = rospy.Time.now()
    if poses:
        tf_pub.publish(tf_pose(now, base))
    t = PointStamped()
    t.header.stamp, t.header.frame_id = now, 'map'
    t.point.x, t.point.z = target_x, 0.3
    target_pub.publish(t)
    return False
