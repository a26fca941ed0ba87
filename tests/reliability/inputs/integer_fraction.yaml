scene:
  frames: 2.5
