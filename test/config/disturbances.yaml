# Test fixture: the default workcell with quickly failing components and one scripted event of each kind.
scenario:
  name: disturbances
  description: fast failures and scripted events, for the plant and agents suite
  component_types: fast_types.yaml
  workcell: ../../src/workcell_description/config/workcell.yaml
  seed: 11
  duration: 60.0
  initial_objects:
    - {type: cylinder, compartment: compartment-1-1}
    - {type: box, compartment: compartment-1-2}
    - {type: box, compartment: compartment-1-3}
    - {type: triangle, compartment: compartment-2-1}
    - {type: cylinder, compartment: compartment-2-3}
    - {type: cylinder, x: 0.05, y: 0.195, theta: 0.0}
    - {type: triangle, x: 0.10, y: 0.195, theta: 15.0}
  spare_supply:               # a spare a second, and no room for one (the staging area holds a spare
    rate: 1.0                 # already): each comes, is refused and said so, and the agent goes on
    types: {cylinder: 1.0}
    area: staging
    max_spares: 1
  events:
    - {t: 1.0, action: add, type: box, x: 0.15, y: 0.245, theta: 0.0}
    - {t: 2.0, action: move, object: cylinder-3, x: 0.05, y: 0.245, theta: 10.0}
    - {t: 3.0, action: remove, object: triangle-2}
    - {t: 4.0, action: break, object: box-2}
  random_events:
    rates: {add: 0.0, move: 0.0, remove: 0.0, break: 0.0}
    adversarial: false
