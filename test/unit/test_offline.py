"""The offline pipeline (Algorithm 1 + Eq. 1 on N frames) from a folder and from a bag."""
import csv
import os

import cv2
import numpy as np
import pytest

from sim_helpers import fly_target, make_sim
from vision_tracking.cli.offline_algorithm1 import main
from vision_tracking.control.driver import PathDriver
from vision_tracking.control.paths import rectangle


@pytest.fixture(scope='module')
def lap():
    """One rectangular lap of the target under the hovering tracker, camera at 20 Hz."""
    sim = make_sim(tracker={'sensors': ['camera']}, camera={'encoding': 'rgb8'})  # colour frames
    try:
        follower = PathDriver(rectangle((-2.4, -0.2), (2.0, 1.6)), speed=0.5, altitude=0.3)
        return fly_target(sim, follower, 15.0)
    finally:
        sim.close()


def _read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def _check(rows, truth, out):
    assert len(rows) == 23
    assert all(r['found'] == 'True' for r in rows)
    xy = np.array([[float(r['x']), float(r['y'])] for r in rows])
    # Eq. (1)'s 8.47 mm/px against 2.39 m / 268.5 px = 8.9 mm/px at the target's plane:
    # the recovered displacements are the true ones scaled by ~0.95
    d_est = xy - xy[0]
    d_true = truth[:, :2] - truth[0, :2]
    k = np.sum(d_est * d_true) / np.sum(d_true * d_true)
    assert 0.9 < k < 1.0
    assert np.sqrt(np.mean(np.sum((d_est - d_true) ** 2, 1))) < 0.12
    # every frame, not only on average (the first frame is the origin by Eq. (1)'s
    # construction: it says nothing)
    assert np.max(np.linalg.norm(d_est - d_true, axis=1)) < 0.25
    for name in ('montage.png', 'trajectory.png', 'trajectory.csv'):
        assert os.path.getsize(os.path.join(out, name)) > 1000
    m = cv2.imread(os.path.join(out, 'montage.png'))
    assert m.shape[1] == 4 * 320 and m.shape[0] == 2 * 240
    # red crosses drawn: pure red pixels exist
    assert np.sum((m[..., 2] > 200) & (m[..., 1] < 50) & (m[..., 0] < 50)) > 100


def test_offline_from_a_folder(lap, tmp_path):
    folder = tmp_path / 'frames'
    folder.mkdir()
    for i, (_, rgb, _) in enumerate(lap):
        cv2.imwrite(str(folder / ('%04d.png' % i)), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    out = tmp_path / 'out'
    assert main(['--images', str(folder), '--out', str(out)]) == 0
    idx = np.round(np.linspace(0, len(lap) - 1, 23)).astype(int)
    _check(_read(out / 'trajectory.csv'), np.array([lap[i][2] for i in idx]), str(out))


def test_offline_from_a_bag(lap, tmp_path):
    import rosbag           # Debian's python3-rosbag comes with make build: no skip
    import genpy
    from vision_tracking import conversions as conv
    path = str(tmp_path / 'run.bag')
    topic = '/tracker/downward_cam/camera/image'
    with rosbag.Bag(path, 'w') as bag:
        for stamp, rgb, _ in lap:
            t = genpy.Time.from_sec(stamp)
            bag.write(topic, conv.image_to_msg(rgb, 'rgb8', conv.header('cam', t)), t)
    out = tmp_path / 'out'
    assert main(['--bag', path, '--out', str(out)]) == 0
    idx = np.round(np.linspace(0, len(lap) - 1, 23)).astype(int)
    _check(_read(out / 'trajectory.csv'), np.array([lap[i][2] for i in idx]), str(out))
    assert main(['--bag', path, '--topic', '/nope', '--out', str(out)]) == 2
