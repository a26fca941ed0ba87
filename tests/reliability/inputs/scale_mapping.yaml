scene:
  transform:
    scale: {x: 1}
