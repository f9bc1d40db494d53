# Test fixture for the seams between CSR and TLRPS: every compartment filled; the three boxes come due
# for routine replacement together at 40 s with one spare box for them; a person takes a working
# triangle away at 120 s; spares of the other types wait on the staging area.
scenario:
  name: seams
  description: three routine replacements due at once with one spare, a working component taken away
  component_types: routine_types.yaml
  workcell: ../../src/workcell_description/config/workcell.yaml
  seed: 5
  duration: 600.0
  initial_objects:
    - {type: cylinder, compartment: compartment-1-1}   # cylinder-1
    - {type: box, compartment: compartment-1-2}        # box-1
    - {type: box, compartment: compartment-1-3}        # box-2
    - {type: triangle, compartment: compartment-2-1}   # triangle-1, taken away at 120 s
    - {type: cylinder, compartment: compartment-2-2}   # cylinder-2
    - {type: cylinder, compartment: compartment-2-3}   # cylinder-3
    - {type: box, compartment: compartment-3-1}        # box-3
    - {type: triangle, compartment: compartment-3-2}   # triangle-2
    - {type: triangle, compartment: compartment-3-3}   # triangle-3
    - {type: box, x: 0.05, y: 0.21, theta: 0.0}        # box-4, the one spare box
    - {type: triangle, x: 0.10, y: 0.21, theta: 0.0}   # triangle-4
    - {type: cylinder, x: 0.15, y: 0.21, theta: 0.0}   # cylinder-4
  spare_supply:
    rate: 0.0
    types: {box: 1.0}
    area: staging
    max_spares: 0
  events:
    - {t: 120.0, action: remove, object: triangle-1}
  random_events:
    rates: {add: 0.0, move: 0.0, remove: 0.0, break: 0.0}
    adversarial: false
