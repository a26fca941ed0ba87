# Number format x scene at `reference` fidelity (frames do not depend on the
# fidelity): pixels differing from the same scene in double, and the float
# exceptions and saturated coordinates behind them. Each scene is a zip of
# the keys of configs/scenes/*.yaml (model paths relative to the base).
#   vp sweep configs/sweeps/number_format_scene.yaml
base: ../default.yaml
set:
  platform.fidelity: reference
  scene.frames: 1
zip:
  scene.model: [cube, models/teapot.obj, models/bunny.obj, sphere]
  scene.model_params.sphere.triangles: [2000, 2000, 2000, 70000]
  scene.transform.scale: [0.8, 0.1, 0.21, 1]
  scene.transform.translate: [[0, 0, 0], [0, 0, 0], [0, -0.95, 0], [0, 0, 0]]
  scene.transform.rotate_deg: [[30, 45, 0], [20, 0, 0], [0, 0, 0], [20, 0, 0]]
grid:
  platform.number_format: [float18, float32, double]
metrics:
  - pixels_differing
  - pixels_written
  - lines_drawn
  - lines_rejected
  - coordinates_saturated
  - float_exceptions.overflow
  - float_exceptions.underflow
  - float_exceptions.invalid
