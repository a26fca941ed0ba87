ip:
  clipper:
    fifo_depth: 8
    almost_full: 9
