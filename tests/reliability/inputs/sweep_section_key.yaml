base: ../../../configs/default.yaml
grid:
  platform.clocks: [100, 200]
metrics: [frames_per_s]
