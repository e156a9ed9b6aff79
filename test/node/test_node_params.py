"""A bad parameter stops sim_bridge at start with a message naming it.

Runs the real node against a private rosmaster on a free port (no roslaunch)."""
import os
import socket
import subprocess
import sys
import time

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


def _free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


@pytest.fixture(scope='module')
def master():
    port = _free_port()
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
    yield env
    proc.terminate()
    proc.wait(10)


@pytest.mark.parametrize('arg, name', [
    ('_camera/rate:=-5.0', '~camera/rate'),
    ('_tracker/sensors:=[camera, radar]', "'radar'"),
    ('_world_file:=/no/such/world.yaml', '~world_file'),
    ('_max_rtf:=-1', '~max_rtf'),
])
def test_sim_bridge_stops_on_bad_parameter(master, arg, name):
    cmd = [sys.executable, os.path.join(ROOT, 'scripts', 'sim_bridge'), arg,
           '__name:=sim_bridge_%d' % _free_port()]
    proc = subprocess.run(cmd, env=master, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=60, text=True)
    assert proc.returncode != 0
    assert name in proc.stdout, proc.stdout
    assert 'bad parameter' in proc.stdout
