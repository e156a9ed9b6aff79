"""The package installs: `make install PREFIX=DIR`, then from another directory, with only
DIR/setup.bash sourced (a clean environment), demo.launch runs and writes its metrics."""
import json
import os
import subprocess

from conftest import built_by_make
from vision_tracking import launching

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
CLEAN = {'HOME': os.environ.get('HOME', '/root'), 'PATH': '/usr/bin:/bin'}


@built_by_make
def test_install_space_runs_the_demo(tmp_path):
    prefix = tmp_path / 'install'
    # (errors='replace': a log line may carry bytes that are not UTF-8)
    r = subprocess.run(['make', '-C', ROOT, 'install', 'PREFIX=%s' % prefix], env=CLEAN,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       errors='replace', timeout=900)
    assert r.returncode == 0, r.stdout[-3000:]
    assert (prefix / 'share' / 'vision_tracking' / 'config' / 'worlds' / 'indoor.yaml').exists()
    out = tmp_path / 'run'
    port = launching.free_port()      # for this master (roslaunch binds it itself)
    script = ('source %s/setup.bash && cd / && roslaunch -p %d vision_tracking demo.launch '
              'mode:=live max_duration:=40 output_dir:=%s' % (prefix, port, out))
    r = subprocess.run(['bash', '-c', script], env=dict(CLEAN, ROS_HOME=str(tmp_path / 'ros')),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       errors='replace', timeout=600, cwd='/')
    assert (out / 'metrics.json').exists(), r.stdout[-3000:]
    m = json.load(open(out / 'metrics.json'))
    # the installed nodes ran: the target was seen and localized, the tracker localized
    assert m['target_detections'] > 100 and m['slam_ate_m'] < 0.05, m
