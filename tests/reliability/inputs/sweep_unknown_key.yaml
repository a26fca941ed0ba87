base: ../../../configs/default.yaml
grids:
  platform.clocks.sys_mhz: [100, 200]
metrics: [frames_per_s]
