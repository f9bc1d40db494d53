# Component types: the paper's step (0) file (section 3.2), read by CSR at start and by every node
# that needs a type's shape. Schema: ../../../../shared/interface.md ("Files") and this package's README.
#   shape:         cylinder | box | triangle (an equilateral triangular prism)
#   size:          cylinder: [diameter, height]; box: [x, y, z]; triangle: [side, height]  (metres)
#   mttf:          mean time to failure, seconds of ROS time
#   failure:       {distribution: exponential} or {distribution: weibull, shape: k}; the Weibull scale
#                  is chosen so that the mean equals mttf; optional self_test: s between the
#                  breadboard's self-tests (a failure shows, the flag drops, only at the next one;
#                  default 0: at once). Until then the compartment is down but looks operating.
#   replace_after: age at which CSR schedules the routine replacement (default: mttf)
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
    failure: {distribution: exponential}
    replace_after: 900.0
  triangle:
    shape: triangle
    size: [0.034, 0.040]
    mttf: 750.0
    failure: {distribution: weibull, shape: 3.0}
    replace_after: 600.0
