scene:
  color: [255, 128, 256]
