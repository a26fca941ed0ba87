base: ../../../configs/default.yaml
grid:
  platform.clocks.sys_mhz: []
metrics: [frames_per_s]
