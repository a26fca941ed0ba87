# The built-in cube (side 2, centred at the origin: 8 vertices, 12 edges),
# turned to show three faces. One frame: a golden-image scene.
scene:
  model: cube
  transform: {rotate_deg: [30, 45, 0], scale: 0.8}
  frames: 1
