# Extension (plant): one external event as it happens (/sim/events): what an external agent or a
# component failure did to the ground truth.

Header header
string source            # scripted | random | adversarial | spares | failure
string action            # spawn | move | remove | break | fail (a hidden failure: the component stopped
                         # working at the stamp; its flag drops, a break, at its next self-test)
string object            # the object acted on (for spawn: the id it got)
string type              # component type (spawn)
float64 x                # target pose (spawn, move), table frame
float64 y
float64 theta
bool ok                  # false if the plant refused it
string detail            # the plant's answer
