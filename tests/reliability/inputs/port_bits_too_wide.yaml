platform:
  ports:
    y_bits: 17
