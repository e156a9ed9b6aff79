"""ROS 1 has no authentication: with ./env.sh's defaults the master and the nodes listen on
loopback only, so nothing on the network can reach them."""
import os
import subprocess

import psutil

from conftest import ROOT, built_by_make, free_port, node_cmd, wait_for


def listening(pid):
    """The (address, port) of every TCP socket ``pid`` listens on."""
    return [c.laddr for c in psutil.Process(pid).connections(kind='inet')
            if c.status == psutil.CONN_LISTEN]


@built_by_make
def test_env_sh_binds_the_master_and_the_nodes_to_loopback():
    out = subprocess.run([os.path.join(ROOT, 'env.sh'), 'bash', '-c',
                          'echo "$ROS_IP|$ROS_HOSTNAME|$ROS_MASTER_URI"'],
                         env={k: v for k, v in os.environ.items()
                              if k not in ('ROS_IP', 'ROS_HOSTNAME', 'ROS_MASTER_URI')},
                         capture_output=True, text=True, check=True).stdout.strip()
    assert out == '127.0.0.1||http://127.0.0.1:11311', out
    # a caller's choice is kept (how to open it to a trusted network)
    kept = subprocess.run([os.path.join(ROOT, 'env.sh'), 'bash', '-c', 'echo "$ROS_IP"'],
                          env=dict(os.environ, ROS_IP='192.0.2.7'), capture_output=True,
                          text=True, check=True).stdout.strip()
    assert kept == '192.0.2.7'

    port = free_port()
    env = dict(os.environ, ROS_IP='127.0.0.1', ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    env.pop('ROS_HOSTNAME', None)
    master = subprocess.Popen(['rosmaster', '--core', '-p', str(port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    node = None
    try:
        assert wait_for(lambda: listening(master.pid), 20, 0.1), 'the master never listened'
        node = subprocess.Popen(node_cmd('ground_truth_path', '__ns:=/sec_test'), env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        # a rospy node listens twice: its XML-RPC API and its TCPROS server
        assert wait_for(lambda: len(listening(node.pid)) >= 2, 20, 0.1), \
            'the node never listened'
        for who, pid in (('rosmaster', master.pid), ('ground_truth_path', node.pid)):
            addrs = listening(pid)
            assert addrs and all(a.ip == '127.0.0.1' for a in addrs), (who, addrs)
    finally:
        for p in (node, master):
            if p is not None:
                # killed if a SIGTERM is not enough: one this early (rospy still starting)
                # can deadlock it (seen under two side-by-side make test runs)
                p.terminate()
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait(10)
