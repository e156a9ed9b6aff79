<launch>
  <!-- The tracker's pose (tf map_frame -> <ns>/base_link), from one of three sources:
         scan_matcher: this package's lidar scan matcher + barometer, sonar and IMU;
         external_2d:  another SLAM's 2D pose (hector_mapping's slam_out_pose: x, y, yaw)
                       made full by pose_fusion (altitude from barometer + sonar, roll and
                       pitch from the IMU); in the testbed slam_stand_in publishes it
                       (external_pose:=stand_in), on a robot the user's SLAM does (none);
         tf:           something else publishes map -> <ns>/base_link (mocap, VIO, the
                       testbed's ground truth): nothing of this package runs here.
       map = world when the estimate is perfect: the initial pose is the tracker's spawn
       pose and world -> map is published here as an identity. Every frame is the
       tracker's own: launch files with several trackers give each its map_frame. -->
  <arg name="ns" default="tracker"/>
  <arg name="localization" default="scan_matcher" doc="scan_matcher | external_2d | tf"/>
  <arg name="external_pose" default="stand_in"
       doc="external_2d: stand_in (the testbed's 2D pose from ground truth) | none (your SLAM publishes it)"/>
  <arg name="slam_pose_topic" default="slam_out_pose"
       doc="external_2d: the 2D pose topic (geometry_msgs/PoseStamped, relative to ns)"/>
  <arg name="seed" default="0" doc="the stand-in's noise seed"/>
  <arg name="x" default="-2.3744"/>
  <arg name="y" default="-0.6065"/>
  <arg name="z" default="2.68734"/>
  <arg name="yaw" default="1.5708"/>
  <arg name="config" default="$(find vision_tracking)/config/localization.yaml"/>
  <arg name="map_frame" default="map" doc="the pose's parent frame (per tracker: ns/map)"/>
  <arg name="odom_frame" default=""
       doc="scan_matcher: REP-105 odom frame: publish map -> odom (an odometry publishes odom -> base_link); '': map -> base_link"/>
  <arg name="world_to_map" default="true" doc="publish world -> map_frame (identity)"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="respawn" default="false"
       doc="restart scan_matcher / pose_fusion if they die (the scan matcher then starts at its last pose, in its map)"/>
  <arg name="respawn_delay" default="0.2" doc="s (wall) before such a restart"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg ns)">
    <!-- Debian's tf2-tools ships tf2_ros's static_transform_publisher (x y z yaw pitch roll) -->
    <node if="$(arg world_to_map)" pkg="tf2_ros" type="static_transform_publisher"
          name="world_to_map" args="0 0 0 0 0 0 world $(arg map_frame)" respawn="$(arg respawn)"
          respawn_delay="$(arg respawn_delay)"/>
    <node if="$(eval arg('localization') == 'scan_matcher')" pkg="vision_tracking"
          type="scan_matcher" name="scan_matcher" output="screen" respawn="$(arg respawn)"
          respawn_delay="$(arg respawn_delay)">
      <rosparam command="load" file="$(arg config)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
      <param name="odom_frame" value="$(arg odom_frame)"/>
      <!-- set once per launch: a respawned instance finds the pose and map its
           predecessor kept there instead -->
      <rosparam param="initial_pose" subst_value="true">[$(arg x), $(arg y), $(arg z), $(arg yaw)]</rosparam>
      <rosparam param="saved_map">[]</rosparam>
    </node>
    <node if="$(eval arg('localization') == 'external_2d')" pkg="vision_tracking" type="pose_fusion"
          name="pose_fusion" output="screen" respawn="$(arg respawn)"
          respawn_delay="$(arg respawn_delay)">
      <param name="map_frame" value="$(arg map_frame)"/>
      <param name="initial_z" value="$(arg z)"/>
      <remap from="slam_out_pose" to="$(arg slam_pose_topic)"/>
    </node>
    <node if="$(eval arg('localization') == 'external_2d' and arg('external_pose') == 'stand_in')"
          pkg="vision_tracking" type="slam_stand_in" name="slam_stand_in" output="screen"
          respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
      <param name="map_frame" value="$(arg map_frame)"/>
      <param name="seed" value="$(arg seed)"/>
      <remap from="slam_out_pose" to="$(arg slam_pose_topic)"/>
    </node>
  </group>
</launch>
