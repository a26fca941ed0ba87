scene:
  model:
