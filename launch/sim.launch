<launch>
  <!-- The PyBullet testbed: two hector-like quadrotors in the indoor map, publishing
       hector_quadrotor's topics in simulated time (/clock). -->
  <arg name="gui" default="false" doc="open the PyBullet window"/>
  <arg name="seed" default="0" doc="seed of every simulated noise source"/>
  <arg name="max_rtf" default="0" doc="cap on the real-time factor, 0 = as fast as possible"/>
  <arg name="duration" default="0" doc="sim seconds after which the simulator exits (0 = never)"/>
  <arg name="renderer" default="raster" doc="raster | tiny | egl"/>
  <arg name="tracker_tf" default="none" doc="none | ground_truth: publish world -> tracker/base_link from ground truth, and world -> map (identity)"/>
  <arg name="world_file" default="$(find vision_tracking)/config/worlds/indoor.yaml"/>
  <arg name="config" default="$(find vision_tracking)/config/sim.yaml"/>
  <arg name="tracker_ns" default="tracker"/>
  <arg name="target_ns" default="target"/>
  <arg name="tracker_x" default="-2.3744"/>
  <arg name="tracker_y" default="-0.6065"/>
  <arg name="tracker_z" default="2.68734"/>
  <arg name="tracker_yaw" default="1.5708" doc="rad; pi/2 aligns image right with world +x"/>
  <arg name="target_x" default="-3.4"/>
  <arg name="target_y" default="-1.0"/>
  <arg name="target_z" default="0.3"/>
  <arg name="target_yaw" default="0.0"/>
  <arg name="target_sensors" default="[]" doc="YAML list, e.g. [imu]"/>
  <arg name="tracker_sensors" default="[camera, lidar, baro, sonar, imu]"/>
  <arg name="vehicles" default="[]" doc="YAML list of more vehicles, each {ns: NAME, spawn: [x, y, z, yaw], sensors: [...], ground_truth_tf: false}"/>
  <arg name="camera_rate" default="20.0"/>
  <arg name="camera_encoding" default="mono8" doc="mono8 (hector's L8) | rgb8"/>
  <arg name="lidar_rate" default="40.0"/>
  <arg name="imu_rate" default="100.0"/>
  <arg name="baro_rate" default="10.0"/>
  <arg name="sonar_rate" default="10.0"/>
  <arg name="ground_truth_rate" default="100.0"/>
  <arg name="target_tf" default="true"
       doc="publish world -> target/base_link from ground truth on /tf (rviz shows the target by it; every tf listener pays for it)"/>
  <arg name="ground_truth_tf_rate" default="20.0"
       doc="Hz of the ground-truth tf (world -> ns/base_link; as a pose source with tracker_tf:=ground_truth, mocap's rate)"/>
  <arg name="camera_noise" default="0.0" doc="sensor noise, grey levels (normal)"/>
  <arg name="camera_exposure" default="0.0" doc="s: motion blur of a moving camera (0: none)"/>
  <arg name="camera_brightness" default="0.0" doc="std of the brightness gain per image"/>
  <arg name="camera_k1" default="0.0" doc="radial lens distortion k1 (plumb_bob, in camera_info's D)"/>
  <arg name="wind_speed" default="0.0" doc="m/s: mean wind on the tracker (0 and no gusts: still air)"/>
  <arg name="wind_direction" default="0.0" doc="deg: where the mean wind blows to, counterclockwise from world +x"/>
  <arg name="wind_gust" default="0.0" doc="m/s: gusts' standard deviation per horizontal axis (Ornstein-Uhlenbeck)"/>
  <arg name="wind_gust_tau" default="2.0" doc="s: the gusts' correlation time"/>
  <arg name="camera_delay" default="0.0" doc="s: capture to delivery of an image, fixed part (stamped at capture)"/>
  <arg name="camera_jitter" default="0.0" doc="s: capture to delivery, uniform random part in [0, this]"/>
  <arg name="camera_drop" default="0.0" doc="share of images lost, each on its own"/>
  <arg name="camera_burst_rate" default="0.0" doc="1/s: bursts of lost images"/>
  <arg name="camera_burst_frames" default="5" doc="images a burst loses"/>
  <arg name="camera_freeze_rate" default="0.0" doc="1/s: freezes (the last image again, new stamps)"/>
  <arg name="camera_freeze_duration" default="1.0" doc="s: how long a freeze lasts"/>
  <arg name="lidar_delay" default="0.0" doc="s: capture to delivery of a scan, fixed part"/>
  <arg name="lidar_jitter" default="0.0" doc="s: capture to delivery of a scan, uniform in [0, this]"/>
  <arg name="lidar_blackout_rate" default="0.0" doc="1/s: lidar blackouts"/>
  <arg name="lidar_blackout_duration" default="0.5" doc="s: how long a blackout lasts"/>
  <arg name="command_delay" default="0.0" doc="s: a cmd_vel's arrival to the vehicle acting on it (compute time, the flight controller's link)"/>
  <arg name="lockstep" default="false"
       doc="each camera and lidar reading answered before the clock goes on, links or none: the same seed gives the same run, loaded or idle"/>
  <arg name="required" default="true" doc="end the launch when the simulator exits"/>
  <arg name="lag_topics" default="[]"
       doc="YAML list of the pipeline's stamped outputs the clock waits for (~lag_topics)"/>
  <arg name="tick_topics" default="[]"
       doc="YAML list of the periodic nodes' ~tick topics the clock steps to and waits for with the links on (~tick_topics)"/>
  <arg name="wait_for" default="[]"
       doc="YAML list of topics ('topic' or 'topic:n') whose nodes must be up before the clock starts"/>
  <arg name="wait_for_nodes" default="[]"
       doc="YAML list of nodes this launch does not start that the clock waits for until they say they are ready"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="vision_tracking" type="sim_bridge" name="sim_bridge" output="screen"
        required="$(arg required)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="gui" value="$(arg gui)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="max_rtf" value="$(arg max_rtf)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="renderer" value="$(arg renderer)"/>
    <param name="tracker/ground_truth_tf" value="$(eval arg('tracker_tf') == 'ground_truth')"/>
    <param name="target/ground_truth_tf" value="$(arg target_tf)"/>
    <param name="world_file" value="$(arg world_file)"/>
    <param name="tracker/ns" value="$(arg tracker_ns)"/>
    <param name="target/ns" value="$(arg target_ns)"/>
    <rosparam param="tracker/spawn" subst_value="true">[$(arg tracker_x), $(arg tracker_y), $(arg tracker_z), $(arg tracker_yaw)]</rosparam>
    <rosparam param="target/spawn" subst_value="true">[$(arg target_x), $(arg target_y), $(arg target_z), $(arg target_yaw)]</rosparam>
    <rosparam param="tracker/sensors" subst_value="true">$(arg tracker_sensors)</rosparam>
    <rosparam param="target/sensors" subst_value="true">$(arg target_sensors)</rosparam>
    <rosparam param="vehicles" subst_value="true">$(arg vehicles)</rosparam>
    <param name="camera/rate" value="$(arg camera_rate)"/>
    <param name="camera/encoding" value="$(arg camera_encoding)"/>
    <param name="camera/noise_std" value="$(arg camera_noise)"/>
    <param name="camera/exposure" value="$(arg camera_exposure)"/>
    <param name="camera/brightness_std" value="$(arg camera_brightness)"/>
    <rosparam param="camera/distortion" subst_value="true">[$(arg camera_k1), 0.0, 0.0, 0.0, 0.0]</rosparam>
    <param name="wind/speed" value="$(arg wind_speed)"/>
    <param name="wind/direction_deg" value="$(arg wind_direction)"/>
    <param name="wind/gust_std" value="$(arg wind_gust)"/>
    <param name="wind/gust_tau" value="$(arg wind_gust_tau)"/>
    <param name="camera/delay" value="$(arg camera_delay)"/>
    <param name="camera/delay_jitter" value="$(arg camera_jitter)"/>
    <param name="camera/drop_rate" value="$(arg camera_drop)"/>
    <param name="camera/burst_rate" value="$(arg camera_burst_rate)"/>
    <param name="camera/burst_frames" value="$(arg camera_burst_frames)"/>
    <param name="camera/freeze_rate" value="$(arg camera_freeze_rate)"/>
    <param name="camera/freeze_duration" value="$(arg camera_freeze_duration)"/>
    <param name="lidar/delay" value="$(arg lidar_delay)"/>
    <param name="lidar/delay_jitter" value="$(arg lidar_jitter)"/>
    <param name="lidar/blackout_rate" value="$(arg lidar_blackout_rate)"/>
    <param name="lidar/blackout_duration" value="$(arg lidar_blackout_duration)"/>
    <param name="command/delay" value="$(arg command_delay)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lidar/rate" value="$(arg lidar_rate)"/>
    <param name="imu/rate" value="$(arg imu_rate)"/>
    <param name="baro/rate" value="$(arg baro_rate)"/>
    <param name="sonar/rate" value="$(arg sonar_rate)"/>
    <param name="ground_truth/rate" value="$(arg ground_truth_rate)"/>
    <param name="ground_truth/tf_rate" value="$(arg ground_truth_tf_rate)"/>
    <rosparam param="wait_for" subst_value="true">$(arg wait_for)</rosparam>
    <rosparam param="wait_for_nodes" subst_value="true">$(arg wait_for_nodes)</rosparam>
    <rosparam param="lag_topics" subst_value="true">$(arg lag_topics)</rosparam>
    <rosparam param="tick_topics" subst_value="true">$(arg tick_topics)</rosparam>
  </node>
  <!-- no localization runs then: map = world -->
  <node if="$(eval arg('tracker_tf') == 'ground_truth')" pkg="tf2_ros"
        type="static_transform_publisher" name="world_to_map" args="0 0 0 0 0 0 world map"/>
</launch>
