# CSR's belief about one component (an active object, paper 3.2.1).

string id          # <type>-<k>
string type        # component type
string status      # new | operating | failed | removed | held | unreachable
float64 x          # centre, metres, table frame
float64 y          # centre, metres, table frame
float64 theta      # rotation about table z, degrees, counter-clockwise
string location    # a compartment id, or "table"; "" once it has left the domain (TLRPS deleted it)
uint32 task        # id of the task that holds it, 0 = none
