ip:
  clipper:
    fifo_depth: 0
