scene:
  camera:
    eye: [0, up, 4]
