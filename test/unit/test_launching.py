"""vision_tracking.launching: the one way tests, bench, soak and sweeps run roslaunch."""
import subprocess

from vision_tracking import launching


def test_command_a_package_s_launch_file_or_a_path_with_args():
    assert launching.command('demo.launch', 11311, ['mode:=live']) == \
        ['roslaunch', '-p', '11311', 'vision_tracking', 'demo.launch', 'mode:=live']
    assert launching.command('/tmp/x.launch', 5, ()) == ['roslaunch', '-p', '5', '/tmp/x.launch']


def test_master_env_and_the_port_taken():
    env = launching.master_env(1234, {'A': '1', 'ROS_MASTER_URI': 'http://x:1'}, ROS_HOME='/h')
    assert env == {'A': '1', 'ROS_MASTER_URI': 'http://127.0.0.1:1234', 'ROS_HOME': '/h'}
    assert launching.port_taken('... socket.error: [Errno 98] Address already in use\n')
    assert not launching.port_taken('started roslaunch server')
    assert 1024 <= launching.free_port() <= 65535


def test_a_run_on_a_taken_port_is_tried_again(monkeypatch):
    calls = []

    def fake_run(cmd, env, **kw):
        calls.append((cmd[2], env['ROS_MASTER_URI']))
        out = 'Address already in use' if len(calls) < 3 else 'done'
        return subprocess.CompletedProcess(cmd, 0, stdout=out)
    ports = iter([40001, 40002, 40003, 40004])
    monkeypatch.setattr(launching, 'free_port', lambda: next(ports))
    monkeypatch.setattr(launching.subprocess, 'run', fake_run)
    proc = launching.run('demo.launch', ['a:=1'], env={})
    assert proc.stdout == 'done' and proc.port == 40003
    assert calls == [(str(p), 'http://127.0.0.1:%d' % p) for p in (40001, 40002, 40003)]
    calls.clear()
    ports = iter([40005, 40006])
    monkeypatch.setattr(launching, 'free_port', lambda: next(ports))
    assert launching.run('demo.launch', env={}, tries=2).port == 40006   # gives up after 2
