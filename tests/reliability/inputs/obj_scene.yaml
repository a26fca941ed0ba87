# The scene whose model the OBJ rows of docs/errors.md replace with --set
# scene.model=FILE (relative to this folder).
scene:
  model: missing.obj
