scene:
  frames: 0
