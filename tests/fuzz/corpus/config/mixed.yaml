platform:
  fidelity: at
  clocks: {sys_mhz: 100, zbt_mhz: 0x10}
  resolution: [320, 240]
ip:
  clipper: {ii_cycles: 1, fifo_depth: 4, almost_full: 3}
scene:
  model: grid
  model_params: {grid: {cells: 3}}
  transform: {scale: [1, 2, 3], rotate_deg: [0, 45, 0]}
  color: [255, 0, 0]
