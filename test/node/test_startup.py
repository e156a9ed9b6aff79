"""The simulator's start-up handshake (#38): demo.launch with two more nodes of this test's
own, and no other edit, starts, and neither misses the start: one says when it is ready
(as this package's nodes do) and subscribes only 3 s after it started, the other does not
say it (another package's node) and is waited for until it has registered its topics."""
import json
import textwrap
from vision_tracking import launching


LAUNCH = textwrap.dedent('''\
    <launch>
      <include file="$(find vision_tracking)/launch/demo.launch">
        <arg name="max_duration" value="3"/>
        <arg name="output_dir" value="{out}/run"/>
      </include>
      <node pkg="vision_tracking" type="late_listener.py" name="late_listener">
        <param name="handshake" value="true"/>
        <param name="delay" value="3.0"/>
        <param name="out" value="{out}/handshake.json"/>
      </node>
      <node pkg="vision_tracking" type="late_listener.py" name="plain_listener"
            ns="other">
        <param name="out" value="{out}/plain.json"/>
      </node>
    </launch>
    ''')


def test_demo_with_two_more_nodes_starts_and_neither_misses_the_start(tmp_path):
    launch = tmp_path / 'extra.launch'
    launch.write_text(LAUNCH.format(out=tmp_path))
    log = launching.run(str(launch), timeout=300).stdout
    for name in ('handshake', 'plain'):
        path = tmp_path / ('%s.json' % name)
        assert path.exists(), (name, log[-3000:])
        first = json.loads(path.read_text())
        # ground truth at 100 Hz, the camera at 10 Hz from t = 0: the first of each
        assert first['ground_truth'] <= 0.0101, (name, first)
        assert first['image'] <= 0.101, (name, first)
    assert 'sim_bridge: all nodes are up (10, 0 of them named)' in log, log[-3000:]
    assert 'starting although' not in log, log[-3000:]
