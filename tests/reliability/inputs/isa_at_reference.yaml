platform:
  fidelity: reference
  cpu:
    isa: rv32
