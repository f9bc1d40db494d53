# The scale scenario: the 10 x 10 breadboard of small parts, 90 installed, 10 empty, 20 spares.
# Generated once from a fixed seed and committed; ids are numbered per type in the order listed.
scenario:
  name: large
  description: 10 x 10 breadboard, 90 installed, 10 empty, 20 spares, busy disturbances
  component_types: ../component_types_small.yaml
  workcell: ../workcell_10x10.yaml
  seed: 10
  duration: 3600.0
  initial_objects:
    - {type: pin, compartment: compartment-1-1}
    - {type: chip, compartment: compartment-1-3}
    - {type: wedge, compartment: compartment-1-4}
    - {type: pin, compartment: compartment-1-6}
    - {type: chip, compartment: compartment-1-7}
    - {type: chip, compartment: compartment-1-8}
    - {type: pin, compartment: compartment-1-9}
    - {type: wedge, compartment: compartment-1-10}
    - {type: wedge, compartment: compartment-2-1}
    - {type: pin, compartment: compartment-2-2}
    - {type: pin, compartment: compartment-2-3}
    - {type: chip, compartment: compartment-2-4}
    - {type: chip, compartment: compartment-2-5}
    - {type: wedge, compartment: compartment-2-6}
    - {type: pin, compartment: compartment-2-7}
    - {type: chip, compartment: compartment-2-8}
    - {type: chip, compartment: compartment-2-9}
    - {type: pin, compartment: compartment-2-10}
    - {type: wedge, compartment: compartment-3-1}
    - {type: wedge, compartment: compartment-3-2}
    - {type: pin, compartment: compartment-3-3}
    - {type: pin, compartment: compartment-3-4}
    - {type: chip, compartment: compartment-3-5}
    - {type: pin, compartment: compartment-3-6}
    - {type: pin, compartment: compartment-3-8}
    - {type: chip, compartment: compartment-3-9}
    - {type: chip, compartment: compartment-3-10}
    - {type: chip, compartment: compartment-4-1}
    - {type: pin, compartment: compartment-4-2}
    - {type: wedge, compartment: compartment-4-3}
    - {type: pin, compartment: compartment-4-4}
    - {type: chip, compartment: compartment-4-5}
    - {type: wedge, compartment: compartment-4-7}
    - {type: wedge, compartment: compartment-4-8}
    - {type: pin, compartment: compartment-4-9}
    - {type: chip, compartment: compartment-4-10}
    - {type: chip, compartment: compartment-5-1}
    - {type: chip, compartment: compartment-5-2}
    - {type: chip, compartment: compartment-5-3}
    - {type: wedge, compartment: compartment-5-4}
    - {type: pin, compartment: compartment-5-5}
    - {type: pin, compartment: compartment-5-6}
    - {type: chip, compartment: compartment-5-7}
    - {type: chip, compartment: compartment-5-8}
    - {type: wedge, compartment: compartment-5-9}
    - {type: pin, compartment: compartment-5-10}
    - {type: pin, compartment: compartment-6-1}
    - {type: chip, compartment: compartment-6-2}
    - {type: chip, compartment: compartment-6-3}
    - {type: wedge, compartment: compartment-6-4}
    - {type: pin, compartment: compartment-6-6}
    - {type: pin, compartment: compartment-6-7}
    - {type: chip, compartment: compartment-6-8}
    - {type: chip, compartment: compartment-6-9}
    - {type: wedge, compartment: compartment-7-1}
    - {type: chip, compartment: compartment-7-4}
    - {type: pin, compartment: compartment-7-5}
    - {type: wedge, compartment: compartment-7-6}
    - {type: pin, compartment: compartment-7-7}
    - {type: pin, compartment: compartment-7-8}
    - {type: chip, compartment: compartment-7-9}
    - {type: chip, compartment: compartment-7-10}
    - {type: chip, compartment: compartment-8-1}
    - {type: wedge, compartment: compartment-8-2}
    - {type: pin, compartment: compartment-8-3}
    - {type: chip, compartment: compartment-8-5}
    - {type: wedge, compartment: compartment-8-6}
    - {type: wedge, compartment: compartment-8-7}
    - {type: pin, compartment: compartment-8-8}
    - {type: pin, compartment: compartment-8-9}
    - {type: chip, compartment: compartment-8-10}
    - {type: chip, compartment: compartment-9-1}
    - {type: chip, compartment: compartment-9-2}
    - {type: wedge, compartment: compartment-9-3}
    - {type: pin, compartment: compartment-9-5}
    - {type: chip, compartment: compartment-9-6}
    - {type: pin, compartment: compartment-9-7}
    - {type: wedge, compartment: compartment-9-8}
    - {type: pin, compartment: compartment-9-9}
    - {type: chip, compartment: compartment-9-10}
    - {type: chip, compartment: compartment-10-1}
    - {type: chip, compartment: compartment-10-2}
    - {type: pin, compartment: compartment-10-3}
    - {type: wedge, compartment: compartment-10-4}
    - {type: pin, compartment: compartment-10-5}
    - {type: chip, compartment: compartment-10-6}
    - {type: chip, compartment: compartment-10-7}
    - {type: pin, compartment: compartment-10-8}
    - {type: wedge, compartment: compartment-10-9}
    - {type: pin, compartment: compartment-10-10}
    - {type: pin, x: 0.020, y: 0.190, theta: 36.4}
    - {type: chip, x: 0.050, y: 0.190, theta: 14.2}
    - {type: wedge, x: 0.080, y: 0.190, theta: 82.9}
    - {type: pin, x: 0.110, y: 0.190, theta: 44.6}
    - {type: chip, x: 0.140, y: 0.190, theta: 80.4}
    - {type: wedge, x: 0.020, y: 0.210, theta: 66.3}
    - {type: pin, x: 0.050, y: 0.210, theta: 89.3}
    - {type: chip, x: 0.080, y: 0.210, theta: 24.5}
    - {type: wedge, x: 0.110, y: 0.210, theta: 43.4}
    - {type: pin, x: 0.140, y: 0.210, theta: 45.0}
    - {type: chip, x: 0.020, y: 0.230, theta: 15.0}
    - {type: wedge, x: 0.050, y: 0.230, theta: 60.7}
    - {type: pin, x: 0.080, y: 0.230, theta: 80.8}
    - {type: chip, x: 0.110, y: 0.230, theta: 12.2}
    - {type: wedge, x: 0.140, y: 0.230, theta: 48.7}
    - {type: pin, x: 0.020, y: 0.250, theta: 31.4}
    - {type: chip, x: 0.050, y: 0.250, theta: 34.9}
    - {type: wedge, x: 0.080, y: 0.250, theta: 63.2}
    - {type: pin, x: 0.110, y: 0.250, theta: 50.3}
    - {type: chip, x: 0.140, y: 0.250, theta: 8.9}
  spare_supply:
    rate: 0.02
    types: {pin: 0.4, chip: 0.3, wedge: 0.3}
    area: staging
    max_spares: 25
    collect_scrap: 120.0       # s between the emptying of the scrap area by whoever brings the spares
  events: []
  random_events:
    rates: {add: 0.0, move: 0.002, remove: 0.001, break: 0.002}
    adversarial: false
