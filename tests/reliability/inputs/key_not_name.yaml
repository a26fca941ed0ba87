scene:
  ? [a, b]
  : 1
