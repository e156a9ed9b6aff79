"""Helpers for the simulator tests: small worlds and step loops."""
import os
import tempfile

import yaml

from vision_tracking.sim.simulator import SimConfig, Simulator


def world_file(boxes, ground_color=(0.86, 0.84, 0.8)):
    """Path of a temporary world file holding ``boxes`` (list of dicts)."""
    fd, path = tempfile.mkstemp(suffix='.yaml')
    with os.fdopen(fd, 'w') as f:
        yaml.safe_dump({'ground': {'size': [40, 40], 'color': list(ground_color)},
                        'boxes': boxes}, f)
    return path


def make_sim(warn=None, **params):
    """A Simulator with ``params`` over the defaults."""
    return Simulator(SimConfig(params), warn=warn)


def run_for(sim, seconds, on_step=None):
    """Step ``sim`` for ``seconds`` of sim time; on_step(sim, readings) after each step."""
    n = int(round(seconds * sim.cfg.physics_rate))
    for _ in range(n):
        readings = sim.step()
        if on_step:
            on_step(sim, readings)


from vision_tracking.scripted_flights import fly_target  # noqa: E402,F401
