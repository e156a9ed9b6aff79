<launch>
  <!-- Algorithm 1 and the coordinate transform in the tracker's namespace. -->
  <arg name="ns" default="tracker" doc="the tracker's namespace"/>
  <arg name="transform" default="scale" doc="scale (the paper's Eq. 1) | pinhole"/>
  <arg name="config" default="$(find vision_tracking)/config/paper.yaml"
       doc="parameters, one section per node"/>
  <arg name="overrides" default=""
       doc="a second parameter file over config, relative to config/ (e.g. ablation/no_compensation.yaml; '': none)"/>
  <arg name="initial_position" default="[-2.3744, -0.6065, 2.68734]"
       doc="the tracker's initial position (m, map) for Eq. (1)"/>
  <arg name="selection" default="" doc="the detector's ~selection ('': the config's)"/>
  <arg name="map_frame" default="map" doc="the frame of target_position (the tracker's map frame)"/>
  <arg name="respawn" default="true" doc="restart the detector and the localizer if they die"/>
  <arg name="respawn_delay" default="0.2" doc="s (wall) before a restart"/>
  <arg name="use_sim_time" default="true"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <group ns="$(arg ns)">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval arg('overrides') != '')" command="load"
              file="$(find vision_tracking)/config/$(arg overrides)"/>
    <!-- both hold no state a restart would need: respawned, they pick up the next image -->
    <node pkg="vision_tracking" type="target_detector" name="target_detector" output="screen"
          respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
      <param if="$(eval arg('selection') != '')" name="selection" value="$(arg selection)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
    </node>
    <node pkg="vision_tracking" type="target_localizer" name="target_localizer" output="screen"
          respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
      <param name="transform" value="$(arg transform)"/>
      <param name="map_frame" value="$(arg map_frame)"/>
      <rosparam param="initial_position" subst_value="true">$(arg initial_position)</rosparam>
    </node>
  </group>
</launch>
