<launch>
  <!-- Perfect perception from the plant's ground truth (a stand-in for camera_sim + classifier_node):
       the workspace description on LCM VISION_WORKSPACE and /vision/workspace. -->
  <arg name="lcm_url" default=""/>   <!-- "" = LCM's default, udpm://239.255.76.67:7667?ttl=0 -->
  <arg name="scenario" default=""/>  <!-- given: its component types replace component_types -->
  <arg name="component_types" default="$(find workcell_description)/config/component_types.yaml"/>
  <arg name="position_noise" default="0.0005"/>
  <arg name="theta_noise" default="0.5"/>
  <arg name="seed" default="1"/>  <!-- the detection noise -->
  <node pkg="workcell_sim" type="truth_vision" name="truth_vision" output="screen" respawn="true" respawn_delay="1">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="component_types_file" value="$(arg component_types)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
    <param name="position_noise" value="$(arg position_noise)"/>
    <param name="theta_noise" value="$(arg theta_noise)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
