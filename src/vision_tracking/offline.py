"""Offline Algorithm 1 and Eq. (1) on N frames, as the paper did in MATLAB.

Frames come from a folder of images (sorted by name) or from a bag's image topic;
N of them are taken evenly spaced (the paper: N = 23 frames of one rectangular lap).
Outputs: the montage of frames with their red crosses (the paper's Fig. 4), the
recovered trajectory as a plot and a CSV.
"""
import csv
import glob
import os

import cv2
import numpy as np

from vision_tracking.perception.detector import TargetDetector, draw_cross, to_gray, to_rgb
from vision_tracking.perception.target_localizer import scale_transform

IMAGE_EXTS = ('.png', '.jpg', '.jpeg', '.bmp', '.pgm', '.ppm', '.tif', '.tiff')
PAPER_MONTAGE = (1, 5, 7, 9, 13, 17, 21, 23)      # the frames of the paper's Fig. 4


def evenly(items, n):
    """``n`` items evenly spaced from ``items`` (first and last included)."""
    if n <= 0 or n >= len(items):
        return list(items)
    idx = np.round(np.linspace(0, len(items) - 1, n)).astype(int)
    return [items[i] for i in idx]


def frames_from_folder(folder, n):
    """[(name, stamp_s or None, rgb (H, W, 3) uint8)] of N images from ``folder``."""
    paths = sorted(p for p in glob.glob(os.path.join(folder, '*'))
                   if p.lower().endswith(IMAGE_EXTS))
    if not paths:
        raise ValueError('no images in %s' % folder)
    out = []
    for p in evenly(paths, n):
        bgr = cv2.imread(p, cv2.IMREAD_COLOR)
        if bgr is None:
            raise ValueError('cannot read image %s' % p)
        out.append((os.path.basename(p), None, cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)))
    return out


def frames_from_bag(path, topic, n, start=None, end=None):
    """N frames of ``topic`` (sensor_msgs/Image) from the bag at ``path``, evenly spaced
    over [start, end] s of bag time."""
    import rosbag
    from vision_tracking.conversions import ImageError, msg_to_image
    with rosbag.Bag(path) as bag:
        info = bag.get_type_and_topic_info().topics
        if topic not in info:
            raise ValueError('%s has no topic %s (it has %s)'
                             % (path, topic, ', '.join(sorted(info))))
        stamps = []
        for _, msg, t in bag.read_messages(topics=[topic]):
            s = msg.header.stamp.to_sec() if msg.header.stamp.to_sec() > 0 else t.to_sec()
            if (start is None or s >= start) and (end is None or s <= end):
                stamps.append(s)
        wanted = set(evenly(stamps, n))
        out = []
        for _, msg, t in bag.read_messages(topics=[topic]):
            s = msg.header.stamp.to_sec() if msg.header.stamp.to_sec() > 0 else t.to_sec()
            if s in wanted:
                try:
                    img, enc = msg_to_image(msg)
                except ImageError:
                    continue
                out.append(('%.3f' % s, s, to_rgb(img, enc)))
                wanted.discard(s)
    if not out:
        raise ValueError('no usable frames of %s in %s' % (topic, path))
    return out


def run(frames, detector_params, transform=None):
    """Algorithm 1 and Eq. (1) on ``frames``: a list of row dicts (frame, name, stamp,
    found, u, v, area, num_areas, x, y, z), x/y/z the desired trajectory (m);
    ``transform`` a ScaleTransform (None: the localizer's defaults, the paper's)."""
    det = TargetDetector(detector_params)
    tf = transform or scale_transform()
    rows = []
    for i, (name, stamp, rgb) in enumerate(frames, 1):
        d = det.detect(to_gray(rgb, 'rgb8'))
        row = {'frame': i, 'name': name, 'stamp': stamp, 'found': d.found, 'u': d.u,
               'v': d.v, 'area': d.area, 'num_areas': d.num_areas,
               'x': float('nan'), 'y': float('nan'), 'z': float('nan')}
        if d.found:
            row['x'], row['y'], row['z'] = tf.desired(d.u, d.v)
        rows.append(row)
    return rows


def write_csv(rows, path):
    keys = ['frame', 'name', 'stamp', 'found', 'u', 'v', 'area', 'num_areas', 'x', 'y', 'z']
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r[k] for k in keys})


def montage(frames, rows, path, show=PAPER_MONTAGE, cols=4, width=320):
    """The paper's Fig. 4: chosen frames (1-based) with a red cross on the target."""
    picks = [i for i in show if 1 <= i <= len(frames)] or list(range(1, len(frames) + 1))
    tiles = []
    for i in picks:
        rgb = to_rgb(frames[i - 1][2], 'rgb8')
        r = rows[i - 1]
        if r['found']:
            draw_cross(rgb, r['u'], r['v'], size=14, thickness=3)
        h = int(round(rgb.shape[0] * width / rgb.shape[1]))
        tile = cv2.resize(rgb, (width, h), interpolation=cv2.INTER_AREA)
        cv2.putText(tile, '#%d' % i, (8, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (255, 255, 0), 2)
        tiles.append(tile)
    while len(tiles) % cols:
        tiles.append(np.full_like(tiles[0], 255))
    grid = np.vstack([np.hstack(tiles[k:k + cols]) for k in range(0, len(tiles), cols)])
    cv2.imwrite(path, cv2.cvtColor(grid, cv2.COLOR_RGB2BGR))


def plot_trajectory(rows, path, truth=None):
    """The recovered (desired) trajectory in the world frame; ``truth`` (N, 2) optional."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    pts = np.array([(r['x'], r['y']) for r in rows if r['found']])
    fig, ax = plt.subplots(figsize=(6, 5))
    if len(pts):
        ax.plot(pts[:, 0], pts[:, 1], 'r.-', label='desired trajectory (Eq. 1)')
        ax.plot(pts[0, 0], pts[0, 1], 'ko', label='initial tracker position')
    if truth is not None and len(truth):
        t = np.asarray(truth)
        ax.plot(t[:, 0], t[:, 1], 'b--', label='target (ground truth)')
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_aspect('equal', adjustable='datalim')
    ax.grid(True, alpha=0.3)
    ax.legend(loc='best')
    ax.set_title('Trajectory recovered from %d frames' % len(rows))
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
