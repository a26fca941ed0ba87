platform:
  fidelity: [at
scene:
  frames: 1
