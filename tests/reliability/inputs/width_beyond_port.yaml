platform:
  resolution:
    width: 640
    height: 480
