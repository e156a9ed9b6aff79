<launch>
  <!-- One live tracker in its namespace: localization (its own map frame), perception,
       the follower (at an offset from the target, for formations) and its evaluator.
       Include it once per tracker (two_trackers.launch); the simulator and the target
       are the including file's. -->
  <arg name="ns" doc="the tracker's namespace (its vehicle in the simulator)"/>
  <arg name="x" doc="m, its spawn (the scan matcher's initial pose)"/>
  <arg name="y"/>
  <arg name="z"/>
  <arg name="yaw" default="1.5708"/>
  <arg name="offset_x" default="0.0" doc="m, where it holds relative to the target (map x)"/>
  <arg name="offset_y" default="0.0"/>
  <arg name="map_frame" default="$(arg ns)/map" doc="its scan matcher's map (world -> it: identity)"/>
  <arg name="target_ns" default="target"/>
  <arg name="path" default="rectangle" doc="the target's path (a label in its metrics)"/>
  <arg name="output_dir" doc="its evaluator's results"/>
  <arg name="max_duration" default="400"/>
  <arg name="evaluator_required" default="false" doc="end the launch when it has evaluated"/>
  <arg name="end_with" default="[]" doc="YAML list: other evaluators' metrics topics its evaluator waits for before ending"/>
  <arg name="config" default="$(find vision_tracking)/config/live.yaml"/>
  <arg name="localization" default="scan_matcher" doc="scan_matcher | external_2d | tf (see localization.launch)"/>
  <arg name="external_pose" default="stand_in" doc="external_2d: stand_in | none"/>

  <include file="$(find vision_tracking)/launch/localization.launch">
    <arg name="respawn" value="true"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="localization" value="$(arg localization)"/>
    <arg name="external_pose" value="$(arg external_pose)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="z" value="$(arg z)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="map_frame" value="$(arg map_frame)"/>
  </include>
  <include file="$(find vision_tracking)/launch/perception.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="transform" value="pinhole"/>
    <arg name="selection" value="expected"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="map_frame" value="$(arg map_frame)"/>
    <arg name="initial_position" value="[$(arg x), $(arg y), $(arg z)]"/>
  </include>
  <group ns="$(arg ns)">
    <node pkg="vision_tracking" type="trajectory_follower" name="trajectory_follower"
          output="screen" respawn="true" respawn_delay="0.2">
      <param name="mode" value="live"/>
      <param name="map_frame" value="$(arg map_frame)"/>
      <rosparam param="live/offset" subst_value="true">[$(arg offset_x), $(arg offset_y)]</rosparam>
      <remap from="target_state" to="/$(arg target_ns)/target_driver/state"/>
    </node>
    <node pkg="vision_tracking" type="ground_truth_path" name="ground_truth_path"/>
  </group>
  <node pkg="vision_tracking" type="evaluator" name="evaluator_$(arg ns)" output="screen"
        required="$(arg evaluator_required)">
    <param name="mode" value="live"/>
    <param name="path" value="$(arg path)"/>
    <param name="transform" value="pinhole"/>
    <param name="tracker_ns" value="$(arg ns)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="target_ns" value="$(arg target_ns)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="max_duration" value="$(arg max_duration)"/>
    <rosparam param="follow_offset" subst_value="true">[$(arg offset_x), $(arg offset_y)]</rosparam>
    <rosparam param="end_with" subst_value="true">$(arg end_with)</rosparam>
  </node>
</launch>
