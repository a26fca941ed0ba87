platform:
  quantum_ns: .inf
