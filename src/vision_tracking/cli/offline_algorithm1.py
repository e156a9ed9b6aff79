"""offline_algorithm1: the paper's offline pipeline on N frames from a bag or a folder.

  rosrun vision_tracking offline_algorithm1 --bag run.bag [--topic T] [--n 23] --out DIR
  rosrun vision_tracking offline_algorithm1 --images FOLDER [--n 23] --out DIR

Writes DIR/montage.png (the paper's Fig. 4), DIR/trajectory.png and DIR/trajectory.csv.
Detector parameters come from the target_detector section of --config (config/paper.yaml),
Eq. (1)'s from its target_localizer section. No ROS master is needed.
"""
import argparse
import os
import sys

import yaml

from vision_tracking import offline
from vision_tracking.config import ConfigError
from vision_tracking.perception import target_localizer
from vision_tracking.perception.detector import detector_params
from vision_tracking.resources import data_path


def main(argv=None):
    ap = argparse.ArgumentParser(prog='offline_algorithm1', description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument('--bag', help='a bag with the camera images')
    src.add_argument('--images', help='a folder of images (sorted by name)')
    ap.add_argument('--topic', default='/tracker/downward_cam/camera/image')
    ap.add_argument('--n', type=int, default=23, help='number of frames (paper: 23)')
    ap.add_argument('--start', type=float, help='bag time (s) of the first frame')
    ap.add_argument('--end', type=float, help='bag time (s) of the last frame')
    ap.add_argument('--config', default=None, help='default: config/paper.yaml')
    ap.add_argument('--out', default='offline_out')
    args = ap.parse_args(argv)
    try:
        with open(args.config or data_path('config', 'paper.yaml')) as f:
            cfg = yaml.safe_load(f) or {}
        det = detector_params(cfg.get('target_detector', {}))
        loc = target_localizer.SCHEMA.resolve({k: v for k, v in cfg.get('target_localizer',
                                                                  {}).items()
                                        if k in target_localizer.SCHEMA})
        tf = target_localizer.scale_transform(loc)
        if args.bag:
            frames = offline.frames_from_bag(args.bag, args.topic, args.n, args.start,
                                             args.end)
        else:
            frames = offline.frames_from_folder(args.images, args.n)
    except (ConfigError, ValueError, OSError) as e:
        print('offline_algorithm1: %s' % e, file=sys.stderr)
        return 2
    rows = offline.run(frames, det, tf)
    os.makedirs(args.out, exist_ok=True)
    offline.write_csv(rows, os.path.join(args.out, 'trajectory.csv'))
    offline.montage(frames, rows, os.path.join(args.out, 'montage.png'))
    offline.plot_trajectory(rows, os.path.join(args.out, 'trajectory.png'))
    found = sum(r['found'] for r in rows)
    print('offline_algorithm1: target found in %d of %d frames; wrote %s/{montage.png, '
          'trajectory.png, trajectory.csv}' % (found, len(rows), args.out))
    return 0
