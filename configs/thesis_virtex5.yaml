# The thesis's Virtex-5 (XC5VLX110T-1, ISE 13.1) implementation, each unit at
# the clock it reached alone (thesis sections 5.1-5.5): the matrix
# transformation units at 309 MHz, the clipper at 176 MHz, the rasterizer at
# 170 MHz; the rest of the top module at 169.578 MHz. `vp reproduce-thesis`
# feeds each unit alone at its own clock and compares with the
# thesis's figures: 309/23 = 13.43 M vertices/s (multiplier), 309/26 = 11.88 M
# (transformation unit), 176/30 = 5.87 M (clipper), 170/10 = 17 M lines/s
# (rasterizer).
#
# The timings are spelled out (they equal the defaults of configs/default.yaml)
# so that this file keeps meaning the thesis if the defaults change.

platform:
  clocks:
    sys_mhz: 169.578   # top module: 5.897 ns
    zbt_mhz: 169.578
    vga_mhz: 25.175    # 640 x 480 at 60 Hz
    matrix_mhz: 309    # matrix transformation unit alone
    clipper_mhz: 176   # clipper alone
    raster_mhz: 170    # rasterizer alone
  resolution: {width: 320, height: 240}

ip:
  input:      {clock: sys, latency_cycles: 1, ii_cycles: 1}
  world:      {clock: matrix, latency_cycles: 26, ii_cycles: 26, divide_latency_cycles: 16}
  view:       {clock: matrix, latency_cycles: 26, ii_cycles: 26, divide_latency_cycles: 16}
  clipper:    {clock: clipper, latency_cycles: 30, ii_cycles: 30}
  projection: {clock: matrix, latency_cycles: 26, ii_cycles: 26, divide_latency_cycles: 16}
  screen:     {clock: matrix, latency_cycles: 26, ii_cycles: 26, divide_latency_cycles: 16}
  float_to_int: {clock: sys, latency_cycles: 1, ii_cycles: 1}
  rasterizer: {clock: raster, latency_cycles: 10, ii_cycles: 10, cycles_per_pixel: 1}

scene:
  model: models/bunny.obj
  transform: {translate: [0, -0.95, 0], scale: 0.21}
  frames: 2
  animation: {rotate_deg_per_frame: [0, 5, 0]}
