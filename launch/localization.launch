<launch>
  <!-- The tracker's pose from its lidar, barometer, sonar and IMU; map = world when the
       estimate is perfect: the initial pose is the tracker's spawn pose and world -> map
       is published here as an identity. Every frame is the tracker's own: launch files
       with several trackers give each its map_frame (e.g. tracker1/map). -->
  <arg name="ns" default="tracker"/>
  <arg name="x" default="-2.3744"/>
  <arg name="y" default="-0.6065"/>
  <arg name="z" default="2.68734"/>
  <arg name="yaw" default="1.5708"/>
  <arg name="config" default="$(find vision_tracking)/config/localization.yaml"/>
  <arg name="map_frame" default="map" doc="the scan matcher's map frame (per tracker: ns/map)"/>
  <arg name="odom_frame" default="" doc="REP-105 odom frame: publish map -> odom (an odometry publishes odom -> base_link); '': map -> base_link"/>
  <arg name="world_to_map" default="true" doc="publish world -> map_frame (identity)"/>
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg ns)">
    <!-- Debian's tf2-tools ships tf2_ros's static_transform_publisher (x y z yaw pitch roll) -->
    <node if="$(arg world_to_map)" pkg="tf2_ros" type="static_transform_publisher"
          name="world_to_map" args="0 0 0 0 0 0 world $(arg map_frame)"/>
    <node pkg="vision_tracking" type="scan_matcher" name="scan_matcher" output="screen">
      <rosparam command="load" file="$(arg config)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
      <param name="odom_frame" value="$(arg odom_frame)"/>
      <rosparam param="initial_pose" subst_value="true">[$(arg x), $(arg y), $(arg z), $(arg yaw)]</rosparam>
    </node>
  </group>
</launch>
