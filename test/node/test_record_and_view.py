"""view_bag.launch plays a bag that demo.launch record:=true wrote into rviz under Xvfb,
and a screenshot shows the red (tracker) and green (target) trajectories. (That the bag
holds the camera, scan, cmd_vel, pose and ground-truth topics is the rostest
demo_record.test.)"""
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ROOT, free_port


def _roslaunch(args, env, timeout):
    """roslaunch on a free port (its master binds it: retried when it was taken)."""
    for _ in range(3):
        port = free_port()
        e = dict(env, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
        proc = subprocess.run(['roslaunch', '-p', str(port), 'vision_tracking'] + args, env=e,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              timeout=timeout)
        if 'Address already in use' not in proc.stdout:
            return proc
    return proc


def _xvfb():
    """(process, ':N') of an Xvfb that picked a free display itself (-displayfd)."""
    r, w = os.pipe()
    proc = subprocess.Popen(['Xvfb', '-displayfd', str(w), '-screen', '0', '1280x900x24',
                             '+extension', 'GLX', '-nolisten', 'tcp'], pass_fds=(w,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    assert number, 'Xvfb did not start'
    return proc, ':' + number


@pytest.fixture(scope='module')
def bag(tmp_path_factory):
    out = tmp_path_factory.mktemp('record')
    proc = _roslaunch(['demo.launch', 'mode:=live', 'path:=circle', 'record:=true',
                       'output_dir:=%s' % out], dict(os.environ), 600)
    path = os.path.join(str(out), 'run.bag')
    assert os.path.exists(path), proc.stdout[-3000:]
    return path


def _colour_pixels(rgb, colour, tol=60):
    d = np.abs(rgb.astype(int) - np.array(colour)).sum(axis=2)
    return d < tol


def test_view_bag_shows_red_and_green_trajectories(bag, tmp_path):
    # Xvfb comes with `make build` (tools/setup.sh): a missing one fails, not skips
    assert shutil.which('Xvfb'), 'Xvfb is missing: run make build'
    sys.path.insert(0, os.path.join(ROOT, 'tools'))
    from screenshot import grab
    xvfb, disp = _xvfb()
    port = free_port()
    env = dict(os.environ, DISPLAY=disp, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    view = None
    try:
        view = subprocess.Popen(['roslaunch', '-p', str(port), 'vision_tracking',
                                 'view_bag.launch', 'bag:=%s' % bag, 'rate:=3'], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        best = None
        deadline = time.time() + 90
        while time.time() < deadline and view.poll() is None:
            time.sleep(3)
            rgb = grab(disp)
            red = _colour_pixels(rgb, (230, 0, 0)).sum()
            green = _colour_pixels(rgb, (0, 200, 0)).sum()
            if best is None or min(red, green) > min(best[0], best[1]):
                best = (red, green, rgb)
            if red > 2000 and green > 2000:
                break
        assert best is not None, 'rviz did not come up'
        import cv2
        cv2.imwrite(str(tmp_path / 'view_bag.png'), cv2.cvtColor(best[2], cv2.COLOR_RGB2BGR))
        assert best[0] > 2000 and best[1] > 2000, \
            'red %d, green %d pixels (screenshot %s)' % (best[0], best[1], tmp_path)
    finally:
        if view is not None and view.poll() is None:
            view.terminate()
            try:
                view.wait(20)
            except subprocess.TimeoutExpired:
                view.kill()
        xvfb.terminate()
        xvfb.wait(10)
