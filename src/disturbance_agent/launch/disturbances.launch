<launch>
  <!-- The people and the wear of the paper's domain, against a running arm_sim. -->
  <arg name="scenario" default="$(find workcell_description)/config/scenarios/default.yaml"/>
  <arg name="start_delay" default="0.0"/>
  <!-- the random streams (external agents, spare arrivals, failures): < 0 for the scenario's own seed -->
  <arg name="seed" default="-1"/>
  <node pkg="disturbance_agent" type="external_agent" name="external_agent" output="screen">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="start_delay" value="$(arg start_delay)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node pkg="disturbance_agent" type="component_failures" name="component_failures" output="screen">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node pkg="disturbance_agent" type="workcell_metrics" name="workcell_metrics" output="screen">
    <param name="scenario_file" value="$(arg scenario)"/>
  </node>
</launch>
