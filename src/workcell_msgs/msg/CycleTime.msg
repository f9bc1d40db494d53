# Extension (tlrps_control, issue #12): how long a command TLRPS carried out took, against a lower
# bound for the motions it chose: each segment no shorter than its largest joint move over that
# joint's velocity limit (the URDF's), and each gripper motion no shorter than the fingers' travel
# over their speed. Published on /tlrps/cycle with the command's report.
Header header            # stamp: when the report went out (plant time)
uint32 command_id
uint8 outcome            # TaskReport's outcome
float64 seconds          # from the command's acceptance to its report (plant time)
float64 bound            # the lower bound, s
