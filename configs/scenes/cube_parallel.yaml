# The cube of cube.yaml in a parallel (orthographic) projection: the view box
# is the frustum's cross-section at the target, the clip volume the canonical
# parallel one (thesis Table 3.1), and no projection unit is elaborated (the
# projection is the identity, with no divide by w). Two frames, turning.
scene:
  model: cube
  transform: {rotate_deg: [30, 45, 0], scale: 0.8}
  camera: {projection: parallel}
  frames: 2
  animation: {rotate_deg_per_frame: [0, 15, 0]}
