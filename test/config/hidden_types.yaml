# Test fixture: quickly failing components whose failures stay hidden until the breadboard's
# self-test, every 6 s of plant time (hidden_failures.test).
component_types:
  cylinder:
    shape: cylinder
    size: [0.030, 0.040]
    mttf: 8.0
    failure: {distribution: exponential, self_test: 6.0}
  box:
    shape: box
    size: [0.030, 0.024, 0.040]
    mttf: 8.0
    failure: {distribution: weibull, shape: 2.0, self_test: 6.0}
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 8.0
    failure: {distribution: exponential, self_test: 6.0}
