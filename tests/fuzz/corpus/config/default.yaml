# gfx3d-vp default platform config: every key, at its default value (the
# thesis's microarchitecture), with a one-line description. Any key can be
# changed on the command line: vp run configs/default.yaml --set platform.fidelity=at
#
# Only the scene differs from the built-in defaults (model: cube, no
# transform, frames: 1): it draws configs/models/bunny.obj, scaled and
# moved to fill about two thirds of the 320 x 240 frame.

# The platform: how it is simulated, its clocks, the frame and the bus.
platform:
  fidelity: reference  # how time is modelled (docs/design.md)
  number_format: float18  # arithmetic of the pipeline
  clocks:
    sys_mhz: 169.578  # sys_clk: the top module (5.897 ns)
    zbt_mhz: 169.578  # zbt_clk: the ZBT SRAM and its controller
    vga_mhz: 25.175  # vga_clk: the DVI pixel clock (640 x 480 at 60 Hz)
    cpu_mhz: 100  # the MicroBlaze and its bus
    matrix_mhz: 309  # clock: matrix -- the matrix transformation units alone (thesis: 309 MHz)
    clipper_mhz: 176  # clock: clipper -- the clipper alone (thesis: 176 MHz)
    raster_mhz: 170  # clock: raster -- the rasterizer alone (thesis: 170 MHz)
  quantum_ns: 1000  # lt: temporal-decoupling quantum of the CPU
  resolution:
    width: 320  # frame width in pixels
    height: 240  # frame height in pixels
  register_base: 0x80000000  # bus address of the register bank
  cpu:
    bus_cycles_per_access: 2  # CPU clock cycles per bus access

# Per-stage timing (docs/design.md): the thesis's microarchitecture.
# A matrix transformation unit (world, view, projection, screen) is an input
# FIFO and a multiplier: 23 + 3 = 26 cycles, plus 16 for the optional divide
# by w; the clipper 30; the rasterizer 10 cycles of set-up, then one pixel a
# cycle. Not pipelined (ii = latency), as the thesis's throughput figures assume.
ip:
  input:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 1  # cycles from an item in to its result out
    ii_cycles: 1  # initiation interval: 1 = pipelined, = latency = not
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  world:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 26  # cycles from an item in to its result out
    ii_cycles: 26  # initiation interval: 1 = pipelined, = latency = not
    divide_latency_cycles: 16  # normalisation x/w, y/w, z/w (the VHDL LATENCY generic)
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  view:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 26  # cycles from an item in to its result out
    ii_cycles: 26  # initiation interval: 1 = pipelined, = latency = not
    divide_latency_cycles: 16  # normalisation x/w, y/w, z/w (the VHDL LATENCY generic)
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  clipper:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 30  # cycles from an item in to its result out
    ii_cycles: 30  # initiation interval: 1 = pipelined, = latency = not
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  projection:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 26  # cycles from an item in to its result out
    ii_cycles: 26  # initiation interval: 1 = pipelined, = latency = not
    divide_latency_cycles: 16  # normalisation x/w, y/w, z/w (the VHDL LATENCY generic)
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  screen:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 26  # cycles from an item in to its result out
    ii_cycles: 26  # initiation interval: 1 = pipelined, = latency = not
    divide_latency_cycles: 16  # normalisation x/w, y/w, z/w (the VHDL LATENCY generic)
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  float_to_int:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 1  # cycles from an item in to its result out
    ii_cycles: 1  # initiation interval: 1 = pipelined, = latency = not
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  rasterizer:
    clock: sys  # clock domain (platform.clocks.<name>_mhz)
    latency_cycles: 10  # cycles from an item in to its result out
    ii_cycles: 10  # initiation interval: 1 = pipelined, = latency = not
    cycles_per_pixel: 1  # cycles per pixel after the set-up
    fifo_depth: 16  # entries in the stage's input FIFO
    almost_full: 14  # FIFO level that drops pix_ready (<= fifo_depth)
  zbt:
    words: 262144  # ZBT SRAM size in 36-bit words

# The DVI display controller and its frame capture.
display:
  mode: frame  # frame: capture each frame; timed: scan out at pixel timing; off
  double_buffer: true  # draw into one buffer while the other is shown

# What the firmware draws: the low-resolution Stanford bunny, turning slowly.
scene:
  model: models/bunny.obj  # cube, grid, sphere, or an OBJ file relative to this config
  model_params:
    sphere:
      triangles: 2000  # triangles of the built-in UV sphere (exact when even)
    grid:
      cells: 10  # cells per side of the built-in grid
  transform:
    translate: [0, -0.95, 0]  # [x, y, z], applied last
    rotate_deg: [0, 0, 0]  # [x, y, z] degrees: Rz * Ry * Rx, right-handed
    scale: 0.21  # a number, or [x, y, z]; applied first
  camera:
    eye: [0, 0, 4]  # camera position (right-handed world space)
    target: [0, 0, 0]  # the point the camera looks at
    up: [0, 1, 0]  # up direction (not along eye -> target)
    fov_y_deg: 45  # vertical field of view, as gluPerspective
    near: 1  # near plane distance (> 0)
    far: 10  # far plane distance (> near)
  color: [255, 255, 255]  # line colour [r, g, b], 0-255
  background: [0, 0, 0]  # background colour [r, g, b], 0-255
  frames: 2  # frames to draw
  animation:
    rotate_deg_per_frame: [0, 5, 0]  # frame k adds k * this to rotate_deg
