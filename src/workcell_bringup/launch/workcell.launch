<launch>
  <!-- The whole workcell, headless: the plant (arm_sim), vision, TLRPS, the Component Space Reasoner,
       the external agents, component failures and the ground-truth metrics, on the plant's /clock.
       vision: camera (camera_sim + classifier_node, the default) or truth (truth_vision: the ground
               truth as the workspace description, perception without errors)
       policy: csr | reactive | fifo | predictive (CSR's agenda policy, see csr_reasoner/README.md), or none: no CSR
               (nothing is repaired; or a test starts its own csr_node)
       recovery: return | hold (TLRPS after a COLLISION with an object in the hand, see tlrps_control)
       seed: the run's random streams (agents, spare arrivals, failures, sensor noise); -1, the default,
               takes the scenario's seed
       record: true writes a bag (bag:=PATH, default ROS_HOME/workcell.bag) of /clock, the interface
               topics, the vision mirror, the arm's /joint_states and /arm/status (what a fresh TLRPS
               needs to read the pictures again: scripts/replay BAG with its vision option), CSR's agenda and
               belief and the ground truth
       markers: true runs csr_markers, CSR's belief for rviz on /csr/markers (display.launch shows it,
               with the arm and TLRPS's world; on a recorded bag: rosrun csr_reasoner csr_markers)
       scenario: every node reads it (or its component types and workcell): the plant, vision, TLRPS,
               CSR, the agents and the metrics
       real_time_factor: plant seconds per wall second, default 1 (scripts/demo runs at 20)
       hold: wall seconds the plant holds at t = 0 at least, default 0; beyond it the plant's clock
               stays at t = 0 until every node of this launch is up (arm_sim's start gate: each node
               subscribes the topic it subscribes last), for wait_timeout wall seconds at most
       wait_for_more: NODE:TOPIC entries the start gate waits for too (a test's or a runner's own node)
       lockstep: wall seconds, at most, the plant goes at real time once the arm comes to rest, waiting
               for TLRPS's next motion (0: off; workcell_sim/README.md)
       home_idle: plant s without a command before TLRPS sends the idle arm home (tlrps_control's
               ~home_idle); default 0: home within each command (far faster than real time the camera
               gives about a picture a plant second, and the trip home after every command gives it
               the whole table in time; with truth_vision 1 s is quicker but had FAILED_GRASPs at 480 x)
       check_step: m, at most, any point of the arm moves between two states TLRPS checks along a
               motion (tlrps_control's ~check_step); default 0: the joint resolution alone
       tf: true (the default) runs robot_state_publisher and the static workcell frames (rviz, and the
               classifier's camera pose); false leaves them out where nothing reads tf: vision:=truth
               headless (an evaluation run: 7 % of the run's CPU)
       Each arg's default is in its tag below; workcell_bringup/README.md has them all in a table. -->
  <arg name="scenario" default="$(find workcell_description)/config/scenarios/default.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="hold" default="0.0"/>
  <arg name="wait_timeout" default="120.0"/>
  <arg name="wait_for_more" default=""/>
  <arg name="lockstep" default="0.1"/>
  <arg name="policy" default="csr"/>
  <arg name="vision" default="camera"/>
  <arg name="home_idle" default="0.0"/>
  <arg name="check_step" default="0.0"/>
  <arg name="recovery" default="return"/>
  <arg name="seed" default="-1"/>
  <arg name="record" default="false"/>
  <arg name="markers" default="false"/>
  <arg name="tf" default="true"/>
  <arg name="bag" default="workcell.bag"/>
  <!-- the sensors' noise streams: the run's seed, or 1 as before when the scenario's own is used -->
  <arg name="sensor_seed" value="$(eval 1 if int(seed) &lt; 0 else int(seed))"/>
  <!-- LCM multicast reaches every process on the machine, whatever its ROS master: give each
       simultaneous run its own group or port (e.g. udpm://239.255.76.67:7701?ttl=0) -->
  <arg name="lcm_url" default=""/>
  <!-- where TLRPS listens: the vision's group unless a test puts a lossy link between (lcm_loss.test) -->
  <arg name="tlrps_lcm_url" default="$(arg lcm_url)"/>
  <!-- the start gate: each node of this launch and the subscription it makes once its setup is done -->
  <arg name="wait_for" value="$(eval ' '.join(
       ['/tlrps:/arm/status', '/component_failures:/sim/objects', '/external_agent:/tlrps/command',
        '/workcell_metrics:/csr/workcell']
       + (['/truth_vision:/sim/objects'] if vision == 'truth' else ['/camera_sim:/joint_states', '/classifier:/camera/image_raw'])
       + (['/csr:/tlrps/control'] if policy != 'none' else [])
       + (['/recorder:/arm/status'] if str(record).lower() in ('true', '1') else [])
       + ([wait_for_more] if wait_for_more else [])))"/>
  <include file="$(find workcell_sim)/launch/arm_sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="hold" value="$(arg hold)"/>
    <arg name="wait_for" value="$(arg wait_for)"/>
    <arg name="wait_timeout" value="$(arg wait_timeout)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
  </include>
  <!-- the arm's tf and the static frames (the camera's pose among them) -->
  <include if="$(eval str(tf).lower() in ('true', '1') or vision == 'camera')"
           file="$(find workcell_description)/launch/description.launch">
    <arg name="joint_states" value="/arm_sim/display_joint_states"/>
  </include>
  <include if="$(eval vision == 'camera')" file="$(find workcell_sim)/launch/camera_sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg sensor_seed)"/>
  </include>
  <include if="$(eval vision == 'camera')" file="$(find vision_classifier)/launch/vision.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
  </include>
  <include if="$(eval vision == 'truth')" file="$(find workcell_sim)/launch/truth_vision.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg sensor_seed)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
  </include>
  <include file="$(find tlrps_control)/launch/tlrps.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="recovery" value="$(arg recovery)"/>
    <arg name="home_idle" value="$(arg home_idle)"/>
    <arg name="check_step" value="$(arg check_step)"/>
    <arg name="lcm_url" value="$(arg tlrps_lcm_url)"/>
  </include>
  <include unless="$(eval policy == 'none')" file="$(find csr_reasoner)/launch/csr.launch">
    <arg name="policy" value="$(arg policy)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="markers" value="$(arg markers)"/>
  </include>
  <include file="$(find disturbance_agent)/launch/disturbances.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
  </include>
  <node if="$(arg record)" pkg="rosbag" type="record" name="recorder" output="log"
        args="-O $(arg bag) /clock /tlrps/update /tlrps/command /tlrps/report /tlrps/control /vision/workspace
              /csr/agenda /csr/workcell /sim/objects /sim/events /workcell/health /metrics
              /joint_states /arm/status"/>
</launch>
