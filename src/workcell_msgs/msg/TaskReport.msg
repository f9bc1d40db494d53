# How one TaskCommand ended: done, or one of the paper's exceptions (section 2.2.2).
# TLRPS sends exactly one report per command.

uint8 DONE=0                  # the command was carried out
uint8 FAILED_GRASP=1          # TLRPS could not grasp object
uint8 COLLISION=2             # object_in_path prevents moving object (the held object)
uint8 UNREACHABLE_OBJECT=3    # object cannot be reached in its current location
uint8 UNREACHABLE_LOCATION=4  # (x y) cannot be reached
uint8 REJECTED=5              # malformed or refused command (unknown object, occupied compartment, busy, not in control)

# REJECTED only, why (an extension of the contract): a sender sends a command refused for a passing
# cause again once the cause is gone, and never again as it was one that is wrong
uint8 REJECTED_WRONG=0            # the command itself is wrong (unknown object or compartment, occupied, off the table, ...)
uint8 REJECTED_BUSY=1             # TLRPS is carrying out another command, or homing: send it after that is over
uint8 REJECTED_NOT_IN_CONTROL=2   # another source commands TLRPS (/tlrps/control): send it when control comes back
uint8 REJECTED_NOT_READY=3        # TLRPS has heard nothing from the arm yet: send it again shortly

Header header          # stamp: when the command ended
uint32 command_id      # id of the TaskCommand this answers
uint8 outcome          # one of the constants above
string object          # the object the command moved (the held object for COLLISION)
string object_in_path  # COLLISION only: the object that blocks the motion; empty otherwise
float64 x              # UNREACHABLE_LOCATION: the location that cannot be reached; else the command's target
float64 y              # as x
string detail          # a sentence a person can act on
uint8 rejection        # REJECTED only: one of the REJECTED_* constants (REJECTED_WRONG otherwise)
string held            # the object TLRPS's hand holds now that the command has ended ("" for none): after a
                       # COLLISION with ~recovery:=hold, the object to put down (put-down) or place first
string source          # the command's source as sent ("csr" or "user"): with command_id and object, a sender
                       # tells the reports of its own commands from those of another's that reuse an id
