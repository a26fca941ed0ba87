# The low-resolution Stanford bunny (1839 vertices, 3674 triangles, 5511
# unique edges), filling about two thirds of the 320 x 240 frame. One frame:
# a golden-image scene.
scene:
  model: ../models/bunny.obj
  transform: {translate: [0, -0.95, 0], scale: 0.21}
  frames: 1
