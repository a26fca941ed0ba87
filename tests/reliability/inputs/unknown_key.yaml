ip:
  clipper:
    pipelined: true
