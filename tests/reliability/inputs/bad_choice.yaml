platform:
  fidelity: fast
