base: ../../../configs/default.yaml
grid:
  platform.clocks.sys_mhz: [100, 0]
metrics: [frames_per_s]
