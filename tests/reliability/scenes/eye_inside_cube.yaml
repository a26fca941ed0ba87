# The eye inside the cube (corners at +-1), looking at its -z face, with the near
# plane at 1e-4 (z_min = -1e-5, below float18's smallest normal 2^-14): lines
# pass behind the eye, cross the eye plane and come within 1e-4 of the eye.
# extremes_test runs it at every level in every number format.
platform:
  resolution: {width: 64, height: 48}
scene:
  model: cube
  transform: {rotate_deg: [0, 0, 0], scale: 1}
  camera:
    eye: [0.1, 0.05, 0.2]
    target: [0.1, 0.05, -5]
    up: [0, 1, 0]
    fov_y_deg: 120
    near: 0.0001
    far: 10
  frames: 3
  animation:
    rotate_deg_per_frame: [7, 31, 3]
