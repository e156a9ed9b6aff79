"""Algorithm 1 on synthetic images (no ROS master)."""
import math

import cv2
import numpy as np
import pytest

from vision_tracking import constants
from vision_tracking.config import ConfigError
from vision_tracking.perception.detector import SCHEMA as DETECTOR
from vision_tracking.perception.detector import (detector_params, TargetDetector, algorithm1,
                                                 dark_areas, to_gray)


def alg1(gray, **given):
    """algorithm1 with the detector's params (the paper's) but ``given``."""
    p = DETECTOR.resolve(given)
    return algorithm1(gray, p.level, p.connectivity, p.rank, p.min_area)


def scene(disc=(300.3, 200.7), radius=20.0, wall_rows=80, floor=205, dark=40):
    """Light floor, a dark wall band at the bottom, a dark disc, a small dark square."""
    img = np.full((480, 640), floor, np.uint8)
    img[480 - wall_rows:, :] = dark
    vv, uu = np.mgrid[0:480, 0:640]
    img[(uu - disc[0]) ** 2 + (vv - disc[1]) ** 2 <= radius ** 2] = dark
    img[50:55, 50:55] = dark
    return img


@pytest.mark.parametrize('disc', [(300.3, 200.7), (100.0, 100.0), (512.75, 333.25)])
def test_rank_2_picks_the_disc_beside_a_larger_wall(disc):
    img = scene(disc=disc)
    det = alg1(img, level=0.5, connectivity=8, rank=2)
    assert det.found and det.num_areas == 3
    assert abs(det.u - disc[0]) < 0.5 and abs(det.v - disc[1]) < 0.5
    assert abs(det.area - np.pi * 20 ** 2) < 0.03 * np.pi * 20 ** 2
    wall = alg1(img, rank=1)
    assert wall.area == 80 * 640
    assert abs(wall.v - (400 + 479) / 2) < 1e-9


def test_rgb_and_bgr_give_the_same_grey():
    g = scene()
    rgb = np.dstack([g, g, g])
    rgb[..., 0] = np.clip(g.astype(int) + 10, 0, 255)      # not grey: channel order matters
    assert np.array_equal(to_gray(rgb, 'rgb8'), to_gray(rgb[..., ::-1].copy(), 'bgr8'))
    assert np.array_equal(to_gray(g, 'mono8'), g)
    with pytest.raises(ValueError):
        to_gray(g, 'rgba8')


def test_4_vs_8_connectivity_on_diagonal_pixels():
    img = np.full((20, 20), 255, np.uint8)
    for i in range(5):                     # a diagonal line of 5 dark pixels
        img[5 + i, 5 + i] = 0
    a4, _ = dark_areas(img, 0.5, 4)
    a8, _ = dark_areas(img, 0.5, 8)
    assert sorted(a4.tolist()) == [1, 1, 1, 1, 1]
    assert a8.tolist() == [5]
    assert alg1(img, connectivity=8, rank=1).area == 5
    assert alg1(img, connectivity=4, rank=1).area == 1
    assert not alg1(img, connectivity=8, rank=2).found
    assert alg1(img, connectivity=4, rank=5).found


def test_level_edge_cases():
    img = np.array([[0, 127, 128, 255]] * 3, np.uint8)
    # level 0: only pure black is dark (K = grey > 0)
    a, _ = dark_areas(img, 0.0, 8)
    assert a.tolist() == [3]
    # level 0.5 = 127.5: 127 is dark, 128 is not
    a, c = dark_areas(img, 0.5, 8)
    assert a.tolist() == [6] and abs(c[0][0] - 0.5) < 1e-9
    # a level exactly on a pixel value: K = grey > level, so that pixel is dark
    a, _ = dark_areas(img, 128 / 255.0, 8)
    assert a.tolist() == [9]
    # level 1: nothing is above full scale, the whole image is one dark area
    a, c = dark_areas(img, 1.0, 8)
    assert a.tolist() == [12]
    # the definition, pixel by pixel, for many levels
    rng = np.random.default_rng(0)
    g = rng.integers(0, 256, (30, 40), dtype=np.uint8)
    for level in np.linspace(0, 1, 23):
        F = ~(g > level * 255)
        a, _ = dark_areas(g, level, 8)
        assert a.sum() == F.sum()


def test_min_area_and_not_found():
    img = scene()
    det = alg1(img, rank=2, min_area=26)     # the 5x5 square no longer qualifies
    assert det.num_areas == 2 and det.found
    det = alg1(img, rank=3, min_area=26)
    assert not det.found and det.num_areas == 2
    blank = np.full((480, 640), 255, np.uint8)
    det = alg1(blank)
    assert not det.found and det.num_areas == 0


def test_nearest_selection_survives_a_rank_change():
    """When a new large dark area appears (the tracker moved), rank 2 jumps to it;
    'nearest' keeps the target."""
    p = detector_params({'selection': 'nearest', 'area_min': 500, 'area_max': 5000})
    det = TargetDetector(p)
    first = det.detect(scene(disc=(300, 200)))
    assert first.found and abs(first.u - 300) < 0.5
    img = scene(disc=(310, 205))
    img[0:60, :] = 40                                      # a second wall band appears
    assert alg1(img, rank=2).area == 60 * 640        # rank 2 is now a wall
    d = det.detect(img)
    assert d.found and abs(d.u - 310) < 0.5 and abs(d.v - 205) < 0.5
    # a jump beyond max_jump is not followed...
    for _ in range(p.reacquire_after):
        far = det.detect(scene(disc=(600, 300)))
        assert not far.found
    # ...until the target has been missing for reacquire_after images: then the area
    # nearest to where it was last seen is taken, however far
    back = det.detect(scene(disc=(600, 300)))
    assert back.found and abs(back.u - 600) < 0.5 and abs(back.v - 300) < 0.5
    assert det.misses == 0


@pytest.mark.parametrize('params, name', [
    ({'level': 1.5}, '~level'), ({'connectivity': 6}, '~connectivity'),
    ({'rank': 0}, '~rank'), ({'rank': 2.5}, '~rank'), ({'min_area': -1}, '~min_area'),
    ({'selection': 'best'}, '~selection'), ({'thresh': 1}, '~thresh'),
    ({'reacquire_after': 0}, '~reacquire_after'),
])
def test_bad_detector_params_are_named(params, name):
    with pytest.raises(ConfigError) as e:
        detector_params(params)
    assert name in str(e.value)


def _scene(z, world=None, target_xy=(-2.4, -1.0), behind=0.4):
    """(gray image, expected target area px, the target's pixel) seen from a tracker at
    altitude ``z`` ``behind`` m behind the target (its camera is mounted 0.4 m ahead)."""
    import sys
    import os
    sys.path.insert(0, os.path.dirname(__file__))
    from sim_helpers import make_sim
    from vision_tracking.perception.detector import expected_area
    kw = {'world_file': world} if world else {}
    sim = make_sim(tracker={'spawn': [target_xy[0] - behind, target_xy[1], z, 0.0]},
                   target={'spawn': [target_xy[0], target_xy[1], 0.3, 0.0]}, **kw)
    try:
        gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
        T = sim.camera_pose('tracker')
        cam = sim.cfg.camera
        # the target's centre at its top, the plane the camera sees it in
        top = constants.TARGET_TOP
        p = T.inverse().apply(np.array([target_xy[0], target_xy[1], top]))
        uv = (cam.fx * p[0] / p[2] + cam.cx, cam.fy * p[1] / p[2] + cam.cy)
        return gray, expected_area(0.254, cam.fx, cam.fy, T.t[2] - top), uv
    finally:
        sim.close()


@pytest.mark.parametrize('case', ['no wall', 'larger distractor', 'box of its size',
                                  'wall at 1.5 m', 'wall at 2.8 m'])
def test_acquisition_by_the_expected_size_picks_the_target(case, tmp_path):
    """selection 'expected' finds the target wherever it is in view: alone (no wall: the
    paper's rank 2 finds nothing), beside a larger dark rug on the floor, beside a dark box
    of about its size (solid: its shape is not the target's), and with the wall in view at
    1.5 m and 2.8 m."""
    import yaml
    from vision_tracking.perception.detector import TargetDetector
    world = None
    if case in ('no wall', 'larger distractor', 'box of its size'):
        boxes = {'no wall': [], 'larger distractor': [
            {'name': 'rug', 'center': [-3.3, -0.1, 0.001], 'size': [0.9, 0.9, 0.002],
             'color': [0.08, 0.08, 0.08]}], 'box of its size': [   # solid: fill 1
            {'name': 'box', 'center': [-3.3, -0.1, 0.15], 'size': [0.5, 0.5, 0.3],
             'color': [0.08, 0.08, 0.08]}]}[case]
        world = str(tmp_path / 'w.yaml')
        with open(world, 'w') as f:
            yaml.safe_dump({'ground': {'size': [40, 40], 'color': [0.86, 0.84, 0.8]},
                            'boxes': boxes}, f)
    z = {'wall at 1.5 m': 1.5, 'wall at 2.8 m': 2.8}.get(case, 2.2)
    gray, expected, (u, v) = _scene(z, world)
    det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)
    assert det.found, case
    assert math.hypot(det.u - u, det.v - v) < 6.0, (case, det, u, v)
    if case == 'no wall':
        assert not alg1(gray, rank=2).found          # why the paper's R fails here
    if case in ('larger distractor', 'box of its size'):
        assert det.num_areas == 2
        largest = alg1(gray, rank=1)
        assert math.hypot(largest.u - u, largest.v - v) > 50    # the rug is the largest


def test_acquisition_ignores_an_area_cut_by_the_image_border():
    """A wall's corner at the image border can have the target's size; only an area
    wholly in view is acquired (once tracking, the nearest gate may follow the target to
    the border)."""
    from vision_tracking.perception.detector import TargetDetector
    gray = np.full((120, 160), 210, np.uint8)
    gray[80:120, 120:160] = 30                       # 40 x 40, touching two borders
    det = TargetDetector(selection='expected', max_fill=1.0)
    assert not det.detect(gray, expected=1600.0).found
    gray[20:60, 20:60] = 30                          # the same, wholly in view
    d = det.detect(gray, expected=1600.0)
    assert d.found and abs(d.u - 39.5) < 1 and abs(d.v - 39.5) < 1


@pytest.mark.parametrize('behind', [-0.6, -0.7, 1.4, 1.5])
def test_a_target_cut_by_the_border_is_completed(behind):
    """At 1.6 m the target's path runs along the image border (paper mode from the paper's
    start): a target cut by one border is acquired, and its centre is the far edge minus
    half its width (the square box of a '+'), within 2 px of the truth where the centroid
    of what is in view is 8-18 px off; without completion it is not acquired."""
    from vision_tracking.perception.detector import TargetDetector, dark_areas
    gray, expected, (u, v) = _scene(1.6, behind=behind)
    areas, cents, box = dark_areas(gray, 0.5, 8, boxes=True)
    i = int(np.argmin(np.hypot(cents[:, 0] - u, cents[:, 1] - v)))
    assert box[i, 1] == 0 or box[i, 1] + box[i, 3] == gray.shape[0]    # it is cut
    raw = abs(cents[i, 1] - v)
    assert raw > 7.0
    det = TargetDetector(selection='expected').detect(gray, expected)
    assert det.found
    assert math.hypot(det.u - u, det.v - v) < 2.0, (det, u, v, raw)
    assert not TargetDetector(selection='expected', border_completion=False).detect(
        gray, expected).found


def _plus(gray, top, left, w, h=None, t=15):
    """Draw a dark '+' of bounding box w x h px (arms t px thick) at (top, left), clipped to
    the image; returns its centre (u, v) px."""
    h = h or w
    H, W = gray.shape
    rows = np.arange(top, top + h)
    cols = np.arange(left, left + w)
    cy, cx = top + (h - 1) / 2.0, left + (w - 1) / 2.0
    for r in rows:
        for c in cols:
            if 0 <= r < H and 0 <= c < W and (abs(r - cy) < t / 2.0 or abs(c - cx) < t / 2.0):
                gray[r, c] = 30
    return cx, cy


def test_completion_refuses_what_the_target_cannot_be():
    """Cut on two axes (a wall's corner), more than half out of view, or with a side along
    the border of another width than the target's: not acquired; the target with 50 of
    its 64 rows in view is, at its centre."""
    from vision_tracking.perception.detector import TargetDetector
    det = TargetDetector(selection='expected', target_width=0.79, target_area=0.254)
    w = 64
    expected = w * w * 0.254 / 0.79 ** 2          # px: a target w px wide (1667 px)
    blank = np.full((240, 320), 210, np.uint8)
    g = blank.copy()
    _plus(g, 200, 290, w)                          # a corner: cut by two borders
    assert not det.detect(g, expected).found
    g = blank.copy()
    _plus(g, -44, 100, w)                          # 20 of its 64 rows in view
    assert not det.detect(g, expected).found
    g = blank.copy()
    _plus(g, -14, 100, 2 * w, w, t=8)              # twice as wide as the target
    assert not det.detect(g, expected).found
    g = blank.copy()
    u, v = _plus(g, -14, 100, w)                   # 50 of its 64 rows in view
    d = det.detect(g, expected)
    assert d.found and abs(d.u - u) < 0.6 and abs(d.v - v) < 0.6, (d, u, v)


def test_detector_tuning_is_checked_as_a_whole():
    """TargetDetector.tune: a new level applies; area_max below area_min is refused and
    changes nothing; a param that may not change while running is refused."""
    from vision_tracking.config import ConfigError
    from vision_tracking.perception.detector import TargetDetector
    d = TargetDetector(selection='nearest', area_min=200, area_max=20000)
    d.tune({'level': 0.3})
    assert d.p.level == 0.3
    with pytest.raises(ConfigError):
        d.tune({'area_max': 100})
    assert d.p.area_max == 20000
    with pytest.raises(KeyError):
        d.tune({'selection': 'rank'})


@pytest.mark.parametrize('first', ['small', 'large'])
def test_acquisition_takes_the_candidate_nearest_the_expected_size(first):
    """Two '+' within the size tolerance of what is expected, one 1.6x its area: the one
    whose size is nearest is acquired, whichever comes first in the image."""
    from vision_tracking.perception.detector import TargetDetector, dark_areas
    g = np.full((240, 320), 210, np.uint8)
    w_small, w_large = 40, 51                     # areas about 1:1.6
    left = {'small': 20, 'large': 200} if first == 'small' else {'small': 200, 'large': 20}
    u_s, v_s = _plus(g, 100, left['small'], w_small, t=10)
    _plus(g, 90, left['large'], w_large, t=13)
    areas = sorted(int(a) for a in dark_areas(g, 0.5, 8)[0])
    expected = float(areas[0])                    # exactly the small one's area
    assert areas[1] > 1.4 * areas[0]
    d = TargetDetector(selection='expected').detect(g, expected)
    assert d.found and abs(d.u - u_s) < 0.6 and abs(d.v - v_s) < 0.6, (d, u_s, v_s)


@pytest.mark.parametrize('world, under, visible', [
    ('occluders', (-2.4, -1.0), False), ('occluders', (-1.4, 0.0), False),
    ('occluders', (-3.4, -1.0), True), ('occluders', (-2.4, 0.6), True),
    ('canopy', (-2.4, 0.6), False), ('canopy', (-2.9, 0.6), False),
    ('canopy', (-3.4, 0.6), True), ('canopy', (-2.4, -1.0), True)])
def test_the_occluders_worlds_hide_the_target_under_their_tops(world, under, visible):
    """config/worlds/occluders.yaml and canopy.yaml: from 2.2 m the target under the
    shelf or a canopy is not found (their tops are light: nothing of the target's size is
    dark); beside them it is."""
    from vision_tracking.perception.detector import TargetDetector
    from vision_tracking.resources import data_path
    gray, expected, (u, v) = _scene(2.2, data_path('config', 'worlds', world + '.yaml'),
                                    target_xy=under)
    det = TargetDetector(selection='expected', target_area=0.254).detect(gray, expected)
    assert det.found == visible, (under, det)
    if visible:
        assert math.hypot(det.u - u, det.v - v) < 6.0


@pytest.mark.parametrize('world', ['occluders', 'canopy'])
@pytest.mark.parametrize('shape', ['rectangle', 'circle', 'figure8', 'star'])
def test_nothing_in_the_occluders_worlds_stands_in_the_targets_way(shape, world):
    """The target's collision box (0.79 m square at 0.22-0.38 m, yaw 0) along the default
    path and on its way there from its start clears every box of config/worlds/occluders.yaml
    and canopy.yaml at its height: by 5 cm at least (measured 7.5 cm, the shelf's posts;
    the first version's footbridge wall and table legs overlapped it by up to 0.43 m)."""
    from vision_tracking.control.driver import target_path
    from vision_tracking.resources import data_path
    from vision_tracking.sim.world import load_world
    half, z0, z1 = 0.395, 0.22, 0.38
    world = load_world(data_path('config', 'worlds', world + '.yaml'))
    boxes = [b for b in world.boxes if b.center[2] - b.size[2] / 2 < z1 and
             b.center[2] + b.size[2] / 2 > z0]
    path = target_path(path=shape)
    pts = np.array([path.at(x)[0] for x in np.linspace(0.0, path.length, 2000)])
    start = np.array(constants.TARGET_START[:2])
    way = start + np.linspace(0.0, 1.0, 200)[:, None] * (path.start - start)
    pts = np.vstack([way, pts])
    gaps = [np.maximum(np.abs(pts[:, 0] - b.center[0]) - half - b.size[0] / 2,
                       np.abs(pts[:, 1] - b.center[1]) - half - b.size[1] / 2).min()
            for b in boxes if abs(b.yaw) < 1e-9]
    assert len(gaps) == len(boxes) and min(gaps) >= 0.05, min(gaps)


def test_a_frozen_camera_is_a_lost_camera():
    """The same image again and again (a frozen camera, new stamps): after frozen_images of
    them in a row no target, until an image differs; off (0) by default: a still scene of
    the noiseless testbed camera is detected every time."""
    moving = [scene(disc=(300.0 + 3 * k, 200.0)) for k in range(3)]
    still = moving[-1]
    d = TargetDetector(selection='rank', frozen_images=3)
    found = [d.step(0.1 * k, img)[0].found for k, img in enumerate(moving + [still] * 5)]
    # images 3, 4 repeat the last once and twice; 5, 6, 7 are the 3rd-5th repeats
    assert found == [True] * 5 + [False] * 3 and d.frozen
    det, _ = d.step(0.8, scene(disc=(320.0, 200.0)))
    assert det.found and not d.frozen
    off = TargetDetector(selection='rank')
    assert all(off.step(0.1 * k, still)[0].found for k in range(8)) and not off.frozen


@pytest.mark.parametrize('ahead', [0.5, 0.65])
def test_two_lookalikes_touching_are_not_taken_for_the_target_while_tracking(ahead):
    """The testbed's camera 2.3 m over the target with a look-alike ``ahead`` m beside it
    (their rotors touch: one dark area of about twice the target's): tracking with
    track_tolerance 1.5 gives no target (the follower coasts on its prediction) rather than
    the merged area's centroid, which is off the target by about half the gap (measured
    29 and 39 px with the tolerance off, the merged area 1.80 and 1.89 times the target's;
    they touch up to 0.8 m apart, and at 1.0 m are two areas again)."""
    import os
    import sys
    sys.path.insert(0, os.path.dirname(__file__))
    from sim_helpers import make_sim
    from vision_tracking.perception.detector import expected_area
    x, y = -2.4, -0.2
    sim = make_sim(tracker={'spawn': [x - 0.4, y, 2.3 + constants.TARGET_TOP, 0.0]},
                   target={'spawn': [x, y, 0.3, 0.0]},
                   vehicles=[{'ns': 'lookalike', 'spawn': [x + ahead, y, 0.3, 0.0],
                              'sensors': []}])
    try:
        gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
        T = sim.camera_pose('tracker')
        cam = sim.cfg.camera
        p = T.inverse().apply(np.array([x, y, constants.TARGET_TOP]))
        u, v = cam.fx * p[0] / p[2] + cam.cx, cam.fy * p[1] / p[2] + cam.cy
        expected = expected_area(0.254, cam.fx, cam.fy, T.t[2] - constants.TARGET_TOP)
    finally:
        sim.close()
    off = TargetDetector(selection='expected', target_area=0.254)
    off.previous = (u, v)                        # tracking: the target was there
    merged = off.detect(gray, expected)
    assert merged.found and merged.area > 1.6 * expected, merged
    assert math.hypot(merged.u - u, merged.v - v) > 20.0
    on = TargetDetector(selection='expected', target_area=0.254, track_tolerance=1.5)
    on.previous = (u, v)
    assert not on.detect(gray, expected).found
    # split: the merged area cut in two by its moments, the part nearest the last detection
    split = TargetDetector(selection='expected', target_area=0.254, track_split=1.3)
    split.previous = (u, v)
    got = split.detect(gray, expected)
    assert got.found and math.hypot(got.u - u, got.v - v) < 4.0, got


def render_pair(ahead, angle, lookalike_yaw=0.0):
    """The testbed's camera 2.4 m over the target (at (-2.4, -0.2)) with a look-alike
    ``ahead`` m from it at ``angle`` rad (world): (grey image, the target's (u, v) px,
    the look-alike's (u, v), the expected area px)."""
    import os
    import sys
    sys.path.insert(0, os.path.dirname(__file__))
    from sim_helpers import make_sim
    from vision_tracking.perception.detector import expected_area
    x, y = -2.4, -0.2
    lx, ly = x + ahead * math.cos(angle), y + ahead * math.sin(angle)
    sim = make_sim(tracker={'spawn': [x - 0.4, y, 2.4 + constants.TARGET_TOP, 0.0]},
                   target={'spawn': [x, y, 0.3, 0.0]},
                   vehicles=[{'ns': 'lookalike', 'spawn': [lx, ly, 0.3, lookalike_yaw],
                              'sensors': [], 'solid': False}])
    try:
        gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
        T = sim.camera_pose('tracker')
        cam = sim.cfg.camera
        pix = []
        for px, py in ((x, y), (lx, ly)):
            p = T.inverse().apply(np.array([px, py, constants.TARGET_TOP]))
            pix.append((cam.fx * p[0] / p[2] + cam.cx, cam.fy * p[1] / p[2] + cam.cy))
        expected = expected_area(0.254, cam.fx, cam.fy, T.t[2] - constants.TARGET_TOP)
    finally:
        sim.close()
    return gray, pix[0], pix[1], expected


@pytest.mark.parametrize('ahead,angle', [(0.4, 0.0), (0.5, 0.6), (0.6, 1.57), (0.8, 0.0),
                                         (0.8, 2.4)])
def test_a_merged_pair_is_split_by_its_moments(ahead, angle):
    """A look-alike 0.4-0.8 m from the target (one dark area of 1.8-2.0 times the target's,
    the merged centroid 20-40 px off it): with track_split 1.5, the part nearest the last
    detection is within 4 px (4 cm) of the target's centre, whichever side the look-alike
    is on (the mean shift before it: 1-11 px; at 0.8 m the merged area, 2.04 times the
    target's, was no candidate at all: the target was lost); and with the last detection
    nearer the look-alike, it is the look-alike's part that is taken."""
    gray, (u, v), (lu, lv), expected = render_pair(ahead, angle)
    det = TargetDetector(selection='expected', target_area=0.254, track_split=1.5)
    det.previous = (u, v)
    got = det.detect(gray, expected)
    assert got.found and math.hypot(got.u - u, got.v - v) < 4.0, (got, u, v)
    other = TargetDetector(selection='expected', target_area=0.254, track_split=1.5)
    other.previous = (lu, lv)
    got = other.detect(gray, expected)
    assert got.found and math.hypot(got.u - lu, got.v - lv) < 4.0, (got, lu, lv)


def test_a_point_of_the_plane_is_carried_from_one_view_into_another():
    """``carried``: a point of the target's plane seen at (u, v) from one camera pose is
    where that camera, moved and turned, sees it (to 1e-6 px); a ray that misses the plane
    is a ValueError."""
    from vision_tracking.geometry import rpy_to_matrix
    from vision_tracking.perception.detector import View, carried
    K = np.array([[268.5, 0.0, 319.5], [0.0, 268.5, 239.5], [0.0, 0.0, 1.0]])
    down = rpy_to_matrix(math.pi, 0.0, 0.0)            # optical z down
    a = View(K, down, np.array([0.0, 0.0, 2.7]), 0.335)
    b = View(K, rpy_to_matrix(0.12, -0.05, 0.3) @ down, np.array([0.2, -0.1, 2.6]), 0.335)
    P = np.array([0.4, -0.3, 0.335])

    def project(view):
        q = view.R.T @ (P - view.t)
        return K[0, 0] * q[0] / q[2] + K[0, 2], K[1, 1] * q[1] / q[2] + K[1, 2]
    u, v = carried(a, b, *project(a))
    assert (u, v) == pytest.approx(project(b), abs=1e-6)
    up = View(K, np.eye(3), np.array([0.0, 0.0, 2.7]), 0.335)   # looking up
    with pytest.raises(ValueError):
        carried(up, b, 319.5, 239.5)


@pytest.mark.parametrize('ahead,angle,roll,pitch,fails', [
    (0.55, 0.0, -0.12, 0.0, True), (0.55, 1.57, 0.0, -0.12, True),
    (0.55, 0.0, 0.12, 0.0, False), (0.55, 1.57, 0.0, 0.12, False)])
def test_the_last_detection_is_carried_by_the_cameras_motion(ahead, angle, roll, pitch,
                                                              fails):
    """The target tracked level with a look-alike merged beside it; in the next image the
    camera has rolled or pitched 0.12 rad (the whole scene moves 32 px, as a tracker
    braking hard did in a closed-loop run): with ``track_motion`` the last detection is
    carried into the new image and the target's part is taken (within 4 px); without it,
    in two of these four the look-alike's part is nearer the old pixel and is taken (60
    px off the target)."""
    from vision_tracking.geometry import rpy_to_matrix
    from vision_tracking.perception.detector import View, expected_area
    import os
    import sys
    sys.path.insert(0, os.path.dirname(__file__))
    from sim_helpers import make_sim
    x, y = -2.4, -0.2
    sim = make_sim(tracker={'spawn': [x, y - 0.4, 2.4 + constants.TARGET_TOP, 1.5708]},
                   target={'spawn': [x, y, 0.3, 0.0]},
                   vehicles=[{'ns': 'lookalike', 'spawn': [x + ahead * math.cos(angle),
                                                           y + ahead * math.sin(angle), 0.3,
                                                           0.0],
                              'sensors': [], 'solid': False}])
    try:
        cam = sim.cfg.camera
        K = np.array([[cam.fx, 0.0, cam.cx], [0.0, cam.fy, cam.cy], [0.0, 0.0, 1.0]])
        shots = []
        for r, p in ((0.0, 0.0), (roll, pitch)):
            sim.drones['tracker'].R = rpy_to_matrix(r, p, 1.5708)
            gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
            T = sim.camera_pose('tracker')
            q = T.inverse().apply(np.array([x, y, constants.TARGET_TOP]))
            shots.append((gray, View(K, T.R, T.t, constants.TARGET_TOP),
                          (cam.fx * q[0] / q[2] + cam.cx, cam.fy * q[1] / q[2] + cam.cy),
                          expected_area(0.254, cam.fx, cam.fy, T.t[2] - constants.TARGET_TOP)))
    finally:
        sim.close()
    (_, view0, uv0, _), (gray, view1, (u, v), expected) = shots
    errors = {}
    for on in (True, False):
        det = TargetDetector(selection='expected', target_area=0.254, track_split=1.5,
                             track_motion=on)
        det.previous, det.view = uv0, view0            # tracking: the target was there
        got = det.detect(gray, expected, view1)
        assert got.found
        errors[on] = math.hypot(got.u - u, got.v - v)
    assert errors[True] < 4.0, errors
    assert (errors[False] > 40.0) if fails else (errors[False] < 4.0), errors


@pytest.mark.parametrize('height,tilt,aside', [(2.4, 0.5, 0.6), (1.6, 0.5, 0.6)])
def test_one_target_seen_obliquely_is_not_split(height, tilt, aside):
    """The camera ``height`` m over the target, tilted ``tilt`` rad, ``aside`` m to its side:
    the target's one area is 1.4-1.5 times the expected (a tilted camera stretches it),
    its halves' centres 0.16-0.19 of its width apart at most: with track_split 1.3 it is
    taken whole, as with the split off (a split took half of it, 13 px off, and a fast
    target's estimates went 0.07 m off where they were 0.01)."""
    from vision_tracking.geometry import rpy_to_matrix
    from vision_tracking.perception.detector import expected_area
    import os
    import sys
    sys.path.insert(0, os.path.dirname(__file__))
    from sim_helpers import make_sim
    x, y = -2.4, -0.2
    sim = make_sim(tracker={'spawn': [x + aside, y - 0.4, height + constants.TARGET_TOP,
                                      1.5708]},
                   target={'spawn': [x, y, 0.3, 0.0]})
    try:
        sim.drones['tracker'].R = rpy_to_matrix(0.0, tilt, 1.5708)
        gray = cv2.cvtColor(sim.render('tracker'), cv2.COLOR_RGB2GRAY)
        T = sim.camera_pose('tracker')
        cam = sim.cfg.camera
        q = T.inverse().apply(np.array([x, y, constants.TARGET_TOP]))
        uv = (cam.fx * q[0] / q[2] + cam.cx, cam.fy * q[1] / q[2] + cam.cy)
        expected = expected_area(0.254, cam.fx, cam.fy, T.t[2] - constants.TARGET_TOP)
    finally:
        sim.close()
    got = {}
    for split in (0.0, 1.3):
        det = TargetDetector(selection='expected', target_area=0.254, track_split=split)
        det.previous = uv
        got[split] = det.detect(gray, expected)
        assert got[split].found
    assert got[1.3].area > 1.3 * expected               # a split candidate by its size
    assert (got[1.3].u, got[1.3].v) == (got[0.0].u, got[0.0].v)


def test_an_image_waits_for_the_pose_at_its_stamp():
    """``ViewWait``: an image that came before its instant's pose (the latest 25 ms before
    it: a lidar period) is held, and handed on when a pose at or after its stamp comes; the
    next image hands on one whose pose never came; an image whose pose is there, or whose
    latest pose is further behind than the slack (a slow pose source), or with no pose at
    all, is not held."""
    from vision_tracking.perception.detector import ViewWait
    w = ViewWait(0.03)
    assert w.offer(1.00, 'a', False, 0.975) == []          # its pose is due: held
    assert w.pose(0.99) == []                               # not yet its stamp
    assert w.pose(1.00) == ['a']                            # its pose: handed on
    assert w.pose(1.05) == []                               # once
    assert w.offer(1.05, 'b', True, 1.05) == ['b']          # its pose is there
    assert w.offer(1.10, 'c', False, 1.05) == ['c']         # 50 ms behind: not waited for
    assert w.offer(1.15, 'd', False, None) == ['d']         # no pose at all
    assert w.offer(1.20, 'e', False, 1.175) == []
    assert w.offer(1.25, 'f', False, 1.175) == ['e', 'f']   # e's pose never came
    assert w.offer(1.30, 'g', False, 1.30) == ['g']         # latest at its stamp: not before


def test_a_merged_candidate_is_larger_than_track_split_targets_not_smaller():
    """Two of the target's look touching make one area of twice the expected: it is split
    and the part nearest the last detection taken. The same area where the expected is
    twice as large (it is half the expected: a target half hidden) is not split: it is
    taken whole (a split took one half of it: the sign of the size ratio)."""
    side = 40                                               # px, one square's side
    img = np.full((480, 640), 255, np.uint8)
    img[200:200 + side, 200:200 + 2 * side] = 0             # two squares side by side
    whole = (199.5 + side, 199.5 + 0.5 * side)              # the area's centroid
    # (the expected width, from target_width, under twice the halves' distance: a split
    # candidate would be split)
    for expected, width, split in ((side * side, 0.504, True), (4 * side * side, 0.3, False)):
        # solid squares fill their box (max_fill 1)
        det = TargetDetector(selection='expected', target_area=0.254, track_split=1.5,
                             max_fill=1.0, size_tolerance=3.0, target_width=width)
        det.previous = (200 + 0.5 * side, 200 + 0.5 * side)
        got = det.detect(img, float(expected))
        assert got.found
        off = math.hypot(got.u - whole[0], got.v - whole[1])
        if split:
            assert abs(off - 0.5 * side) < 1.0, (got, whole)    # the left square's centre
        else:
            assert off < 1.0, (got, whole)
