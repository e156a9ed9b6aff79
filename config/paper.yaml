# The paper's parameters, one section per node (load this file in the tracker's
# namespace: each section becomes that node's private parameters). The paper's values are
# the schemas' defaults (doc/nodes.md): only what differs goes here.
target_detector: {}
target_localizer: {}
trajectory_follower: {}
