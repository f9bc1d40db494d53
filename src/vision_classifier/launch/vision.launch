<launch>
  <!-- The vision system: the simulated overhead camera and the classifier, headless. The camera needs
       the plant's ground truth (/sim/objects) and the arm's tf (robot_state_publisher); the classifier
       needs /camera/* and the tf table -> camera (workcell_publisher): description.launch gives both. -->
  <arg name="lcm_url" default=""/>   <!-- "" = LCM's default, udpm://239.255.76.67:7667?ttl=0 -->
  <arg name="model_file" default="$(find vision_classifier)/data/model.yaml"/>
  <arg name="component_types" default="$(find workcell_description)/config/component_types.yaml"/>
  <arg name="workcell" default="$(find workcell_description)/config/workcell.yaml"/>
  <node pkg="vision_classifier" type="camera_sim" name="camera_sim" output="screen">
    <param name="component_types_file" value="$(arg component_types)"/>
    <param name="workcell_file" value="$(arg workcell)"/>
  </node>
  <node pkg="vision_classifier" type="classifier_node" name="classifier" output="screen">
    <param name="model_file" value="$(arg model_file)"/>
    <param name="component_types_file" value="$(arg component_types)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
  </node>
</launch>
