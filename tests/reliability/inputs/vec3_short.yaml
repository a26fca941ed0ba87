scene:
  camera:
    eye: [0, 0]
