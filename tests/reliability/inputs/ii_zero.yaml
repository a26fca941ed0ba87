ip:
  rasterizer:
    ii_cycles: 0
