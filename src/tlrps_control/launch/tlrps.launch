<launch>
  <!-- TLRPS, headless: the world model, the executor and the CSR interface.
       vision: lcm (LCM channel VISION_WORKSPACE, the default) or ros (/vision/workspace).
       control: who may command at start, csr or user.
       recovery: after a COLLISION with an object in the hand, return (put it back, or down nearby) or
               hold (keep it, as the paper's TLRPS does, for CSR's put-down to follow).
       scenario: given, its component types and workcell replace component_types and workcell. -->
  <arg name="vision" default="lcm"/>
  <arg name="control" default="csr"/>
  <arg name="recovery" default="return"/>
  <!-- home_idle: plant s without a command before the idle arm goes home; 0: home within each command -->
  <arg name="home_idle" default="0.0"/>
  <!-- check_step: m, at most, any point of the arm moves between two states checked along a motion (0:
       the joint resolution alone; 0.0004: no clip of a wall between them; tlrps_control/README.md) -->
  <arg name="check_step" default="0.0"/>
  <arg name="scenario" default=""/>
  <arg name="workcell" default="$(find workcell_description)/config/workcell.yaml"/>
  <arg name="lcm_url" default=""/>   <!-- "" = LCM's default, udpm://239.255.76.67:7667?ttl=0 -->
  <arg name="component_types" default="$(find workcell_description)/config/component_types.yaml"/>
  <!-- respawn: a restarted tlrps_node carries on from the state file the last one left in ROS_HOME
       (~state_file: the same ids, what the hand holds, one report for the command it was carrying out) -->
  <node pkg="tlrps_control" type="tlrps_node" name="tlrps" output="screen" respawn="true" respawn_delay="1">
    <param name="vision" value="$(arg vision)"/>
    <param name="control" value="$(arg control)"/>
    <param name="recovery" value="$(arg recovery)"/>
    <param name="home_idle" value="$(arg home_idle)"/>
    <param name="check_step" value="$(arg check_step)"/>
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="workcell_file" value="$(arg workcell)"/>
    <param name="component_types_file" value="$(arg component_types)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
  </node>
</launch>
