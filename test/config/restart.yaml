# test/restart.test: the default scenario's workcell, objects and spare supply, with no person about
# (no scripted or random events): a killed tlrps_node must carry on under the same ids, and nothing
# else may move or take objects meanwhile.
#
# Ids: initial objects are numbered per type in the order listed (the first cylinder is cylinder-1),
# and scripted or random additions continue that numbering. Paths are relative to this file.
scenario:
  name: restart
  description: the default workcell and supply, no external agents
  component_types: ../../src/workcell_description/config/component_types.yaml
  workcell: ../../src/workcell_description/config/workcell.yaml
  seed: 1
  duration: 1800.0            # seconds of ROS (sim) time
  initial_objects:
    - {type: cylinder, compartment: compartment-1-1}     # cylinder-1
    - {type: box, compartment: compartment-1-2}          # box-1
    - {type: box, compartment: compartment-1-3}          # box-2
    - {type: triangle, compartment: compartment-2-1}     # triangle-1
    - {type: cylinder, compartment: compartment-2-3}     # cylinder-2
    - {type: box, compartment: compartment-3-1}          # box-3
    - {type: triangle, compartment: compartment-3-3}     # triangle-2
    - {type: cylinder, x: 0.05, y: 0.195, theta: 0.0}    # cylinder-3, a spare
    - {type: triangle, x: 0.10, y: 0.195, theta: 15.0}   # triangle-3, a spare
    - {type: box, x: 0.15, y: 0.195, theta: 90.0}        # box-4, a spare
  spare_supply:
    rate: 0.004                # Poisson arrivals per second
    types: {cylinder: 0.4, box: 0.3, triangle: 0.3}
    area: staging
    max_spares: 5              # no arrival while this many new spares lie in the area
  events: []
  random_events:
    rates: {add: 0.0, move: 0.0, remove: 0.0, break: 0.0}   # events per second
    adversarial: false
