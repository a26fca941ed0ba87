scene:
  camera:
    near: 2
    far: 2
