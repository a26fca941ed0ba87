# A sweep without a base config.
grid:
  platform.clocks.sys_mhz: [100, 200]
metrics: [frames_per_s]
