platform:
  ports:
    x_bits: 8
