"""What a node imports at its start, not in the middle of a run: loading cv2 takes 0.5-1.7 s
and holds the interpreter, so a node that imported it at its first use froze there (the
scan matcher 2 s into every run, at its grid's first cast: its IMU samples were lost and
it relocalized; CHANGELOG.rst)."""
import subprocess
import sys

import pytest


@pytest.mark.needs_tf2
@pytest.mark.parametrize('node', ['scan_matcher', 'target_localizer', 'target_detector'])
def test_a_node_that_uses_cv2_loads_it_at_its_start(node):
    code = ('import sys; import vision_tracking.nodes.%s; '
            "print('cv2' in sys.modules)" % node)
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip().splitlines()[-1] == 'True', (node, out.stdout, out.stderr[-500:])
