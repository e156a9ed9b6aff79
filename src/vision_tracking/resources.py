"""Where the package's data files are (config/, worlds, rviz/): its share directory.

rospkg finds it in the source, devel and install spaces alike (``__file__`` would point
into dist-packages once installed). Without a ROS package path (a plain checkout), the
checkout that holds this module.
"""
import os

PACKAGE = 'vision_tracking'


def package_dir():
    """The package's directory: $(find vision_tracking)."""
    try:
        import rospkg
        return rospkg.RosPack().get_path(PACKAGE)
    except Exception:  # rospkg missing, or no ROS_PACKAGE_PATH: a plain checkout
        here = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
        if os.path.isfile(os.path.join(here, 'package.xml')):
            return here
        raise


def data_path(*parts):
    """A data file of the package, e.g. ``data_path('config', 'paper.yaml')``."""
    return os.path.join(package_dir(), *parts)
