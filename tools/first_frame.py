#!/usr/bin/env python3
"""Render the default scenario's first camera frame and its binary image (level 0.5).

  python tools/first_frame.py [--out DIR] [--level 0.5]

Writes first_frame.png and first_frame_binary.png (the paper's Fig. 3 a and b), and
prints the dark areas found, largest first.
"""
import argparse
import os
import sys

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))
from vision_tracking.sim.simulator import SimConfig, Simulator  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--out', default='doc')
    ap.add_argument('--level', type=float, default=0.5)
    args = ap.parse_args()
    sim = Simulator(SimConfig({}))
    img = None
    while img is None:
        for r in sim.step():
            if r.sensor == 'camera' and r.role == 'tracker':
                img = r.data
    sim.close()
    gray = cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
    binary = np.where(gray >= args.level * 255, 255, 0).astype(np.uint8)
    os.makedirs(args.out, exist_ok=True)
    cv2.imwrite(os.path.join(args.out, 'first_frame.png'), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    cv2.imwrite(os.path.join(args.out, 'first_frame_binary.png'), binary)
    n, _, stats, cents = cv2.connectedComponentsWithStats((binary == 0).astype(np.uint8),
                                                          connectivity=8)
    order = np.argsort(-stats[1:, cv2.CC_STAT_AREA]) + 1
    for rank, i in enumerate(order, 1):
        print('dark area %d: %6d px, centroid (%.1f, %.1f)'
              % (rank, stats[i, cv2.CC_STAT_AREA], cents[i, 0], cents[i, 1]))
    print('wrote %s/first_frame.png and first_frame_binary.png' % args.out)


if __name__ == '__main__':
    main()
