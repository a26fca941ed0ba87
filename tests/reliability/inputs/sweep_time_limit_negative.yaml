base: ../../../configs/default.yaml
grid:
  platform.clocks.sys_mhz: [100, 200]
metrics: [frames_per_s]
time_limit_s: -5
