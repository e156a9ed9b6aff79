<launch>
  <!-- A vehicle of the target's look that crosses the target's path again and again
       (target_driver ~path crossing, vision_tracking.control.lookalike); its vehicle is
       the simulator's (~vehicles: ns, the target's look). -->
  <arg name="ns" default="lookalike1" doc="its namespace (a ~vehicles entry of sim_bridge)"/>
  <arg name="target" default="/target/ground_truth/state" doc="the vehicle it crosses"/>
  <arg name="distance" default="0.5" doc="m: how far ahead of or behind the target each pass crosses its path"/>
  <arg name="seed" default="0" doc="its phase and each pass's side"/>
  <arg name="vehicle_lag" default="0.33" doc="s: its vehicle's velocity time constant, fed forward (the simulator's quadrotor: 1/3 s)"/>
  <node pkg="vision_tracking" type="target_driver" name="target_driver" ns="$(arg ns)"
        output="screen">
    <param name="path" value="crossing"/>
    <param name="crossing/distance" value="$(arg distance)"/>
    <param name="crossing/span" value="$(eval max(1.2, float(arg('distance'))))"/>
    <param name="crossing/seed" value="$(arg seed)"/>
    <param name="vehicle_lag" value="$(arg vehicle_lag)"/>
    <remap from="target_odom" to="$(arg target)"/>
  </node>
</launch>
