# Wear-out: every type fails by a Weibull law of shape 3 (component_types_wearout.yaml), hidden until
# the breadboard's next self-test (every 240 s), with spares enough (one a minute on average):
# replacing a component before its likely failure should pay, and a policy that never does should
# lose compartment-hours to failures that nobody sees for a while.
scenario:
  name: wearout
  description: "Weibull shape 3 lifetimes, failures hidden until a self-test, spares enough: routine replacement should pay"
  component_types: ../component_types_wearout.yaml
  workcell: ../workcell.yaml
  seed: 1
  duration: 1800.0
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
    rate: 0.015
    types: {cylinder: 0.4, box: 0.3, triangle: 0.3}
    area: staging
    max_spares: 6
    collect_scrap: 300.0       # s between the emptying of the scrap area by whoever brings the spares
  events: []
  random_events:
    rates: {add: 0.0, move: 0.0, remove: 0.0, break: 0.0}
    adversarial: false
