<?xml version="1.0"?>
<package format="3">
  <name>vision_tracking</name>
  <version>0.1.0</version>
  <description>
    Vision-based tracking of a moving target by a quadrotor (after "Vision-based Tracking
    by a Quadrotor on ROS"): Algorithm 1 blob detection on a downward camera, the paper's
    coordinate transform and a pinhole one, a 2D lidar scan matcher, PID trajectory
    following, and a headless PyBullet testbed that publishes hector_quadrotor's topics.
  </description>
  <maintainer email="vision_tracking@example.com">vision_tracking developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_depend>std_msgs</build_depend>
  <build_depend>geometry_msgs</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>nav_msgs</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- Pinned in requirements.txt and installed into the venv by `make build`
       (numpy < 2 for Debian's compiled ROS extensions). -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-pybullet</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-scipy</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
