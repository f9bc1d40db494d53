<launch>
  <!-- The vision system, headless: the classifier reads /camera/image_raw and /camera/camera_info (from
       the simulated camera, workcell_sim/launch/camera_sim.launch, or a real one) and the tf
       table -> camera (workcell_publisher, description.launch), and sends the workspace description on
       LCM VISION_WORKSPACE and /vision/workspace. -->
  <arg name="lcm_url" default=""/>   <!-- "" = LCM's default, udpm://239.255.76.67:7667?ttl=0 -->
  <arg name="model_file" default=""/>  <!-- "": the model trained on the scenario's types (data/model*.yaml) -->
  <arg name="scenario" default=""/>  <!-- given: its component types replace component_types -->
  <arg name="component_types" default="$(find workcell_description)/config/component_types.yaml"/>
  <node pkg="vision_classifier" type="classifier_node" name="classifier" output="screen" respawn="true" respawn_delay="1">
    <param name="model_file" value="$(arg model_file)"/>
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="component_types_file" value="$(arg component_types)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
  </node>
</launch>
