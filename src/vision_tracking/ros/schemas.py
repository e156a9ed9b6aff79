"""Every node's parameter schema, by node name, and where its values live in config/.

The docs' parameter tables are made from these (``tools/doc_params.py``, in doc/); a test
checks that doc/ and config/*.yaml agree with them.
"""
from vision_tracking.nodes import (evaluator, ground_truth_path, pose_fusion, replay_player,
                                   scan_matcher, sim_bridge, slam_stand_in, target_detector,
                                   target_driver, target_localizer, trajectory_follower)

NODES = {
    'sim_bridge': sim_bridge.SCHEMA,
    'target_detector': target_detector.SCHEMA,
    'target_localizer': target_localizer.SCHEMA,
    'target_driver': target_driver.SCHEMA,
    'scan_matcher': scan_matcher.SCHEMA,
    'pose_fusion': pose_fusion.SCHEMA,
    'slam_stand_in': slam_stand_in.SCHEMA,
    'trajectory_follower': trajectory_follower.SCHEMA,
    'evaluator': evaluator.SCHEMA,
    'ground_truth_path': ground_truth_path.SCHEMA,
    'replay_player': replay_player.SCHEMA,
}

CONFIGS = {
    # file in config/: None = the whole file is one node's ~params, else {section: node}
    'sim.yaml': 'sim_bridge',
    'localization.yaml': 'scan_matcher',
    'target.yaml': 'target_driver',
    'paper.yaml': {'target_detector': 'target_detector',
                   'target_localizer': 'target_localizer',
                   'trajectory_follower': 'trajectory_follower'},
    'live.yaml': {'target_detector': 'target_detector',
                  'target_localizer': 'target_localizer',
                  'trajectory_follower': 'trajectory_follower'},
    'fast_targets.yaml': {'trajectory_follower': 'trajectory_follower'},   # over live.yaml
    'occlusions.yaml': {'trajectory_follower': 'trajectory_follower'},     # over live.yaml
}
