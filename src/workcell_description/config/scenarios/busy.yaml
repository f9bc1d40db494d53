# Busy: components live 240 s on average (component_types_busy.yaml) and spares are plenty: nine
# compartments fail faster than the one arm replaces them, so the arm's time is the limit.
scenario:
  name: busy
  description: "failures faster than the arm repairs: the arm is the limit"
  component_types: ../component_types_busy.yaml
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
    rate: 0.05
    types: {cylinder: 0.4, box: 0.3, triangle: 0.3}
    area: staging
    max_spares: 8
    collect_scrap: 60.0        # s between the emptying of the scrap area by whoever brings the spares (a
                               # spare comes every 20 s: at 300 s the six places of the scrap area, not the
                               # arm, were the limit, the arm idle a third of the time)
  events: []
  random_events:
    rates: {add: 0.0, move: 0.0, remove: 0.0, break: 0.0}
    adversarial: false
