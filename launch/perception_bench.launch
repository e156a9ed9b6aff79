<launch>
  <!-- The perception pipeline with the simulator in real time (make bench's latency
       figure): target flying the rectangle, ground-truth tf, pinhole transform. -->
  <include file="$(find vision_tracking)/launch/sim.launch">
    <arg name="tracker_tf" value="ground_truth"/>
    <arg name="max_rtf" value="1.0"/>
  </include>
  <include file="$(find vision_tracking)/launch/perception.launch">
    <arg name="transform" value="pinhole"/>
  </include>
  <include file="$(find vision_tracking)/launch/target.launch"/>
</launch>
