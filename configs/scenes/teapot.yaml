# The Utah teapot (992 triangles, 1520 unique edges once the seam duplicates
# are merged), tilted 20 degrees towards the camera, turning about y.
scene:
  model: ../models/teapot.obj
  transform: {rotate_deg: [20, 0, 0], scale: 0.1}
  frames: 2
  animation: {rotate_deg_per_frame: [0, 10, 0]}
