# The default scenario: the 3 x 3 workcell with seven compartments filled, two empty and a few
# spares on the staging area; spares keep arriving, components fail by their MTTF, and people
# occasionally move, remove and break things.
#
# Ids: initial objects are numbered per type in the order listed (the first cylinder is cylinder-1),
# and scripted or random additions continue that numbering. Paths are relative to this file.
scenario:
  name: default
  description: 3 x 3 mixed bin, 7 installed, 3 spares, steady spare supply and light disturbances
  component_types: ../component_types.yaml
  workcell: ../workcell.yaml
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
    collect_scrap: 300.0       # s between the emptying of the scrap area by whoever brings the spares
  events:
    - {t: 300.0, action: break, object: box-2}
    - {t: 600.0, action: move, object: box-4, x: 0.06, y: 0.24, theta: 45.0}
    - {t: 900.0, action: add, type: cylinder, x: 0.14, y: 0.24, theta: 0.0}
    - {t: 1200.0, action: remove, object: triangle-3}
  random_events:
    rates: {add: 0.0, move: 0.0005, remove: 0.0002, break: 0.0003}   # events per second
    adversarial: false
