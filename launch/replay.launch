<launch>
  <!-- Re-run localization and perception on a bag that demo.launch record:=true wrote (or
       a real drone's bag with the same topics) and score them against the bag's ground
       truth: the same metrics.json, TUM files and figures as a live run, in output_dir.
       Only the sensors, the ground truths and the run's state topics are played: the
       recorded estimates (slam_out_pose, its map -> tracker/base_link on /tf, the
       detections, target positions) are made again here. /tf is not played (the
       target's world -> target/base_link there is for rviz only) but with
       localization:=tf, where the recorded pose is the one used; /tf_static is
       (world -> map and the sensor mounts). The player waits until every topic it plays
       has a subscriber, so that no node misses the start, and holds while the pipeline
       lags. -->
  <arg name="bag" doc="the bag file (absolute path)"/>
  <arg name="output_dir" default="$(optenv VT_OUTPUT_DIR /tmp/vision_tracking)/replay"
       doc="where metrics.json and the figures go"/>
  <arg name="rate" default="1.0" doc="the most the bag plays faster than real time (0: as fast as the pipeline keeps up)"/>
  <arg name="mode" default="live" doc="the recorded run's mode: paper | live"/>
  <arg name="path" default="rectangle" doc="the recorded run's target path (the figures' title)"/>
  <arg name="transform" default="$(eval 'scale' if arg('mode') == 'paper' else 'pinhole')"
       doc="scale (Eq. 1) | pinhole"/>
  <arg name="selection" default="$(eval 'rank' if arg('mode') == 'paper' and arg('transform') == 'scale' else 'expected')"
       doc="the detector's selection"/>
  <arg name="localization" default="scan_matcher"
      
           doc="scan_matcher (matched again on the bag's scans) | external_2d (pose_fusion on the bag's 2D pose, slam_out_pose and poseupdate) | tf
                (the bag's /tf played: the recorded pose)"/>
  <arg name="tracker_x" default="-2.3744" doc="the recorded run's start pose (the scan matcher's initial pose)"/>
  <arg name="tracker_y" default="-0.6065"/>
  <arg name="tracker_z" default="2.68734"/>
  <arg name="tracker_yaw" default="1.5708"/>
  <arg name="follower" default="false"
      
           doc="also run the follower, dry: it publishes its cmd_vel on cmd_vel_replay and moves nothing (its state, waypoints and reached then
                replace the recorded ones)"/>
  <arg name="max_duration" default="400" doc="s of sim time after which the evaluation is cut"/>
  <arg name="rviz" default="false" doc="open rviz with rviz/tracking.rviz (the same config as a live run's)"/>
  <arg name="config" default="$(eval find('vision_tracking') + ('/config/paper.yaml' if arg('mode') == 'paper' else '/config/live.yaml'))"/>
  <param name="/use_sim_time" value="true"/>

  <!-- what is played beside the sensors: the recorded follower's topics unless the follower
       runs again, and the localization's inputs that are not re-made -->
  <arg name="_follower" value="$(eval '' if arg('follower') else
      ', /tracker/trajectory_follower/state, /tracker/trajectory_follower/waypoints, '
      '/tracker/trajectory_follower/reached')"/>
  <arg name="_localization" value="$(eval {'external_2d': ', /tracker/slam_out_pose, /tracker/poseupdate',
                                          'tf': ', /tf'}.get(arg('localization'), ''))"/>
  <!-- and the pose that answers each scan (or the recorded 2D pose) -->
  <arg name="_pose_answer" value="$(eval {'scan_matcher': '/tracker/slam_out_pose:/tracker/scan, ',
                                         'external_2d': '/tracker/pose:/tracker/slam_out_pose, '
                                         }.get(arg('localization'), ''))"/>
  <!-- the bag with its clock, paced by the pipeline: it holds while the re-made pose or
       detections lag (replay_player; rosbag play does not wait, and on a loaded machine
       the scan matcher fell behind) -->
  <node pkg="vision_tracking" type="replay_player" name="play">
    <param name="bag" value="$(arg bag)"/>
    <param name="max_rtf" value="$(arg rate)"/>
    <rosparam param="topics" subst_value="true">
      [/tf_static, /tracker/downward_cam/camera/image, /tracker/downward_cam/camera/camera_info,
       /tracker/scan, /tracker/raw_imu, /tracker/pressure_height, /tracker/sonar_height,
       /tracker/ground_truth/state, /target/ground_truth/state, /target/target_driver/state
       $(arg _follower) $(arg _localization)]
    </rosparam>
    <!-- each played scan answered by its pose, each image by its detection, before more
         is played: an image then finds its camera pose in tf, as live -->
    <rosparam param="answers" subst_value="true">
      [$(arg _pose_answer)/tracker/target_detection:/tracker/downward_cam/camera/image]
    </rosparam>
  </node>

  <include file="$(find vision_tracking)/launch/localization.launch">
    <arg name="localization" value="$(arg localization)"/>
    <arg name="external_pose" value="none"/>
    <arg name="x" value="$(arg tracker_x)"/>
    <arg name="y" value="$(arg tracker_y)"/>
    <arg name="z" value="$(arg tracker_z)"/>
    <arg name="yaw" value="$(arg tracker_yaw)"/>
    <arg name="world_to_map" value="false"/>
  </include>
  <include file="$(find vision_tracking)/launch/perception.launch">
    <arg name="transform" value="$(arg transform)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="initial_position" value="[$(arg tracker_x), $(arg tracker_y), $(arg tracker_z)]"/>
    <arg name="selection" value="$(arg selection)"/>
    <arg name="respawn" value="false"/>
  </include>
  <group ns="tracker">
    <!-- a bag's images come in bursts when the player runs fast: none dropped -->
    <param name="target_detector/image_queue_size" value="10"/>
    <node if="$(arg follower)" pkg="vision_tracking" type="trajectory_follower"
          name="trajectory_follower" output="screen">
      <param name="mode" value="$(arg mode)"/>
      <remap from="cmd_vel" to="cmd_vel_replay"/>
      <remap from="target_state" to="/target/target_driver/state"/>
    </node>
  </group>
  <group if="$(arg rviz)">
    <node pkg="vision_tracking" type="ground_truth_path" name="ground_truth_path" ns="target"/>
    <node pkg="vision_tracking" type="ground_truth_path" name="ground_truth_path" ns="tracker"/>
    <!-- in the tracker's namespace: the config's topics are relative -->
    <node pkg="rviz" type="rviz" name="rviz" ns="tracker" args="-d $(find vision_tracking)/rviz/tracking.rviz"/>
  </group>
  <node pkg="vision_tracking" type="evaluator" name="evaluator" output="screen" required="true">
    <param name="mode" value="$(arg mode)"/>
    <param name="path" value="$(arg path)"/>
    <param name="transform" value="$(arg transform)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="max_duration" value="$(arg max_duration)"/>
    <!-- the bag ends about 1 s after the target's done (the recorder stopped with the live
         evaluator): the replay's clock stops there -->
    <param name="settle" value="0.5"/>
  </node>
</launch>
