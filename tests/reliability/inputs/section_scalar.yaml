platform:
  clocks: 100
