cmake_minimum_required(VERSION 3.0.2)
project(vision_tracking)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs
  sensor_msgs nav_msgs)

catkin_python_setup()

add_message_files(FILES TargetDetection.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs nav_msgs)

catkin_install_python(PROGRAMS
  scripts/sim_bridge
  scripts/target_detector
  scripts/target_localizer
  scripts/target_driver
  scripts/offline_algorithm1
  scripts/scan_matcher
  scripts/static_frames
  scripts/trajectory_follower
  scripts/evaluator
  scripts/ground_truth_path
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY launch config rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/sim_topics.test)
  add_rostest(test/rostest/perception.test)
  add_rostest(test/rostest/localization.test)
  add_rostest(test/rostest/demo_paper_rectangle.test)
  add_rostest(test/rostest/demo_paper_circle.test)
  add_rostest(test/rostest/demo_live_rectangle.test)
  add_rostest(test/rostest/demo_record.test)
endif()
