"""view_bag.launch plays a bag that demo.launch record:=true wrote into rviz under Xvfb,
and a screenshot shows the red (tracker) and green (target) trajectories; replay.launch
on it in rviz shows what the system believed. (That the bag holds the camera, scan,
cmd_vel, pose and ground-truth topics, and that replay.launch scores it as the live run
was scored, is the rostest demo_record.test.)"""
import os
import re
import shutil
import subprocess
import time

import numpy as np
import pytest

from vision_tracking import launching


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
    proc = launching.run('demo.launch', ['mode:=live', 'path:=circle', 'record:=true',
                                         'output_dir:=%s' % out], timeout=600)
    path = os.path.join(str(out), 'run.bag')
    assert os.path.exists(path), proc.stdout[-3000:]
    return path


def _colour_pixels(rgb, colour, tol=60):
    d = np.abs(rgb.astype(int) - np.array(colour)).sum(axis=2)
    return d < tol


class Watch(object):
    """What :func:`_watch_rviz` saw: ``best`` (score, counts, rgb) or None when rviz never
    came up, ``done`` (``enough`` said so), ``history`` [(wall s since start, counts)],
    ``ended`` (wall s at which the launch exited by itself, or None), ``log`` (the
    launch's output file) and ``crashed`` (the logs of earlier attempts whose rviz died)."""

    def __init__(self, log, crashed=()):
        self.best, self.done, self.history, self.ended = None, False, [], None
        self.log, self.crashed = log, list(crashed)

    def rviz_died(self):
        """rviz itself crashed (roslaunch: '[.../rviz-N] process has died')."""
        with open(self.log) as f:
            return re.search(r'\[[^\]]*rviz[^\]]*\] process has died', f.read()) is not None

    def why(self, tail=2500):
        """A failure message's evidence: the counts over time, the launch's end, its log."""
        with open(self.log) as f:
            out = f.read()[-tail:]
        seen = '; '.join('%.0f s: %s' % h for h in self.history[-8:])
        return '\ncounts by time: %s\nlaunch %s%s\nits output (%s) ends:\n%s' % (
            seen, 'ended by itself at %.0f s' % self.ended if self.ended is not None
            else 'was still running', ''.join('\nan earlier attempt\'s rviz crashed: %s' % c
                                              for c in self.crashed), self.log, out)


#: attempts when rviz itself crashes (rviz 1.14 under Xvfb and llvmpipe on a loaded machine
#: once died in 'free(): invalid next size' before it showed anything of ours)
RVIZ_ATTEMPTS = 2


def _watch_rviz(launch_args, count, enough, timeout, out_dir):
    """:func:`_watch_once`, again (with a fresh display and master) when rviz crashed before
    ``enough``: up to :data:`RVIZ_ATTEMPTS`; the last :class:`Watch`."""
    crashed = []
    for attempt in range(RVIZ_ATTEMPTS):
        w = _watch_once(launch_args, count, enough, timeout,
                        os.path.join(str(out_dir), 'roslaunch-%d.log' % attempt), crashed)
        if w.done or not w.rviz_died():
            return w
        crashed.append(w.log)
    return w


def _watch_once(launch_args, count, enough, timeout, log, crashed=()):
    """Run ``roslaunch vision_tracking`` ``launch_args`` (it opens rviz) under its own Xvfb
    and grab the screen every 3 s until ``enough(count(rgb))`` or ``timeout`` s: a
    :class:`Watch` (its ``best`` by ``enough``'s score). ``enough(counts)`` -> (score, done).
    The launch's output goes to the file ``log`` (a pipe nobody reads would block its
    nodes once full)."""
    # Xvfb comes with `make build` (tools/setup.sh): a missing one fails, not skips
    assert shutil.which('Xvfb'), 'Xvfb is missing: run make build'
    from tools.screenshot import grab
    xvfb, disp = _xvfb()
    watch = Watch(log, crashed)
    view = None
    try:
        with open(watch.log, 'w') as log:
            view = launching.popen(launch_args[0], launch_args[1:],
                                   env=dict(os.environ, DISPLAY=disp), stdout=log,
                                   stderr=subprocess.STDOUT)
        start = time.time()
        while time.time() < start + timeout:
            time.sleep(3)
            if view.poll() is not None:
                watch.ended = time.time() - start
                break
            if watch.rviz_died():
                break
            rgb = grab(disp)
            got = count(rgb)
            watch.history.append((time.time() - start, got))
            score, done = enough(got)
            if watch.best is None or score > watch.best[0]:
                watch.best = (score, got, rgb)
            if done:
                watch.done = True
                break
        return watch
    finally:
        if view is not None and view.poll() is None:
            view.terminate()
            try:
                view.wait(20)
            except subprocess.TimeoutExpired:
                view.kill()
        xvfb.terminate()
        xvfb.wait(10)


def _save(rgb, path):
    import cv2
    cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))


def test_view_bag_shows_red_and_green_trajectories(bag, tmp_path):
    w = _watch_rviz(
        ['view_bag.launch', 'bag:=%s' % bag, 'rate:=3'],
        lambda rgb: (int(_colour_pixels(rgb, (230, 0, 0)).sum()),
                     int(_colour_pixels(rgb, (0, 200, 0)).sum())),
        lambda rg: (min(rg), rg[0] > 2000 and rg[1] > 2000), 90, tmp_path)
    assert w.best is not None, 'rviz did not come up' + w.why()
    _save(w.best[2], tmp_path / 'view_bag.png')
    red, green = w.best[1]
    assert red > 2000 and green > 2000, \
        'red %d, green %d pixels (screenshot %s)' % (red, green, tmp_path) + w.why()


def _hue_pixels(rgb, hue, tol=6, min_sat=150, min_val=80):
    """Pixels of OpenCV hue ``hue`` (0-180) +- tol, saturated and bright enough."""
    import cv2
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
    d = np.abs(((hsv[..., 0].astype(int) - hue + 90) % 180) - 90)
    return (d <= tol) & (hsv[..., 1] >= min_sat) & (hsv[..., 2] >= min_val)


#: what the replay's rviz must show, by hue (OpenCV, 0-180): the scan matcher's estimated
#: trajectory (blue 0, 60, 255: hue 113), the target estimate marker (orange 255, 128, 0:
#: hue 15) and the scan matcher's map (cyan 0, 200, 200: hue 90); px each
REPLAY_SHOWS = {'estimated trajectory': (113, 300), 'target estimate marker': (15, 300),
                'map': (90, 300)}


def test_a_replay_in_rviz_shows_the_estimates_the_target_marker_and_the_map(bag, tmp_path):
    """replay.launch rviz:=true under Xvfb, with the live runs' rviz config: a screenshot
    finds the estimated trajectory, the target estimate's marker and the scan matcher's
    map (each by its colour, at least 300 px)."""
    def score(got):
        s = min(got[k] / float(n) for k, (_, n) in REPLAY_SHOWS.items())
        return s, s >= 1.0
    w = _watch_rviz(
        ['replay.launch', 'bag:=%s' % bag, 'rviz:=true', 'path:=circle',
         'output_dir:=%s' % (tmp_path / 'replay')],
        lambda rgb: {k: int(_hue_pixels(rgb, hue).sum()) for k, (hue, _) in REPLAY_SHOWS.items()},
        score, 120, tmp_path)
    _assert_shows(w, REPLAY_SHOWS, tmp_path / 'replay_rviz.png')


def _assert_shows(w, shows, png):
    """Each of ``shows`` {name: (hue, px)} had its px in ``w``'s best screenshot (saved
    to ``png``)."""
    assert w.best is not None, 'rviz did not come up' + w.why()
    _save(w.best[2], png)
    for k, (_, n) in shows.items():
        assert w.best[1][k] >= n, \
            '%s: %d px (screenshot %s)' % (k, w.best[1][k], png) + w.why()


#: two_trackers.launch rviz:=true must show each tracker's estimated trajectory in its
#: colour (rviz_config.COLOURS: tracker1 blue 0, 60, 255: hue 113; tracker2 magenta
#: 255, 0, 200: hue 157) and the target estimate markers (orange: hue 15); px each
TWO_SHOWS = {'tracker1 estimate': (113, 300), 'tracker2 estimate': (157, 300),
             'target estimate markers': (15, 300)}


def test_two_trackers_in_one_rviz_show_both_estimates(tmp_path):
    """two_trackers.launch rviz:=true under Xvfb (rviz_namespaces: rviz/tracking.rviz's
    relative topics once per namespace): a screenshot finds both trackers' estimated
    trajectories, each by its colour."""
    def score(got):
        s = min(got[k] / float(n) for k, (_, n) in TWO_SHOWS.items())
        return s, s >= 1.0
    # three laps: the run outlasts a slow rviz start (the watch ends once all are seen)
    w = _watch_rviz(
        ['two_trackers.launch', 'rviz:=true', 'max_rtf:=1.0', 'repeats:=3',
         'output_dir:=%s' % (tmp_path / 'two')],
        lambda rgb: {k: int(_hue_pixels(rgb, hue).sum()) for k, (hue, _) in TWO_SHOWS.items()},
        score, 150, tmp_path)
    _assert_shows(w, TWO_SHOWS, tmp_path / 'two_trackers_rviz.png')
