platform:
  resolution:
    width: 640
    height: 480
  ports:
    x_bits: 10
    y_bits: 9
