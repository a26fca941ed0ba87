platform:
  clocks:
    sys_mhz: fast
