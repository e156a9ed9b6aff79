cmake_minimum_required(VERSION 3.0.2)
project(vision_tracking)

find_package(catkin REQUIRED COMPONENTS std_msgs geometry_msgs sensor_msgs nav_msgs)

catkin_python_setup()

catkin_package(CATKIN_DEPENDS std_msgs geometry_msgs sensor_msgs nav_msgs)

catkin_install_python(PROGRAMS
  scripts/sim_bridge
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY launch config rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/sim_topics.test)
endif()
