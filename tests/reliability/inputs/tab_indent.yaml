platform:
  fidelity: at
scene:
	frames: 2
