<launch>
  <!-- The simulated plant, headless: the Alpha I, the gripper, the tabletop and the workcell.
       sim_time: arm_sim publishes /clock and runs at real_time_factor (0: as fast as it can). -->
  <arg name="scenario" default="$(find workcell_description)/config/scenarios/default.yaml"/>
  <arg name="sim_time" default="true"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="hold" default="0.0"/>
  <!-- the start gate: NODE:TOPIC entries; the clock stays at t = 0 until each node subscribes its topic
       (after hold; for wait_timeout wall seconds at most). "" : no gate -->
  <arg name="wait_for" default=""/>
  <arg name="wait_timeout" default="120.0"/>
  <!-- wall seconds, at most, the plant goes at real time once the arm comes to rest, waiting for the
       controller's next command (0: off; workcell_sim/README.md, Lockstep) -->
  <arg name="lockstep" default="0.1"/>
  <param name="/use_sim_time" value="$(arg sim_time)"/>
  <!-- respawn: a restarted arm_sim carries on from the state file the last one of this launch left in
       ROS_HOME (~state_file: every object, what the hand holds, the ids given, the clock) -->
  <node pkg="workcell_sim" type="arm_sim" name="arm_sim" output="screen" respawn="true" respawn_delay="1">
    <param name="scenario_file" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="hold" value="$(arg hold)"/>
    <param name="wait_for" value="$(arg wait_for)"/>
    <param name="wait_timeout" value="$(arg wait_timeout)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
  </node>
</launch>
