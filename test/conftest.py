import os
import sys

# Under ./env.sh the catkin devel space already puts vision_tracking (with its generated
# messages) on the path; without it, use the sources directly.
try:
    import vision_tracking  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))
