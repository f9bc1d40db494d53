# Extension (plant): the simulated Alpha I's state beyond /joint_states, published by arm_sim.
# Like the real arm, the only sensor is the gripper's force switch; the rest is what a stepper
# controller knows (whether it is still stepping, and where it stopped).

Header header
bool moving              # a trajectory is being followed
bool gripper_closed      # the last gripper command was close (and the fingers have stopped)
bool force_switch        # the fingers closed on an object (the Alpha I's only sensor)
string stopped_by        # non-empty when the last trajectory stopped at contact: what was hit
string stopped_link      # the arm link (or held object) that made the contact
uint32 trajectories      # trajectories received so far (an empty one stops the arm): lets a client tell
                         # a status that answers its command from one sent before it arrived
uint32 gripper_commands  # gripper commands received so far
