base: ../../../configs/default.yaml
grid:
  platform.clock.sys_mhz: [100, 200]
metrics: [frames_per_s]
