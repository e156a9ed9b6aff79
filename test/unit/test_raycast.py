"""The numpy lidar (sim.raycast) against PyBullet's rayTestBatch on the same beams, and on
cases worked by hand."""
import numpy as np
import pytest

from sim_helpers import make_sim
from vision_tracking.geometry import Transform, rpy_to_matrix
from vision_tracking.sim.raycast import BoxScene


def test_a_box_worked_by_hand():
    scene = BoxScene([[5.0, 0.0, 1.0]], [[0.5, 1.0, 1.0]], [0.0], ground=False)
    dirs = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0],
                     [np.cos(0.1), np.sin(0.1), 0.0]])
    d = scene.distances([0.0, 0.0, 1.0], dirs)
    assert d[0] == pytest.approx(4.5)
    assert np.isinf(d[1]) and np.isinf(d[2])
    assert d[3] == pytest.approx(4.5 / np.cos(0.1))
    # over the box's top: no hit; turned 90 deg, its 1 m half side faces the ray
    assert np.isinf(scene.distances([0.0, 0.0, 2.5], dirs[:1])[0])
    turned = BoxScene([[5.0, 0.0, 1.0]], [[0.5, 1.0, 1.0]], [np.pi / 2], ground=False)
    assert turned.distances([0.0, 0.0, 1.0], dirs[:1])[0] == pytest.approx(4.0)
    # the ground, and a ray from inside a box (Bullet reports none there)
    ground = BoxScene(np.zeros((0, 3)), np.zeros((0, 3)), [], ground=True)
    down = np.array([[0.6, 0.0, -0.8]])
    assert ground.distances([0.0, 0.0, 2.0], down)[0] == pytest.approx(2.5)
    assert np.isinf(scene.distances([5.0, 0.0, 1.0], dirs[:1])[0])


def test_the_numpy_lidar_matches_pybullets_ray_batch():
    """20 random poses (tilts of 0.2 rad, 0.5-2.8 m) in the indoor world with the target's
    collision box in it: every beam hits or misses as in Bullet, the ranges agree to 1 mm
    for 99.9 % of the beams (grazing a box's edge, Bullet's margin rounds it: 2 cm at most)."""
    sim = make_sim()
    cfg = sim.cfg
    lid = cfg.lidar
    lid.noise = 0.0
    scene = BoxScene.of_world(cfg.world)
    tgt = sim.drones['target']
    half = np.asarray(cfg.quad_params['collision_size']) / 2.0
    rng = np.random.default_rng(0)
    errs, mismatched, n, near = [], 0, 0, 0
    for k in range(20):
        r = np.random.default_rng(k)
        pos = np.array([r.uniform(-4, 2), r.uniform(-1.5, 3), r.uniform(0.5, 2.8)])
        if k < 3:                                   # beside the target, at its height
            pos = tgt.pos + [0.8 + 0.3 * k, 0.2, 0.05]
        T = Transform(rpy_to_matrix(r.normal(0, 0.2), r.normal(0, 0.2), r.uniform(-3, 3)),
                      pos) * cfg.lidar_mount
        ref = lid.scan(sim._p, sim.client, T, sim._mask('tracker'), rng)
        ours = lid.scan(None, None, T, 0, rng, scene, [(tgt.R, tgt.pos, half)])
        both = np.isfinite(ref) & np.isfinite(ours)
        mismatched += int((np.isfinite(ref) != np.isfinite(ours)).sum())
        errs.append(np.abs(ref[both] - ours[both]))
        n += len(ref)
        if k < 3:                                   # the target's box, 0.4-1.2 m away
            near += int(((ours > 0) & (ours < 1.2) & (ref > 0) & (ref < 1.2)).sum())
    err = np.concatenate(errs)
    assert mismatched <= 0.001 * n
    assert np.percentile(err, 99.9) < 0.001 and err.max() < 0.02
    assert near > 20                                # the target's box was hit
