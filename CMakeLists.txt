cmake_minimum_required(VERSION 3.0.2)
project(vision_tracking)

find_package(catkin REQUIRED COMPONENTS actionlib_msgs message_generation nav_msgs std_msgs)

catkin_python_setup()

add_message_files(FILES TargetDetection.msg Tick.msg)
# trajectory_follower's actions (actionlib): track_target, follow_path
add_action_files(FILES FollowPath.action TrackTarget.action)
generate_messages(DEPENDENCIES actionlib_msgs nav_msgs std_msgs)

catkin_package(CATKIN_DEPENDS actionlib_msgs message_runtime nav_msgs std_msgs)

catkin_install_python(PROGRAMS
  scripts/sim_bridge
  scripts/target_detector
  scripts/target_localizer
  scripts/target_driver
  scripts/offline_algorithm1
  scripts/scan_matcher
  scripts/trajectory_follower
  scripts/evaluator
  scripts/ground_truth_path
  scripts/replay_player
  scripts/sweep
  scripts/reconfigure
  scripts/pose_fusion
  scripts/slam_stand_in
  scripts/rviz_namespaces
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# the data files (parameters, worlds, rviz configs): found through rospkg at run time
install(DIRECTORY config launch rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  foreach(launch_file sim perception target localization demo)
    roslaunch_add_file_check(launch/${launch_file}.launch USE_TEST_DEPENDENCIES)
  endforeach()
  roslaunch_add_file_check(launch/view_bag.launch USE_TEST_DEPENDENCIES bag:=run.bag)
  # pytest (Debian's catkin has no catkin_add_pytests): unit tests without a master, and
  # node tests that start their own; results in the catkin test results like the rest
  foreach(suite unit node)
    catkin_run_tests_target(pytest ${suite} pytest-${suite}.xml
      COMMAND "${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/test/${suite} --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-${suite}.xml"
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endforeach()
  add_rostest(test/rostest/sim_topics.test)
  add_rostest(test/rostest/perception.test)
  add_rostest(test/rostest/perception_live.test)
  add_rostest(test/rostest/localization.test)
  add_rostest(test/rostest/demo_paper_rectangle.test)
  add_rostest(test/rostest/demo_paper_circle.test)
  add_rostest(test/rostest/demo_live_rectangle.test)
  add_rostest(test/rostest/demo_live_external.test)
  add_rostest(test/rostest/demo_live_action.test)
  add_rostest(test/rostest/demo_record.test)
  add_rostest(test/rostest/demo_live_z22.test)
  add_rostest(test/rostest/demo_live_lockstep.test)
  add_rostest(test/rostest/demo_live_search.test)
  add_rostest(test/rostest/demo_live_lookalike.test)
  add_rostest(test/rostest/node_death_scan_matcher_paper.test)
  add_rostest(test/rostest/node_death_scan_matcher_live.test)
  add_rostest(test/rostest/node_death_detector.test)
  add_rostest(test/rostest/node_death_localizer.test)
  add_rostest(test/rostest/node_death_follower.test)
  add_rostest(test/rostest/node_death_follower_paper.test)
  add_rostest(test/rostest/fuzz_live.test)
  add_rostest(test/rostest/two_trackers.test)
endif()
