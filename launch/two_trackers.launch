<launch>
  <!-- Two trackers follow one target in one simulation, each with its own namespace,
       map frame (tracker1/map, tracker2/map), localization, perception, follower and
       evaluator (output_dir/tracker1, output_dir/tracker2). They fly a formation: 0.7 m
       either side of the target along x, at 1.7 and 2.2 m (neither sees the other's
       body in its camera nor its lidar plane). Ends when both are evaluated. -->
  <arg name="path" default="rectangle" doc="rectangle | circle | figure8 | waypoints"/>
  <arg name="target_speed" default="0.3" doc="m/s"/>
  <arg name="repeats" default="1" doc="laps of the target's path"/>
  <arg name="target_x" default="-3.4"/>
  <arg name="target_y" default="-1.0"/>
  <arg name="offset" default="0.7" doc="m: tracker1 holds at -offset, tracker2 at +offset (x) from the target"/>
  <arg name="z1" default="1.7" doc="m, tracker1's altitude"/>
  <arg name="z2" default="2.2" doc="m, tracker2's altitude"/>
  <arg name="world" default="indoor" doc="a world of config/worlds"/>
  <arg name="seed" default="0"/>
  <arg name="max_rtf" default="0" doc="cap on the real-time factor (0 = none)"/>
  <arg name="max_duration" default="400" doc="s of sim time after which the run is cut"/>
  <arg name="output_dir" default="$(optenv VT_OUTPUT_DIR /tmp/vision_tracking)/two_trackers"/>
  <arg name="evaluator_required" default="true" doc="end the launch when both are evaluated"/>
  <arg name="wait_for_nodes" default="[]"
       doc="YAML list of more nodes the clock waits for until they say they are ready (a rostest's test node)"/>
  <arg name="gui" default="false"/>
  <arg name="rviz" default="false" doc="one rviz showing both trackers (rviz_namespaces)"/>
  <arg name="_x1" value="$(eval float(arg('target_x')) - float(arg('offset')))"/>
  <arg name="_x2" value="$(eval float(arg('target_x')) + float(arg('offset')))"/>
  <arg name="_t" value="[camera, lidar, baro, sonar, imu]"/>

  <include file="$(find vision_tracking)/launch/sim.launch">
    <arg name="gui" value="$(arg gui)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="max_rtf" value="$(arg max_rtf)"/>
    <arg name="required" value="false"/>
    <arg name="world_file" value="$(find vision_tracking)/config/worlds/$(arg world).yaml"/>
    <arg name="tracker_ns" value="tracker1"/>
    <arg name="tracker_x" value="$(arg _x1)"/>
    <arg name="tracker_y" value="$(arg target_y)"/>
    <arg name="tracker_z" value="$(arg z1)"/>
    <arg name="target_x" value="$(arg target_x)"/>
    <arg name="target_y" value="$(arg target_y)"/>
    <arg name="vehicles" value="[{ns: tracker2, spawn: [$(arg _x2), $(arg target_y), $(arg z2), 1.5708], sensors: $(arg _t)}]"/>
    <!-- as fast as it goes, never faster than either tracker's pipeline follows (see
         demo.launch) -->
    <arg name="lag_topics" value="[tracker1/slam_out_pose, tracker1/target_detection,
                                   tracker1/trajectory_follower/reference,
                                   tracker2/slam_out_pose, tracker2/target_detection,
                                   tracker2/trajectory_follower/reference]"/>
    <!-- every node of both trackers up before the clock starts: the start-up handshake
         (see demo.launch) -->
    <arg name="wait_for_nodes" value="$(arg wait_for_nodes)"/>
  </include>
  <include file="$(find vision_tracking)/launch/target.launch">
    <arg name="path" value="$(arg path)"/>
    <arg name="speed" value="$(arg target_speed)"/>
    <arg name="repeats" value="$(arg repeats)"/>
  </include>
  <node pkg="vision_tracking" type="ground_truth_path" name="ground_truth_path" ns="target"/>
  <!-- rviz/tracking.rviz's displays once per tracker, each estimated trajectory its colour -->
  <node if="$(arg rviz)" pkg="vision_tracking" type="rviz_namespaces" name="rviz"
        args="tracker1 tracker2"/>
  <include file="$(find vision_tracking)/launch/tracker.launch">
    <arg name="ns" value="tracker1"/>
    <arg name="x" value="$(arg _x1)"/>
    <arg name="y" value="$(arg target_y)"/>
    <arg name="z" value="$(arg z1)"/>
    <arg name="offset_x" value="-$(arg offset)"/>
    <arg name="path" value="$(arg path)"/>
    <arg name="output_dir" value="$(arg output_dir)/tracker1"/>
    <arg name="max_duration" value="$(arg max_duration)"/>
  </include>
  <include file="$(find vision_tracking)/launch/tracker.launch">
    <arg name="ns" value="tracker2"/>
    <arg name="x" value="$(arg _x2)"/>
    <arg name="y" value="$(arg target_y)"/>
    <arg name="z" value="$(arg z2)"/>
    <arg name="offset_x" value="$(arg offset)"/>
    <arg name="path" value="$(arg path)"/>
    <arg name="output_dir" value="$(arg output_dir)/tracker2"/>
    <arg name="max_duration" value="$(arg max_duration)"/>
    <!-- the one that ends the launch: once tracker1's evaluator is done too -->
    <arg name="evaluator_required" value="$(arg evaluator_required)"/>
    <arg name="end_with" value="[/evaluator_tracker1/metrics]"/>
  </include>
</launch>
