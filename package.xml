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
  <!-- TargetDetection.msg holds a std_msgs/Header -->
  <depend>std_msgs</depend>
  <!-- the follower's actions (action/*.action): actionlib_msgs, and nav_msgs/Path -->
  <depend>actionlib_msgs</depend>
  <depend>nav_msgs</depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>message_runtime</exec_depend>

  <exec_depend>genpy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <!-- tf2_ros's static_transform_publisher comes with Debian's tf2-tools -->
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>dynamic_reconfigure</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- The distribution's packages (rosdep installs them with apt); pybullet has no
       distribution package: its key installs it with pip (requirements-ros.txt gives the
       version that works beside the distribution's numpy, doc/setup.md). -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-pybullet-pip</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <!-- Dask (sweeps: make sweep) has no rosdep key: requirements-sweep.txt -->

  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-xlib</test_depend>
  <test_depend>python3-catkin-lint</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>python3-psutil</test_depend>
</package>
