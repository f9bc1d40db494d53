# Test fixture: the shipped shapes with MTTFs far beyond a test's run, so that only scripted breaks happen.
component_types:
  cylinder:
    shape: cylinder
    size: [0.030, 0.040]
    mttf: 10000000.0
    failure: {distribution: exponential}
  box:
    shape: box
    size: [0.030, 0.024, 0.040]
    mttf: 10000000.0
    failure: {distribution: exponential}
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 10000000.0
    failure: {distribution: exponential}
