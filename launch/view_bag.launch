<launch>
  <!-- Replay a recorded run (record:=true) into rviz: rosbag play with clock, the
       ground-truth paths and the detector's debug image rebuilt from the bag. -->
  <arg name="bag" doc="the bag file"/>
  <arg name="rate" default="1.0" doc="playback rate"/>
  <arg name="loop" default="false"/>
  <arg name="rviz_config" default="$(find vision_tracking)/rviz/tracking.rviz"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="rosbag" type="play" name="play" required="true"
        args="$(eval '--clock -r %s %s %s' % (arg('rate'), '-l' if arg('loop') else '', arg('bag')))">
    <!-- the debug image is rebuilt by the detector below -->
  </node>
  <node pkg="vision_tracking" type="ground_truth_path" name="ground_truth_path" ns="target"/>
  <node pkg="vision_tracking" type="ground_truth_path" name="ground_truth_path" ns="tracker"/>
  <group ns="tracker">
    <rosparam command="load" file="$(find vision_tracking)/config/paper.yaml"/>
    <node pkg="vision_tracking" type="target_detector" name="target_detector">
      <remap from="target_detection" to="target_detection_replay"/>
    </node>
  </group>
  <!-- in the tracker's namespace: the config's topics are relative -->
  <node pkg="rviz" type="rviz" name="rviz" ns="tracker" args="-d $(arg rviz_config)"/>
</launch>
