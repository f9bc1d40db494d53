# Test fixture: the default workcell with quickly failing components that fail hidden (hidden_types.yaml).
scenario:
  name: hidden_failures
  description: fast hidden failures, for the plant and failure agent suite
  component_types: hidden_types.yaml
  workcell: ../../src/workcell_description/config/workcell.yaml
  seed: 5
  duration: 60.0
  initial_objects:
    - {type: cylinder, compartment: compartment-1-1}
    - {type: box, compartment: compartment-1-2}
    - {type: box, compartment: compartment-1-3}
    - {type: triangle, compartment: compartment-2-1}
    - {type: cylinder, compartment: compartment-2-3}
  spare_supply:
    rate: 0.0
    types: {cylinder: 1.0}
    area: staging
    max_spares: 0
  events: []
  random_events:
    rates: {add: 0.0, move: 0.0, remove: 0.0, break: 0.0}
    adversarial: false
