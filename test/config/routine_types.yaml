# Test fixture: durable components (no random failure within a test's run), but boxes are replaced
# routinely after 40 s: every box installed at the start comes due at once.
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
    replace_after: 40.0
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 10000000.0
    failure: {distribution: exponential}
