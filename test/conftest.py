import os
import sys

#: the checkout's root: its tools/ and bench/ are packages the tests import (from tools
#: import mutants)
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)
# Under ./env.sh the catkin devel space already puts vision_tracking (with its generated
# messages) on the path; without it, use the sources directly.
try:
    import vision_tracking  # noqa: F401
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))


# VT_CCL_RECORD=FILE: every connected-components labelling of the run (the detector's
# Algorithm 1) appended to FILE as "input-sha1 output-sha1" lines, so that two runs (the
# Python 3.8 tier's OpenCV 4.2 and the distribution's OpenCV) can be compared label for
# label on the same images (tools/ccl_compare.py)
if os.environ.get('VT_CCL_RECORD'):
    import hashlib

    import cv2
    import numpy as np

    _labelling = cv2.connectedComponentsWithStatsWithAlgorithm

    def _recorded(image, connectivity, ltype, ccltype):
        out = _labelling(image, connectivity, ltype, ccltype)
        n, labels, stats, centroids = out
        key = hashlib.sha1(np.ascontiguousarray(image).tobytes() + repr(
            (image.shape, str(image.dtype), connectivity, ltype)).encode()).hexdigest()
        # row 0 is the background, which the detector never reads (with no background
        # pixel at all, its box is undefined: OpenCV 4.2 and 4.6 fill it differently)
        value = hashlib.sha1(repr(int(n)).encode() + np.ascontiguousarray(labels).tobytes()
                             + np.ascontiguousarray(stats[1:]).tobytes()
                             + np.round(centroids[1:], 9).tobytes()).hexdigest()
        with open(os.environ['VT_CCL_RECORD'], 'a') as f:
            f.write('%s %s\n' % (key, value))
        return out

    cv2.connectedComponentsWithStatsWithAlgorithm = _recorded
