platform:
  fidelty: at
