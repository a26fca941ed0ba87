platform:
  fidelity: at
  fidelity: lt
