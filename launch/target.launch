<launch>
  <!-- Moves the target along a path (config/target.yaml). -->
  <arg name="ns" default="target"/>
  <arg name="path" default="rectangle" doc="rectangle | circle | figure8 | star | random | waypoints | teleop"/>
  <arg name="seed" default="0" doc="path:=random: the seed of its shape"/>
  <arg name="speed" default="0.3" doc="m/s"/>
  <arg name="repeats" default="1"/>
  <arg name="accel" default="0.5" doc="m/s^2: how hard it brakes into corners and curves (its lateral acceleration too)"/>
  <arg name="vehicle_lag" default="0.0"
       doc="s: the target's velocity-loop lag, fed forward (0.33: the testbed's quadrotor holds its speed; 0: it lags and catches up)"/>
  <arg name="start_delay" default="2.0" doc="s of sim time before moving"/>
  <arg name="config" default="$(find vision_tracking)/config/target.yaml"/>
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="vision_tracking" type="target_driver" name="target_driver" ns="$(arg ns)"
        output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="path" value="$(arg path)"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="repeats" value="$(arg repeats)"/>
    <param name="accel" value="$(arg accel)"/>
    <param name="vehicle_lag" value="$(arg vehicle_lag)"/>
    <param name="start_delay" value="$(arg start_delay)"/>
    <param name="random/seed" value="$(arg seed)"/>
  </node>
</launch>
