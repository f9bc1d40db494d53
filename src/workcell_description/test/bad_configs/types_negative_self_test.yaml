# Bad on purpose: a negative self-test period
component_types:
  cylinder:
    shape: cylinder
    size: [0.030, 0.040]
    mttf: 600.0
    failure: {distribution: weibull, shape: 2.0}
    replace_after: 480.0
  box:
    shape: box
    size: [0.030, 0.024, 0.040]
    mttf: 900.0
    failure: {distribution: exponential, self_test: -60.0}
    replace_after: 900.0
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 750.0
    failure: {distribution: weibull, shape: 3.0}
    replace_after: 600.0
