# csr_node's tuning, loaded into its private namespace by csr.launch (<rosparam command="load">).
# These are the node's own defaults: a bare `rosrun csr_reasoner csr_node` runs with the same values.
# What a run is about (policy, scenario_file, workcell, component_types, tlrps_node) comes from
# csr.launch's args. A name here that csr_node does not read is reported at start (and ignored).

# s of ROS time CSR waits for the report of a command before it reissues it
command_timeout: 60.0
# s between the timer's cycles (routine replacements come due with time, not with updates)
cycle_period: 0.5
# s after a FAILED_GRASP before CSR tries the same object again without news of it
grasp_retry_timeout: 20.0
# COLLISIONs in a row that CSR cannot clear before it waits between commands
collision_streak: 3
