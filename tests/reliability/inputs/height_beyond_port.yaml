platform:
  resolution:
    height: 257
