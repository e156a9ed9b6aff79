#!/usr/bin/env python3
"""Offline model of live tracking, for tuning the live follower in seconds, not minutes.

The simulator's physics (both vehicles, hector's velocity loop; no rendering, no lidar),
the target driven along its path by the PathFollower, and synthetic inputs in place of
the pipeline: target estimates at 20 Hz with ``--noise`` m of noise and ``--latency`` s
of delay, tracker poses at 40 Hz with 2 mm of noise. The tracker's controller, the same
controller object trajectory_follower runs (make_controller), commands the tracker as the node does:
on each estimate, and at its 20 Hz tick (``--phase``: 400 Hz steps into the estimates'
period) where tick_commands says so (``fill_after``). Prints tracking_rmse_m (from
acquisition) and the tracker's largest tilt, per seed.

  ./env.sh python tools/live_model.py                       # config/live.yaml's follower
  ./env.sh python tools/live_model.py --set live/kp=2.0 --set live/vehicle_lag=0

It is a model (its PathDriver target does not slow into the corners as target_driver
does): with config/live.yaml at 0.5 m/s it gives 0.038-0.039; without the lag
feed-forward (--set live/vehicle_lag=0) 0.086-0.089; with the tick filling in after 0.75
periods (--set fill_after=0.75, the old rule) 0.057-0.060 at this phase.
"""
import argparse
import math
import os
import sys

import numpy as np
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'src'))

from vision_tracking.control.driver import PathDriver, target_path  # noqa: E402
from vision_tracking.control.tracker import make_controller, tick_commands  # noqa: E402
from vision_tracking.params import flatten  # noqa: E402
from vision_tracking.sim.simulator import SimConfig, Simulator  # noqa: E402


def run(follower_params, path='rectangle', speed=0.5, seed=0, noise=0.008, latency=0.03,
        duration=22.0, acquire_radius=0.25, phase=10):
    """(tracking_rmse_m, max tilt in deg) of one run; ``follower_params`` the
    trajectory_follower section (its ~rate is the loop's: 20 Hz here)."""
    sim = Simulator(SimConfig({'tracker': {'sensors': []}, 'target': {'sensors': []},
                               'seed': seed}))
    rng = np.random.default_rng(seed)
    driver = PathDriver(target_path(path=path), speed, 0.3)
    fill_after = follower_params.get('fill_after', 1.5)
    ctl = make_controller({k: v for k, v in follower_params.items()
                             if k not in ('rate', 'fill_after')}, mode='live')
    last_cmd = None
    tracker, target = sim.drones['tracker'], sim.drones['target']
    pending = []
    errs, tilts, acquired = [], [], False
    for k in range(int(duration * sim.cfg.physics_rate)):    # 400 Hz
        t = sim.time
        if k % 8 == 0:                                        # the driver, 50 Hz
            v = driver.step(t, target.pos) if t >= 2.0 else np.zeros(3)
            sim.set_command('target', v[0], v[1], v[2], 0.0)
            if driver.phase == 'done':
                break
        if k % 20 == 0:                                       # camera, 20 Hz
            pending.append((t + latency, 'target', t,
                            target.pos[:2] + rng.normal(0, noise, 2)))
        if k % 10 == 0:                                       # scan matcher, 40 Hz
            xy = tracker.pos[:2] + rng.normal(0, 0.002, 2)
            yaw = math.atan2(tracker.R[1, 0], tracker.R[0, 0])
            pending.append((t + 0.005, 'pose', t, (xy[0], xy[1], tracker.pos[2], yaw)))
        pending.sort(key=lambda e: e[0])
        while pending and pending[0][0] <= t:
            _, kind, stamp, data = pending.pop(0)
            if kind == 'target':                             # a command on each estimate
                ctl.target(stamp, data)
                cmd = ctl.step(t)
                last_cmd = t
                if cmd is not None:
                    sim.set_command('tracker', *cmd)
            else:
                ctl.pose(stamp, data[:3], data[3])
        if k % 20 == phase and tick_commands(t, last_cmd, 0.05, fill_after):   # the tick
            cmd = ctl.step(t)
            if cmd is not None:
                sim.set_command('tracker', *cmd)
        sim.step()
        if k % 4 == 0:
            e = float(np.linalg.norm(tracker.pos[:2] - target.pos[:2]))
            acquired = acquired or e < acquire_radius
            if acquired:
                errs.append(e)
                tilts.append(math.degrees(math.acos(min(1.0, tracker.R[2, 2]))))
    sim.close()
    return float(np.sqrt(np.mean(np.square(errs)))), max(tilts)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--config', default=os.path.join(ROOT, 'config', 'live.yaml'))
    ap.add_argument('--set', action='append', default=[], metavar='PARAM=VALUE',
                    help='a trajectory_follower param over the config (repeatable)')
    ap.add_argument('--path', default='rectangle')
    ap.add_argument('--speed', type=float, default=0.5)
    ap.add_argument('--seeds', type=int, default=2)
    ap.add_argument('--noise', type=float, default=0.008, help='m, target estimates')
    ap.add_argument('--latency', type=float, default=0.03, help='s, target estimates')
    ap.add_argument('--phase', type=int, default=10, help="the tick's step (400 Hz) in the "
                    "estimates' 20 Hz period (they are stamped at 0)")
    args = ap.parse_args()
    with open(args.config) as f:
        section = flatten(yaml.safe_load(f)['trajectory_follower'])    # live/kp, ...
    for item in args.set:
        k, _, v = item.partition('=')
        section[k] = yaml.safe_load(v)
    params = section
    for seed in range(args.seeds):
        rmse, tilt = run(params, args.path, args.speed, seed, args.noise, args.latency,
                         phase=args.phase)
        print('seed %d: tracking_rmse_m %.4f, max tilt %.1f deg' % (seed, rmse, tilt))


if __name__ == '__main__':
    main()
