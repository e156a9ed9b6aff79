"""The ROS side the nodes share: params, life cycle, diagnostics, reconnection, tf,
publishers, the simulator's start-up handshake, dynamic_reconfigure, and the parts of
the follower and the scan matcher nodes that are not the node (actions, outputs)."""
