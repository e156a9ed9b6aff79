"""rviz_namespaces: rviz with rviz/tracking.rviz's displays for each tracker namespace given.

  rosrun vision_tracking rviz_namespaces NS [NS ...] [-- rviz args]

Writes the config (vision_tracking.rviz_config.for_namespaces) to $ROS_HOME (or /tmp) and
runs rviz on it in this process's place.
"""
import os
import sys
import tempfile

import yaml

from vision_tracking import resources
from vision_tracking.rviz_config import for_namespaces


def main(argv=None):
    args = [a for a in (sys.argv[1:] if argv is None else argv) if not a.startswith('__')]
    rest = []
    if '--' in args:
        args, rest = args[:args.index('--')], args[args.index('--') + 1:]
    if not args:
        sys.exit('usage: rviz_namespaces NS [NS ...] [-- rviz args]')
    with open(resources.data_path('rviz', 'tracking.rviz')) as f:
        config = for_namespaces(yaml.safe_load(f), args)
    folder = os.environ.get('ROS_HOME') or tempfile.gettempdir()
    out = os.path.join(folder, 'vision_tracking_%s.rviz' % '_'.join(a.strip('/') for a in args))
    with open(out, 'w') as f:
        yaml.safe_dump(config, f, default_flow_style=False)
    ros_args = [a for a in sys.argv[1:] if a.startswith('__')] if argv is None else []
    os.execvp('rosrun', ['rosrun', 'rviz', 'rviz', '-d', out] + rest + ros_args)
