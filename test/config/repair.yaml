# Test fixture: the default workcell, durable components, one spare box and one scripted break: the
# whole system must take the broken box out and put the spare in.
scenario:
  name: repair
  description: one break, one spare, for the end-to-end repair suite
  component_types: durable_types.yaml
  workcell: ../../src/workcell_description/config/workcell.yaml
  seed: 3
  duration: 300.0
  initial_objects:             # every compartment filled, so the spare has only one place to go
    - {type: cylinder, compartment: compartment-1-1}   # cylinder-1
    - {type: box, compartment: compartment-1-2}        # box-1
    - {type: box, compartment: compartment-1-3}        # box-2, breaks at 20 s
    - {type: triangle, compartment: compartment-2-1}   # triangle-1
    - {type: cylinder, compartment: compartment-2-2}   # cylinder-2
    - {type: cylinder, compartment: compartment-2-3}   # cylinder-3
    - {type: box, compartment: compartment-3-1}        # box-3
    - {type: triangle, compartment: compartment-3-2}   # triangle-2
    - {type: triangle, compartment: compartment-3-3}   # triangle-3
    - {type: box, x: 0.10, y: 0.21, theta: 20.0}       # box-4, the spare
  spare_supply:
    rate: 0.0
    types: {box: 1.0}
    area: staging
    max_spares: 0
  events:
    - {t: 20.0, action: break, object: box-2}
  random_events:
    rates: {add: 0.0, move: 0.0, remove: 0.0, break: 0.0}
    adversarial: false
