# Short-lived component types for scenarios/busy.yaml: exponential lifetimes of 240 s, so that nine
# compartments fail faster than one arm replaces them. Same schema as component_types.yaml.
component_types:
  cylinder:
    shape: cylinder
    size: [0.030, 0.040]
    mttf: 240.0
    failure: {distribution: exponential}
  box:
    shape: box
    size: [0.030, 0.024, 0.040]
    mttf: 240.0
    failure: {distribution: exponential}
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 240.0
    failure: {distribution: exponential}
