<launch>
  <!-- The whole system: the testbed, localization, perception, the target's path, the
       follower and the evaluation; ends by itself when the scenario is done. -->
  <arg name="mode" default="paper" doc="paper | live"/>
  <arg name="path" default="rectangle" doc="rectangle | circle | figure8 | star (sharp turns) | random (seeded by seed) | waypoints | teleop"/>
  <arg name="transform" default="$(eval 'scale' if arg('mode') == 'paper' else 'pinhole')"
       doc="scale (default in paper mode) | pinhole (default in live mode)"/>
  <arg name="selection" default="$(eval 'rank' if arg('mode') == 'paper' and arg('transform') == 'scale' else 'expected')"
       doc="the detector's: rank (the paper's R, with its Eq. (1)) | nearest | expected (by the target's expected size: any altitude)"/>
  <arg name="target_speed" default="0.3" doc="m/s"/>
  <arg name="target_accel" default="0.5"
       doc="m/s^2: how hard the target brakes into corners and curves, and its lateral acceleration (a fast ground robot: 2-3)"/>
  <arg name="target_lag" default="0.0"
       doc="s: the target driver's ~vehicle_lag (0.33: the target holds its speed; 0, the paper demo's: at 1 m/s it reaches 1.8 m/s catching up)"/>
  <arg name="tracker_x" default="-2.3744"/>
  <arg name="tracker_y" default="-0.6065"/>
  <arg name="tracker_z" default="2.68734" doc="m, the tracker's altitude"/>
  <arg name="tracker_yaw" default="1.5708"/>
  <arg name="target_x" default="-3.4" doc="m, the target's start (its path starts at the rectangle's corner)"/>
  <arg name="target_y" default="-1.0"/>
  <arg name="world" default="indoor"
       doc="a world of config/worlds: indoor | hall | occluders (a shelf and a canopy over the paths) | canopy (one canopy)"/>
  <arg name="world_file" default="$(find vision_tracking)/config/worlds/$(arg world).yaml"
       doc="a world file of your own (the format of config/worlds/*.yaml); overrides world"/>
  <arg name="localization" default="scan_matcher"
      
           doc="scan_matcher (this package's) | external_2d (another SLAM's 2D pose + pose_fusion) | tf (the pose from tf: here the testbed's ground
                truth)"/>
  <arg name="external_pose" default="stand_in"
       doc="external_2d: stand_in (the testbed's 2D pose, ground truth with noise) | none (a 2D SLAM of yours publishes tracker/slam_out_pose)"/>
  <arg name="wind_speed" default="0.0" doc="m/s: mean wind on the tracker (0 and no gusts: still air)"/>
  <arg name="wind_direction" default="0.0" doc="deg: where it blows to, counterclockwise from world +x"/>
  <arg name="wind_gust" default="0.0" doc="m/s: gusts' standard deviation per horizontal axis"/>
  <arg name="camera_delay" default="0.0" doc="s: capture to delivery of an image, fixed part (it keeps its capture stamp)"/>
  <arg name="camera_jitter" default="0.0" doc="s: capture to delivery, uniform random part in [0, this]"/>
  <arg name="camera_drop" default="0.0" doc="share of images lost, each on its own"/>
  <arg name="camera_burst_rate" default="0.0" doc="1/s: bursts of 5 lost images"/>
  <arg name="camera_freeze_rate" default="0.0" doc="1/s: freezes of 1 s (the last image again, new stamps)"/>
  <arg name="lidar_delay" default="0.0" doc="s: capture to delivery of a scan"/>
  <arg name="lidar_blackout_rate" default="0.0" doc="1/s: lidar blackouts of 0.5 s"/>
  <arg name="command_delay" default="0.0" doc="s: a cmd_vel's arrival to the vehicle acting on it (compute time, the flight controller's link)"/>
  <arg name="lockstep" default="false"
       doc="each camera and lidar reading answered before the clock goes on, links or none: the same seed gives the same run, loaded or idle"/>
  <arg name="lookalikes" default="0"
       doc="0-3 more vehicles of the target's look (ns lookalike1..3), each crossing the target's path again and again, lookalike_distance ahead of
            or behind it (seeded by seed); the evaluator reports whom the tracker followed"/>
  <arg name="lookalike_distance" default="0.5" doc="m: how near each of their passes comes to the target"/>
  <arg name="camera_noise" default="0.0" doc="grey levels"/>
  <arg name="camera_exposure" default="0.0" doc="s, motion blur"/>
  <arg name="camera_brightness" default="0.0" doc="std of the gain per image"/>
  <arg name="camera_k1" default="0.0" doc="lens distortion (undone by target_localizer)"/>
  <arg name="gui" default="false" doc="PyBullet window"/>
  <arg name="rviz" default="false" doc="open rviz with rviz/tracking.rviz"/>
  <arg name="ground_truth_paths" default="$(arg rviz)"
       doc="the ground-truth paths for rviz (two ground_truth_path nodes, 100 Hz odometry each)"/>
  <arg name="record" default="false" doc="record a bag of the run in output_dir"/>
  <arg name="target_tf" default="$(eval arg('rviz') or arg('record'))"
      
           doc="world -> target/base_link from ground truth on /tf, for rviz (on with rviz or record; off, the pipeline's four tf listeners do not
                take it at 20 Hz)"/>
  <arg name="wait_for_follower" default="true"
       doc="live: the clock also waits for the follower's ~reference (stamped with the estimate it was made on): a loaded machine tracks as an idle
            one, later"/>
  <arg name="output_dir" default="$(optenv VT_OUTPUT_DIR /tmp/vision_tracking)"/>
  <arg name="seed" default="0"/>
  <arg name="max_rtf" default="0" doc="cap on the real-time factor (0 = none)"/>
  <arg name="max_duration" default="400" doc="s of sim time after which the run is cut"/>
  <arg name="repeats" default="1" doc="laps of the target's path"/>
  <arg name="evaluator_required" default="true" doc="end the launch when the run is evaluated"/>
  <arg name="respawn" default="true"
       doc="restart every node of the pipeline if it dies (the simulator and the evaluator end the run)"/>
  <arg name="respawn_delay" default="0.2" doc="s (wall) before such a restart"/>
  <arg name="wait_for_nodes" default="[]"
       doc="YAML list of more nodes the clock waits for until they say they are ready
            (~ready): nodes this launch does not start, such as a rostest's test node"/>
  <arg name="overrides" default=""
       doc="a parameter file over config, relative to config/ (e.g. ablation/no_compensation.yaml: a capability off, for the realism sweep's
            ablation)"/>
  <arg name="config" default="$(eval find('vision_tracking') + ('/config/paper.yaml' if arg('mode') == 'paper' else '/config/live.yaml'))"/>
  <!-- the outputs the clock waits for: the pose of the localization that runs, and in
       live mode (wait_for_follower) the follower's reference -->
  <arg name="_pose_lag" value="$(eval {'scan_matcher': 'tracker/slam_out_pose, ',
                                       'external_2d': 'tracker/pose, '}.get(arg('localization'), ''))"/>
  <arg name="_follower_lag" value="$(eval ', tracker/trajectory_follower/reference'
                                     if arg('mode') == 'live' and arg('wait_for_follower') else '')"/>

  <include file="$(find vision_tracking)/launch/sim.launch">
    <arg name="gui" value="$(arg gui)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="max_rtf" value="$(arg max_rtf)"/>
    <arg name="required" value="false"/>
    <arg name="tracker_x" value="$(arg tracker_x)"/>
    <arg name="tracker_y" value="$(arg tracker_y)"/>
    <arg name="tracker_z" value="$(arg tracker_z)"/>
    <arg name="tracker_yaw" value="$(arg tracker_yaw)"/>
    <arg name="target_x" value="$(arg target_x)"/>
    <arg name="target_y" value="$(arg target_y)"/>
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="tracker_tf" value="$(eval 'ground_truth' if arg('localization') == 'tf' else 'none')"/>
    <!-- tf: the pose at a motion capture's rate (the ground-truth tf's 20 Hz is for rviz) -->
    <arg name="target_tf" value="$(arg target_tf)"/>
    <arg name="ground_truth_tf_rate" value="$(eval 100.0 if arg('localization') == 'tf' else 20.0)"/>
    <arg name="wind_speed" value="$(arg wind_speed)"/>
    <arg name="wind_direction" value="$(arg wind_direction)"/>
    <arg name="wind_gust" value="$(arg wind_gust)"/>
    <arg name="camera_delay" value="$(arg camera_delay)"/>
    <arg name="camera_jitter" value="$(arg camera_jitter)"/>
    <arg name="camera_drop" value="$(arg camera_drop)"/>
    <arg name="camera_burst_rate" value="$(arg camera_burst_rate)"/>
    <arg name="camera_freeze_rate" value="$(arg camera_freeze_rate)"/>
    <arg name="lidar_delay" value="$(arg lidar_delay)"/>
    <arg name="lidar_blackout_rate" value="$(arg lidar_blackout_rate)"/>
    <arg name="command_delay" value="$(arg command_delay)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <!-- the look-alikes start outside the tracker's first image (its footprint at 2.4 m
         reaches 2.9 m out) and set off when the target does; not solid: at 0.5 m their
         0.79 m collision boxes and the target's would crash -->
    <arg name="vehicles" value="$(eval str([{'ns': 'lookalike%d' % i, 'spawn': s, 'sensors': [], 'solid': False}
                                            for i, s in zip((1, 2, 3), ([-5.4, 0.6, 0.3, 0.0],
                                                                        [0.8, 1.0, 0.3, 0.0],
                                                                        [-2.4, 3.0, 0.3, 0.0]))
                                            ][:int(arg('lookalikes'))]))"/>
    <arg name="camera_noise" value="$(arg camera_noise)"/>
    <arg name="camera_exposure" value="$(arg camera_exposure)"/>
    <arg name="camera_brightness" value="$(arg camera_brightness)"/>
    <arg name="camera_k1" value="$(arg camera_k1)"/>
    <!-- every node of this launch up before the clock starts (the bridge's start-up
         handshake, doc/launch.md): none misses the target's start, the scan matcher has
         its IMU and barometer from the first scan, the tf listeners have the sensor frames;
         and as fast as it goes, never faster than the pipeline's stamped outputs keep up -->
    <arg name="wait_for_nodes" value="$(arg wait_for_nodes)"/>
    <arg name="lag_topics" value="[$(arg _pose_lag)tracker/target_detection$(arg _follower_lag)]"/>
    <!-- in lockstep the commands made on ticks of a pose too: the follower's (its pose from
         tf, seen by the clock on the localization's pose topic) and the target drivers' -->
    <arg name="tick_topics" value="$(eval str(['tracker/trajectory_follower/tick:' + {'scan_matcher': 'tracker/slam_out_pose',
                                                                                      'external_2d': 'tracker/pose'}.get(arg('localization'), '/tf'),
                                               'target/target_driver/tick'] +
                                              ['lookalike%d/target_driver/tick' % i for i in range(1, int(arg('lookalikes')) + 1)]))"/>
  </include>
  <include file="$(find vision_tracking)/launch/localization.launch">
    <arg name="localization" value="$(arg localization)"/>
    <arg name="external_pose" value="$(arg external_pose)"/>
    <arg name="seed" value="$(arg seed)"/>
    <!-- tf: the testbed's ground truth publishes world -> map itself -->
    <arg name="world_to_map" value="$(eval arg('localization') != 'tf')"/>
    <arg name="x" value="$(arg tracker_x)"/>
    <arg name="y" value="$(arg tracker_y)"/>
    <arg name="z" value="$(arg tracker_z)"/>
    <arg name="yaw" value="$(arg tracker_yaw)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
  </include>
  <include file="$(find vision_tracking)/launch/perception.launch">
    <arg name="transform" value="$(arg transform)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="overrides" value="$(arg overrides)"/>
    <arg name="initial_position" value="[$(arg tracker_x), $(arg tracker_y), $(arg tracker_z)]"/>
    <arg name="selection" value="$(arg selection)"/>
    <arg name="respawn" value="$(arg respawn)"/>
    <arg name="respawn_delay" value="$(arg respawn_delay)"/>
  </include>
  <include file="$(find vision_tracking)/launch/target.launch">
    <arg name="path" value="$(arg path)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="speed" value="$(arg target_speed)"/>
    <arg name="accel" value="$(arg target_accel)"/>
    <arg name="vehicle_lag" value="$(arg target_lag)"/>
    <arg name="repeats" value="$(arg repeats)"/>
  </include>
  <group ns="tracker">
    <!-- live mode: a restarted follower finds the target again; paper mode: it takes the
         desired path (latched) and its progress (the param server) up where they were -->
    <node pkg="vision_tracking" type="trajectory_follower" name="trajectory_follower"
          output="screen" respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
      <param name="mode" value="$(arg mode)"/>
      <rosparam param="progress">[]</rosparam>
      <param name="world_file" value="$(arg world_file)"/>
      <remap from="target_state" to="/target/target_driver/state"/>
    </node>
  </group>
  <node if="$(arg ground_truth_paths)" pkg="vision_tracking" type="ground_truth_path"
        name="ground_truth_path" ns="target" respawn="$(arg respawn)"/>
  <node if="$(arg ground_truth_paths)" pkg="vision_tracking" type="ground_truth_path"
        name="ground_truth_path" ns="tracker" respawn="$(arg respawn)"/>
  <node pkg="vision_tracking" type="evaluator" name="evaluator" output="screen"
        required="$(arg evaluator_required)">
    <param name="mode" value="$(arg mode)"/>
    <param name="path" value="$(arg path)"/>
    <param name="transform" value="$(arg transform)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="max_duration" value="$(arg max_duration)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <rosparam param="lookalike_ns" subst_value="true">$(eval str(['lookalike%d' % i for i in range(1, int(arg('lookalikes')) + 1)]))</rosparam>
  </node>
  <!-- look-alikes (#36): each crosses the target's path, lookalike_distance ahead or behind -->
  <include file="$(find vision_tracking)/launch/lookalike.launch" if="$(eval int(arg('lookalikes')) >= 1)">
    <arg name="ns" value="lookalike1"/>
    <arg name="distance" value="$(arg lookalike_distance)"/>
    <arg name="seed" value="$(eval 3 * int(arg('seed')) + 1)"/>
  </include>
  <include file="$(find vision_tracking)/launch/lookalike.launch" if="$(eval int(arg('lookalikes')) >= 2)">
    <arg name="ns" value="lookalike2"/>
    <arg name="distance" value="$(arg lookalike_distance)"/>
    <arg name="seed" value="$(eval 3 * int(arg('seed')) + 2)"/>
  </include>
  <include file="$(find vision_tracking)/launch/lookalike.launch" if="$(eval int(arg('lookalikes')) >= 3)">
    <arg name="ns" value="lookalike3"/>
    <arg name="distance" value="$(arg lookalike_distance)"/>
    <arg name="seed" value="$(eval 3 * int(arg('seed')) + 3)"/>
  </include>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="--lz4 --tcpnodelay -O $(arg output_dir)/run.bag
              /tf /tf_static
              /tracker/downward_cam/camera/image /tracker/downward_cam/camera/camera_info
              /tracker/scan /tracker/cmd_vel /target/cmd_vel
              /tracker/slam_out_pose /tracker/poseupdate /tracker/localization_ok
              /tracker/pose /tracker/pose_with_covariance
              /tracker/ground_truth/state /target/ground_truth/state
              /tracker/target_detection /tracker/target_position /tracker/desired_path
              /tracker/trajectory_follower/waypoints /tracker/trajectory_follower/state
              /tracker/trajectory_follower/reached
              /tracker/pressure_height /tracker/sonar_height /tracker/raw_imu
              /target/target_driver/state"/>
  <!-- in the tracker's namespace: the config's topics are relative -->
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" ns="tracker"
        args="-d $(find vision_tracking)/rviz/tracking.rviz"/>
</launch>
