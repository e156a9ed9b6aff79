from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=['vision_tracking', 'vision_tracking.control', 'vision_tracking.estimation',
              'vision_tracking.evaluation', 'vision_tracking.perception',
              'vision_tracking.sim', 'vision_tracking.nodes', 'vision_tracking.ros',
              'vision_tracking.cli'],
    package_dir={'': 'src'},
))
