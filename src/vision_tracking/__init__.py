"""vision_tracking: vision-based tracking of a moving target by a quadrotor.

ROS-free core modules live here (numpy, cv2, pybullet); the ROS nodes are in
:mod:`vision_tracking.nodes`.
"""
