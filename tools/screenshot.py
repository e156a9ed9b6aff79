#!/usr/bin/env python3
"""Screenshot of an X display's root window to a PNG (python3-xlib; no ImageMagick).

  DISPLAY=:99 python tools/screenshot.py out.png
"""
import sys

import cv2
import numpy as np
from Xlib import X, display


def grab(name=None):
    """(H, W, 3) uint8 RGB image of the root window of display ``name``."""
    d = display.Display(name)
    root = d.screen().root
    g = root.get_geometry()
    raw = root.get_image(0, 0, g.width, g.height, X.ZPixmap, 0xffffffff)
    img = np.frombuffer(raw.data, np.uint8).reshape(g.height, g.width, 4)
    d.close()
    return np.ascontiguousarray(img[:, :, 2::-1])     # BGRX -> RGB


if __name__ == '__main__':
    rgb = grab()
    cv2.imwrite(sys.argv[1] if len(sys.argv) > 1 else 'screenshot.png',
                cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
