scene:
  camera:
    near: 0
