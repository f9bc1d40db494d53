# Extension (plant): what the mission is about, measured from the ground truth (/metrics).

Header header
float64 elapsed                # s of ROS time observed
float64 availability           # time-average fraction of compartments holding an operating, accepted component
uint32 failures                # installed components that stopped operating
uint32 repairs                 # compartments operating again after a failure
uint32 routine_replacements    # compartments operating again after a working component was taken out
float64 mean_time_to_repair    # s from a failure to the compartment operating again (0 until one is repaired)
uint32 spares_used             # components installed that were not installed at the start
uint32 lost_track              # objects of the ground truth that CSR's belief does not account for
uint32 operating              # compartments holding an operating, accepted component now
uint32 spares_discarded       # new working parts, never installed, taken away from the scrap area (session 21)
