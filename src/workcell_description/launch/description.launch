<launch>
  <!-- The Alpha I model, its tf tree (robot_state_publisher), and the static workcell frames.
       zero_joints: publish the joints at zero when no arm (arm_sim) publishes /joint_states.
       joint_states: robot_state_publisher's input; workcell.launch gives it arm_sim's
               ~display_joint_states (at most 30 a second of wall time, however fast the plant runs). -->
  <arg name="workcell_file" default="$(find workcell_description)/config/workcell.yaml"/>
  <arg name="component_types_file" default="$(find workcell_description)/config/component_types.yaml"/>
  <arg name="camera_file" default="$(find workcell_description)/config/camera.yaml"/>
  <arg name="zero_joints" default="false"/>
  <arg name="joint_states" default="joint_states"/>

  <param name="robot_description" textfile="$(find workcell_description)/urdf/alpha1.urdf"/>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="50.0"/>
    <remap from="joint_states" to="$(arg joint_states)"/>
  </node>

  <node pkg="joint_state_publisher" type="joint_state_publisher" name="joint_state_publisher"
        if="$(arg zero_joints)"/>

  <node pkg="workcell_description" type="workcell_publisher" name="workcell_publisher">
    <param name="workcell_file" value="$(arg workcell_file)"/>
    <param name="component_types_file" value="$(arg component_types_file)"/>
    <param name="camera_file" value="$(arg camera_file)"/>
  </node>
</launch>
