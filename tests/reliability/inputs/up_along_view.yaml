scene:
  camera:
    up: [0, 0, -2]
