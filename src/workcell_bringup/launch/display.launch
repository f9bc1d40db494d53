<launch>
  <!-- rviz on the whole workcell: the arm, the workcell's frames and markers, TLRPS's world and CSR's
       belief (rviz/workcell.rviz of workcell_description).
       bag: empty (the default) shows a live run of workcell.launch; a path plays that bag (scripts/demo's
               run.bag, or workcell.launch record:=true) on its recorded clock: the arm from its
               /joint_states, CSR's belief from its /csr/workcell and /csr/agenda
       rate: the bag's playback speed (rosbag play -r), default 1
       markers: runs csr_markers here (CSR's belief on /csr/markers); default: true with a bag, false
               live (workcell.launch markers:=true runs it there)
       rviz: false starts everything but rviz (no display needed) -->
  <arg name="bag" default=""/>
  <arg name="rate" default="1.0"/>
  <arg name="markers" default="$(eval bag != '')"/>
  <arg name="rviz" default="true"/>
  <group if="$(eval bag != '')">
    <param name="use_sim_time" value="true"/>
    <node pkg="rosbag" type="play" name="player" args="--clock --rate $(arg rate) $(arg bag)"/>
    <include file="$(find workcell_description)/launch/description.launch">
      <arg name="joint_states" value="joint_states"/>
    </include>
  </group>
  <node if="$(arg markers)" pkg="csr_reasoner" type="csr_markers" name="csr_markers"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find workcell_description)/rviz/workcell.rviz"/>
</launch>
