"""Any number of vehicles: each its namespace, spawn, sensors, frames and noise (no master)."""
import math

import numpy as np
import pytest

from sim_helpers import make_sim, run_for
from vision_tracking.sim.messages import Publishers

UAV2 = {'ns': 'uav2', 'spawn': [-2.3744, 0.9, 2.2, math.pi / 2], 'sensors': ['camera', 'lidar',
                                                                            'baro', 'imu']}


def test_each_vehicle_has_its_readings_at_its_rates():
    sim = make_sim(vehicles=[UAV2, {'ns': 'uav3', 'spawn': [1.0, 1.0, 1.5, 0.0],
                                    'sensors': ['baro'], 'ground_truth_tf': True}])
    try:
        got = {}
        run_for(sim, 1.0, lambda s, r: [got.setdefault((x.role, x.sensor), []).append(x)
                                        for x in r])
        assert len(got['uav2', 'camera']) == 20 and len(got['uav2', 'lidar']) == 40
        assert len(got['uav2', 'imu']) == 100 and len(got['uav2', 'baro']) == 10
        assert ('uav2', 'sonar') not in got
        assert len(got['uav3', 'baro']) == 10 and len(got['uav3', 'ground_truth']) == 100
        assert not [k for k in got if k[0] == 'uav3' and k[1] not in ('baro', 'ground_truth')]
        # the default vehicles are still there, with their own sensors
        assert len(got['tracker', 'camera']) == 20 and len(got['target', 'ground_truth']) == 100
        # hovering where they were spawned (1 s after the start)
        gt = got['uav2', 'ground_truth'][-1].data
        assert np.allclose(gt.pos, UAV2['spawn'][:3], atol=0.05)
        assert np.allclose(got['uav3', 'ground_truth'][-1].data.pos, [1, 1, 1.5], atol=0.05)
        # each vehicle's noise has its own stream: same model, different draws
        b2 = np.array([x.data for x in got['uav2', 'baro']])
        b3 = np.array([x.data for x in got['uav3', 'baro']])
        assert abs(sim.baro['uav2'].bias - sim.baro['uav3'].bias) > 1e-6
        assert np.all(np.abs(b2 - 2.2 - sim.baro['uav2'].bias) < 0.5)
        assert np.all(np.abs(b3 - 1.5 - sim.baro['uav3'].bias) < 0.5)
        # uav2 (at 2.2 m, 1.5 m to the tracker's side) sees the floor, not itself
        img = got['uav2', 'camera'][-1].data
        assert img.shape == (480, 640)               # mono8 (hector's L8)
        scan = got['uav2', 'lidar'][-1].data
        assert np.isfinite(scan).mean() > 0.5
    finally:
        sim.close()


def test_a_vehicle_sees_another_one():
    # uav2 hovers 1 m under the tracker's camera: the tracker's image darkens there, and
    # uav2's own image does not hold uav2
    spawn = [-2.3744, -0.6065 + 0.4, 1.6, 0.0]     # the camera is 0.4 m ahead, yaw pi/2
    sim = make_sim(vehicles=[{'ns': 'uav2', 'spawn': spawn, 'sensors': ['camera']}])
    try:
        imgs = {}
        run_for(sim, 0.1, lambda s, r: imgs.update({x.role: x.data for x in r
                                                    if x.sensor == 'camera'}))
        centre = imgs['tracker'][200:280, 280:360].mean()
        alone = make_sim()
        try:
            ref = {}
            run_for(alone, 0.1, lambda s, r: ref.update({x.role: x.data for x in r
                                                         if x.sensor == 'camera'}))
        finally:
            alone.close()
        assert centre < ref['tracker'][200:280, 280:360].mean() - 40
    finally:
        sim.close()


def test_frames_and_topics_are_under_each_namespace():
    sim = make_sim(vehicles=[UAV2], tracker={'ns': 'uav1', 'ground_truth_tf': True})
    try:
        sent, tfs = [], []
        out = Publishers(sim.cfg, lambda t, m: sent.append((t, m)), tfs.append)
        topics = [t for t, _ in out.topics()]
        assert 'uav2/downward_cam/camera/image' in topics and 'uav2/scan' in topics
        assert 'uav2/sonar_height' not in topics and 'uav1/sonar_height' in topics
        static = {(m.header.frame_id, m.child_frame_id) for m in out.static_transforms()}
        assert ('uav2/base_link', 'uav2/laser0_frame') in static
        assert ('uav2/base_link', 'uav2/downward_cam_optical_frame') in static
        assert ('uav1/base_link', 'uav1/sonar_link') in static
        assert len(static) == len(out.static_transforms())
        for _ in range(int(0.2 * sim.cfg.physics_rate)):
            for r in sim.step():
                out.handle(r)
        frames = {}
        for t, m in sent:
            frames.setdefault(t, set()).add(m.header.frame_id)
        # hector's frame conventions: the barometer in the vehicle's frame, ground truth
        # in world, each sensor in its own frame under the vehicle's namespace
        assert frames['uav2/pressure_height'] == {'uav2/base_link'}
        assert frames['uav1/pressure_height'] == {'uav1/base_link'}
        assert frames['uav2/scan'] == {'uav2/laser0_frame'}
        assert frames['uav2/ground_truth/state'] == {'world'}
        assert frames['uav2/downward_cam/camera/image'] == {'uav2/downward_cam_optical_frame'}
        # ground-truth tf only for the vehicles that ask for it; no child frame twice
        children = {m.child_frame_id for m in tfs}
        assert children == {'uav1/base_link', 'target/base_link'}
    finally:
        sim.close()


@pytest.mark.parametrize('n', [0, 3])
def test_seeds_of_the_default_vehicles_do_not_depend_on_the_others(n):
    # adding vehicles far away leaves the tracker's noise as it was (its streams are
    # numbered by its place in the list, and it comes first)
    def baro(**kw):
        s = make_sim(seed=5, **kw)
        try:
            out = []
            run_for(s, 0.5, lambda sim_, r: out.extend(x.data for x in r
                                                       if x.role == 'tracker'
                                                       and x.sensor == 'baro'))
            return np.array(out)
        finally:
            s.close()
    extra = [{'ns': 'u%d' % i, 'spawn': [8.0 + i, 8.0, 1.0, 0.0], 'sensors': ['baro']}
             for i in range(n)]
    assert np.array_equal(baro(), baro(vehicles=extra))


@pytest.mark.parametrize('solid', [True, False])
def test_a_vehicle_that_is_not_solid_passes_through_the_others(solid):
    """A look-alike spawned 0.3 m beside the target, their 0.79 m collision boxes
    overlapping: solid, the two are pushed apart; not solid (``solid`` false, the
    look-alikes'), both hover where they were spawned."""
    sim = make_sim()
    x, y, z = sim.drones['target'].pos.tolist()
    sim.close()
    spawn = [x + 0.3, y, z, 0.0]
    sim = make_sim(vehicles=[{'ns': 'twin', 'spawn': spawn, 'sensors': [], 'solid': solid}])
    try:
        gt = {}
        run_for(sim, 1.0, lambda s, r: gt.update({x.role: x.data for x in r
                                                  if x.sensor == 'ground_truth'}))
        moved = np.linalg.norm(gt['twin'].pos[:2] - spawn[:2])
        moved_target = np.linalg.norm(gt['target'].pos[:2] - [x, y])
        if solid:
            assert moved + moved_target > 0.1
        else:
            assert moved < 0.02 and moved_target < 0.02
    finally:
        sim.close()


@pytest.mark.parametrize('solid', [True, False])
def test_a_vehicle_that_is_not_solid_passes_through_the_world(solid):
    """Spawned inside a pillar of the indoor world (pillar_1, 0.35 m square at (-0.2, 1.6)):
    solid, it is pushed out of it; not solid, it hovers where it was spawned."""
    spawn = [-0.2, 1.6, 0.3, 0.0]
    sim = make_sim(vehicles=[{'ns': 'twin', 'spawn': spawn, 'sensors': [], 'solid': solid}])
    try:
        gt = {}
        run_for(sim, 1.0, lambda s, r: gt.update({x.role: x.data for x in r
                                                  if x.sensor == 'ground_truth'}))
        moved = np.linalg.norm(gt['twin'].pos - spawn[:3])
        assert (moved > 0.1) if solid else (moved < 0.02), moved
    finally:
        sim.close()
