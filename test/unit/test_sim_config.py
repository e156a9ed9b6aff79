"""Bad simulator parameters stop it at start with a message naming the parameter."""
import pytest

from vision_tracking.config import ConfigError
from vision_tracking.sim.simulator import SimConfig
from vision_tracking.sim.world import parse_world


@pytest.mark.parametrize('params, name', [
    ({'camera': {'rate': -20.0}}, '~camera/rate'),
    ({'lidar': {'rate': 0}}, '~lidar/rate'),
    ({'imu': {'rate': 'fast'}}, '~imu/rate'),
    ({'tracker': {'sensors': ['camera', 'radar']}}, "'radar'"),
    ({'world_file': '/no/such/world.yaml'}, '~world_file'),
    ({'physics_rate': 100}, '~physics_rate'),
    ({'renderer': 'vulkan'}, '~renderer'),
    ({'tracker': {'spawn': [0, 0, 1]}}, '~tracker/spawn'),
    ({'camera': {'encoding': 'yuv422'}}, '~camera/encoding'),
    ({'quadrotor': {'mass': -1}}, '~quadrotor/mass'),
    ({'quadrotor': {'weight': 1}}, '~quadrotor/weight'),
    ({'cameras': {}}, '~cameras'),
    ({'vehicles': [{'ns': 'uav3'}]}, '~vehicles[0]/spawn'),
    ({'vehicles': [{'ns': 'uav3', 'spawn': [0, 0, 1, 0], 'sensors': ['sonar', 'gps']}]},
     "~vehicles[0]/sensors: unknown sensor 'gps'"),
    ({'vehicles': [{'ns': 'tracker', 'spawn': [0, 0, 1, 0]}]}, '~vehicles[0]/ns'),
    ({'vehicles': [{'ns': 'uav3', 'spawn': [0, 0, 1]}]}, '~vehicles[0]/spawn'),
    ({'vehicles': [{'ns': 'uav3', 'spawn': [0, 0, 1, 0], 'colour': 'red'}]},
     '~vehicles[0]/colour'),
    ({'vehicles': ['uav3']}, '~vehicles[0]'),
    ({'vehicles': [{'ns': 'u%d' % i, 'spawn': [i, 0, 1, 0]} for i in range(13)]},
     '~vehicles'),
])
def test_bad_parameter_is_named(params, name):
    with pytest.raises(ConfigError) as e:
        SimConfig(params)
    assert name in str(e.value)


def test_bad_world_data_is_named():
    with pytest.raises(ConfigError) as e:
        parse_world({'boxes': [{'name': 'w1', 'center': [0, 0], 'size': [1, 1, 1]}]})
    assert 'w1' in str(e.value) and 'center' in str(e.value)
    with pytest.raises(ConfigError):
        parse_world({'boxes': [{'center': [0, 0, 0], 'size': [1, -1, 1]}]})


def test_defaults_are_the_papers_initial_condition():
    c = SimConfig({})
    assert c.vehicles['tracker']['spawn'][:3] == (-2.3744, -0.6065, 2.68734)
    assert c.camera.width == 640 and c.camera.height == 480
    assert c.camera.fx == pytest.approx(268.5, abs=0.1)
    assert c.lidar.beams == 1081
