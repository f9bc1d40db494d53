# The fixed overhead camera (paper, section 3.1: "a single camera with a fixed viewpoint").
# A pinhole camera, 1.0 m above the tabletop looking straight down: 1 pixel is about 1 mm on the table.
# pose is the camera's optical frame (z along the view, x right, y down in the image) in the table
# frame; rpy in radians. With roll = pi, yaw = -pi/2 the image's right is table -y and its bottom
# is table -x, so the arm appears at the bottom of the picture.
camera:
  width: 640
  height: 480
  fx: 1000.0
  fy: 1000.0
  cx: 319.5
  cy: 239.5
  rate: 10.0
  pose: {x: 0.12, y: 0.0, z: 1.0, roll: 3.141592653589793, pitch: 0.0, yaw: -1.5707963267948966}
