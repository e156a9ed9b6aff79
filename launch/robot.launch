<launch>
  <!-- On your own robot (a hector_quadrotor-like stack, or its bags): perception, the
       follower and (localization:=scan_matcher | external_2d) the localization, without
       the simulator. What each node needs (topics, frames, rates) and what to calibrate:
       README, "On your own robot". Topics are relative to ns (hector publishes them in
       the root namespace: ns:=/, the default); remap the sensors with the args below. -->
  <arg name="ns" default="/" doc="the robot's namespace (/: the root, as hector_quadrotor's)"/>
  <arg name="mode" default="live" doc="live (follow the target) | paper (capture, then point to point)"/>
  <arg name="localization" default="scan_matcher"
       doc="scan_matcher | external_2d (your SLAM's 2D pose on slam_pose_topic) | tf (your map -> base_link)"/>
  <arg name="slam_pose_topic" default="slam_out_pose" doc="external_2d: your SLAM's 2D pose (PoseStamped)"/>
  <arg name="config" default="$(find vision_tracking)/config/live.yaml"
       doc="the detector's, localizer's and follower's params (calibrate the target's size!)"/>
  <arg name="transform" default="pinhole" doc="pinhole (camera_info + tf) | scale (the paper's Eq. (1))"/>
  <arg name="map_frame" default="map"/>
  <arg name="x" default="0.0" doc="m, the robot's start in map (the scan matcher's initial pose, Eq. (1)'s origin)"/>
  <arg name="y" default="0.0"/>
  <arg name="z" default="2.0" doc="m, its altitude at the start (the barometer is anchored there)"/>
  <arg name="yaw" default="0.0"/>
  <arg name="world_file" default="" doc="a world file for the geofence ('': give ~geofence in config, or the indoor default holds)"/>
  <arg name="camera" default="downward_cam/camera" doc="the downward camera's namespace (image, camera_info)"/>
  <arg name="scan" default="scan"/>
  <arg name="imu" default="raw_imu"/>
  <arg name="baro" default="pressure_height" doc="geometry_msgs/PointStamped (hector's); a sensor_msgs/FluidPressure needs converting"/>
  <arg name="sonar" default="sonar_height"/>
  <arg name="target_state" default="target_state" doc="paper mode: the capture window (std_msgs/String running | done)"/>
  <arg name="use_sim_time" default="false" doc="true when the clock is a bag's (rosbag play --clock)"/>
  <arg name="respawn" default="true" doc="restart a node of the pipeline that dies (it takes up its kept state)"/>
  <arg name="respawn_delay" default="0.2" doc="s (wall) before such a restart"/>

  <arg name="_ns" value="$(eval '/' + arg('ns').strip('/'))" doc="absolute: the includes' groups nest in this one"/>
  <group ns="$(arg ns)">
    <remap from="scan" to="$(arg scan)"/>
    <remap from="raw_imu" to="$(arg imu)"/>
    <remap from="pressure_height" to="$(arg baro)"/>
    <remap from="sonar_height" to="$(arg sonar)"/>
    <remap from="downward_cam/camera/image" to="$(arg camera)/image"/>
    <remap from="downward_cam/camera/image/compressed" to="$(arg camera)/image/compressed"/>
    <remap from="downward_cam/camera/camera_info" to="$(arg camera)/camera_info"/>
    <include if="$(eval arg('localization') != 'tf')" file="$(find vision_tracking)/launch/localization.launch">
      <arg name="ns" value="$(arg _ns)"/>
      <arg name="localization" value="$(arg localization)"/>
      <arg name="external_pose" value="none"/>
      <arg name="slam_pose_topic" value="$(arg slam_pose_topic)"/>
      <arg name="x" value="$(arg x)"/>
      <arg name="y" value="$(arg y)"/>
      <arg name="z" value="$(arg z)"/>
      <arg name="yaw" value="$(arg yaw)"/>
      <arg name="map_frame" value="$(arg map_frame)"/>
      <arg name="world_to_map" value="false"/>
      <arg name="use_sim_time" value="$(arg use_sim_time)"/>
      <arg name="respawn" value="$(arg respawn)"/>
      <arg name="respawn_delay" value="$(arg respawn_delay)"/>
    </include>
    <include file="$(find vision_tracking)/launch/perception.launch">
      <arg name="ns" value="$(arg _ns)"/>
      <arg name="transform" value="$(arg transform)"/>
      <arg name="config" value="$(arg config)"/>
      <arg name="map_frame" value="$(arg map_frame)"/>
      <arg name="initial_position" value="[$(arg x), $(arg y), $(arg z)]"/>
      <arg name="use_sim_time" value="$(arg use_sim_time)"/>
      <arg name="respawn" value="$(arg respawn)"/>
      <arg name="respawn_delay" value="$(arg respawn_delay)"/>
    </include>
    <node pkg="vision_tracking" type="trajectory_follower" name="trajectory_follower"
          output="screen" respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
      <param name="mode" value="$(arg mode)"/>
      <rosparam param="progress">[]</rosparam>
      <param name="map_frame" value="$(arg map_frame)"/>
      <param name="world_file" value="$(arg world_file)"/>
      <remap from="target_state" to="$(arg target_state)"/>
    </node>
  </group>
</launch>
