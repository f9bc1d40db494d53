<launch>
  <!-- The Component Space Reasoner, headless. -->
  <arg name="policy" default="csr"/>
  <arg name="scenario" default=""/>  <!-- given: its component types and workcell replace the two below -->
  <arg name="tlrps_node" default="tlrps"/>  <!-- the node that must have subscribed before a command goes -->
  <arg name="workcell" default="$(find workcell_description)/config/workcell.yaml"/>
  <arg name="component_types" default="$(find workcell_description)/config/component_types.yaml"/>
  <!-- markers: true runs csr_markers, CSR's belief in rviz on /csr/markers (off headless: far faster
       than real time it is one more node on the clock) -->
  <arg name="markers" default="false"/>
  <!-- respawn: a restarted csr_node resynchronises from the full update TLRPS sends a new subscriber -->
  <node pkg="csr_reasoner" type="csr_node" name="csr" output="screen" respawn="true" respawn_delay="2">
    <param name="policy" value="$(arg policy)"/>
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="tlrps_node" value="$(arg tlrps_node)"/>
    <param name="workcell" value="$(arg workcell)"/>
    <param name="component_types" value="$(arg component_types)"/>
    <rosparam command="load" file="$(find csr_reasoner)/config/csr.yaml"/>
  </node>
  <node if="$(arg markers)" pkg="csr_reasoner" type="csr_markers" name="csr_markers" output="screen" respawn="true"/>
</launch>
