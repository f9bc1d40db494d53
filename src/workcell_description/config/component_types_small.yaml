# Small parts for the 10 x 10 breadboard (workcell_10x10.yaml). Same schema as component_types.yaml.
# Slim and tall: at the breadboard's 19 mm pitch the Alpha I's fingers (6 mm thick, 20 mm wide, the
# pad centre 18 mm above the tips) cannot go down beside a part into its compartment, so they close
# on the part's upper end, above the 5 mm sockets; a part must stand at least 5 + 18 + 6 mm tall.
component_types:
  pin:
    shape: cylinder
    size: [0.008, 0.034]
    mttf: 400.0
    failure: {distribution: weibull, shape: 2.0}
    replace_after: 320.0
  chip:
    shape: box
    size: [0.008, 0.006, 0.032]
    mttf: 600.0
    failure: {distribution: exponential}
  wedge:
    shape: triangle
    size: [0.009, 0.033]
    mttf: 500.0
    failure: {distribution: weibull, shape: 3.0}
    replace_after: 400.0
