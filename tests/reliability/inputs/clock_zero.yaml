platform:
  clocks:
    sys_mhz: 0
