platform:
  fidelity: [at
