platform:
  clocks:
    zbt_mhz: -169.578
