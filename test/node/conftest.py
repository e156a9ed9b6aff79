"""A private rosmaster per test module, and helpers to run nodes against it."""
import os
import socket
import subprocess
import sys
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


@pytest.fixture(scope='session')
def master():
    """Environment (dict) whose ROS_MASTER_URI points at a fresh rosmaster (one per test
    session: rospy can join only one master, once, per process)."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    proc = subprocess.Popen(['rosmaster', '--core', '-p', str(port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 20
    while time.time() < deadline:
        try:
            socket.create_connection(('127.0.0.1', port), timeout=0.5).close()
            break
        except OSError:
            time.sleep(0.1)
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
    """Command line that runs scripts/<script> with ``args``."""
    return [sys.executable, os.path.join(ROOT, 'scripts', script)] + list(args)


@pytest.fixture(scope='session')
def ros_node(master):
    """This test process as a rospy node (init_node once per process)."""
    import rospy
    rospy.init_node('vision_tracking_node_tests', anonymous=True, disable_signals=True)
    return rospy
