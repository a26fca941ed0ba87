# gfx3d-vp default platform config: every key, at its default value (the
# thesis's microarchitecture), with a one-line description. Any key can be
# changed on the command line: vp run configs/default.yaml --set platform.fidelity=at
#
# Only two things differ from the built-in defaults: platform.fidelity is lt
# (the built-in default is reference, where no firmware runs), so the main
# job runs the example firmware on the platform; and the scene (built-in:
# model cube, no transform, frames 1) draws configs/models/bunny.obj, scaled
# and moved to fill about two thirds of the 320 x 240 frame.

# The platform: how it is simulated, its clocks, the frame and the bus.
platform:
  fidelity: lt  # how time is modelled: reference, lt, at, cycle (docs/design.md)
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
  max_sim_time_ms: 1000  # a run that reaches this simulated time is stopped (a hung firmware); 0 = no limit
  cycle_skip_idle: true  # cycle: skip edges where nothing can change (exact; false evaluates every edge)
  resolution:
    width: 320  # frame width in pixels (<= 2^ports.x_bits)
    height: 240  # frame height in pixels (<= 2^ports.y_bits)
  ports:
    x_bits: 9  # width of the rasterizer's x port (thesis: 9 bits)
    y_bits: 8  # width of the rasterizer's y port (thesis: 8 bits)
  elaborate: scene  # scene: only the units the scene uses; minimal: no clipper either where none is needed; all (same frames)
  register_base: 0x80000000  # bus address of the register bank
  cpu:
    bus_cycles_per_access: 2  # CPU clock cycles per bus access
    isa: host  # the processor of the example firmware: host code, or rv32 (the instruction-set simulator)
    firmware: example  # example (draws the scene, on platform.cpu.isa), or an RV32 ELF or host .so relative to this config
    cpi: 1  # rv32: clock cycles per instruction, bus accesses aside
    memory_base: 0x0  # rv32: local memory (code, data, stack) at this address
    memory_bytes: 65536  # rv32: size of the local memory
    scene_base: 0x10000000  # rv32: where the scene image is placed (gfx3d_scene())

# Per-stage timing: the thesis's microarchitecture.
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
  model: models/bunny.obj  # cube, grid, sphere, none, or an OBJ file relative to this config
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
    projection: perspective  # perspective (thesis Table 3.2 volume) or parallel (Table 3.1; no divide by w)
  color: [255, 255, 255]  # line colour [r, g, b], 0-255
  background: [0, 0, 0]  # background colour [r, g, b], 0-255
  frames: 2  # frames to draw
  animation:
    rotate_deg_per_frame: [0, 5, 0]  # frame k adds k * this to rotate_deg
    translate_per_frame: [0, 0, 0]  # frame k adds k * this to translate
  primitive: line_list  # line_list: two vertices an edge; line_strip: strips through the edges, one vertex a line
  lines_2d: []  # 2D lines [[x0, y0, x1, y1], ...] in pixels, drawn in 2D mode
  color_2d: [255, 255, 255]  # colour of the 2D lines [r, g, b], 0-255
