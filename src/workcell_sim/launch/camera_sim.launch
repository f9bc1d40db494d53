<launch>
  <!-- The simulated overhead camera, headless: renders the plant's ground truth (/sim/objects) with the
       arm posed as /joint_states had it at the same instant, and publishes /camera/image_raw and
       /camera/camera_info.
       A real camera driver publishing the same topics replaces it. -->
  <arg name="scenario" default=""/>  <!-- given: its component types and workcell replace the two below -->
  <arg name="component_types" default="$(find workcell_description)/config/component_types.yaml"/>
  <arg name="workcell" default="$(find workcell_description)/config/workcell.yaml"/>
  <arg name="seed" default="1"/>  <!-- the image noise -->
  <node pkg="workcell_sim" type="camera_sim" name="camera_sim" output="screen" respawn="true" respawn_delay="1">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="component_types_file" value="$(arg component_types)"/>
    <param name="workcell_file" value="$(arg workcell)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>
