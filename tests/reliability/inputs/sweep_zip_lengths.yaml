base: ../../../configs/default.yaml
zip:
  ip.clipper.fifo_depth: [4, 16]
  ip.clipper.almost_full: [2, 14, 15]
metrics: [frames_per_s]
