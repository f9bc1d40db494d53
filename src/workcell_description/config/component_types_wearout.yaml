# Wear-out component types for scenarios/wearout.yaml: every type fails by a Weibull law of shape 3
# (the hazard grows with age, lifetimes cluster near the MTTF), so a routine replacement before the
# likely failure can pay. Same schema as component_types.yaml.
component_types:
  cylinder:
    shape: cylinder
    size: [0.030, 0.040]
    mttf: 600.0
    failure: {distribution: weibull, shape: 3.0}
    replace_after: 360.0
  box:
    shape: box
    size: [0.030, 0.024, 0.040]
    mttf: 600.0
    failure: {distribution: weibull, shape: 3.0}
    replace_after: 360.0
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 600.0
    failure: {distribution: weibull, shape: 3.0}
    replace_after: 360.0
