base: ../../../configs/default.yaml
set:
  platform.clocks.sys_mhz: 100
grid:
  platform.clocks.sys_mhz: [100, 200]
metrics: [frames_per_s]
