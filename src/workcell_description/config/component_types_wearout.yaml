# Wear-out component types for scenarios/wearout.yaml: every type fails by a Weibull law of shape 3
# (the hazard grows with age, lifetimes cluster near the MTTF), and fails hidden: the breadboard
# tests its components every 240 s (self_test), so a failure shows, and the arm can repair it, only
# at the next test, 120 s later on average. A planned replacement before the likely failure avoids
# that wait; one run to failure pays it. Same schema as component_types.yaml.
component_types:
  cylinder:
    shape: cylinder
    size: [0.030, 0.040]
    mttf: 600.0
    failure: {distribution: weibull, shape: 3.0, self_test: 240.0}
    replace_after: 360.0
  box:
    shape: box
    size: [0.030, 0.024, 0.040]
    mttf: 600.0
    failure: {distribution: weibull, shape: 3.0, self_test: 240.0}
    replace_after: 360.0
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 600.0
    failure: {distribution: weibull, shape: 3.0, self_test: 240.0}
    replace_after: 360.0
