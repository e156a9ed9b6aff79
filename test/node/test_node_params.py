"""A bad parameter stops sim_bridge at start with a message naming it.

Runs the real node against a private rosmaster on a free port (no roslaunch)."""
import subprocess

import pytest

from conftest import free_port, node_cmd


@pytest.mark.parametrize('arg, name', [
    ('_camera/rate:=-5.0', '~camera/rate'),
    ('_tracker/sensors:=[camera, radar]', "'radar'"),
    ('_world_file:=/no/such/world.yaml', '~world_file'),
    ('_max_rtf:=-1', '~max_rtf'),
])
def test_sim_bridge_stops_on_bad_parameter(master, arg, name):
    cmd = node_cmd('sim_bridge', arg, '__name:=sim_bridge_%d' % free_port())
    proc = subprocess.run(cmd, env=master, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=60, text=True)
    assert proc.returncode != 0
    assert name in proc.stdout, proc.stdout
    assert 'bad parameter' in proc.stdout


@pytest.mark.parametrize('script, arg, name', [
    ('target_detector', '_level:=1.7', '~level'),
    ('target_detector', '_connectivity:=6', '~connectivity'),
    ('target_detector', '_colour:=red', '~colour'),
    ('target_localizer', '_transform:=affine', '~transform'),
    ('target_driver', '_path:=spiral', '~path'),
    ('target_driver', '_speed:=-1', '~speed'),
    ('replay_player', '_bag:=/nonexistent/run.bag', '~bag'),
    ('replay_player', '_max_hold:=0', '~max_hold'),
])
def test_nodes_stop_on_bad_parameter(master, script, arg, name):
    proc = subprocess.run(node_cmd(script, arg, '__name:=%s_%d' % (script, free_port())),
                          env=master, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=60, text=True)
    assert proc.returncode != 0
    assert name in proc.stdout and 'bad parameter' in proc.stdout, proc.stdout
