<launch>
  <!-- The tracker's pose from its lidar, barometer, sonar and IMU; map = world when the
       estimate is perfect: the initial pose is the tracker's spawn pose and world -> map
       is published here as an identity. -->
  <arg name="ns" default="tracker"/>
  <arg name="x" default="-2.3744"/>
  <arg name="y" default="-0.6065"/>
  <arg name="z" default="2.68734"/>
  <arg name="yaw" default="1.5708"/>
  <arg name="config" default="$(find vision_tracking)/config/localization.yaml"/>
  <arg name="world_to_map" default="true" doc="publish world -> map (identity)"/>
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <!-- Debian's tf2-tools ships tf2_ros's static_transform_publisher (x y z yaw pitch roll) -->
  <node if="$(arg world_to_map)" pkg="tf2_ros" type="static_transform_publisher"
        name="world_to_map" args="0 0 0 0 0 0 world map"/>
  <node pkg="vision_tracking" type="scan_matcher" name="scan_matcher" ns="$(arg ns)"
        output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam param="initial_pose" subst_value="true">[$(arg x), $(arg y), $(arg z), $(arg yaw)]</rosparam>
  </node>
</launch>
