# Three objects in one frame, each with its own model, transform, colour and
# animation, and a camera moving along a path: the teapot and the bunny
# turning, the cube spinning and rising. The firmware draws the objects one
# after the other; before the second and third it waits for the pipeline to
# drain (STATUS.IDLE) and loads that object's world matrix (the accelerator
# has no in-band state), so the frame time includes two drains.
scene:
  objects:
    - model: ../models/teapot.obj
      transform: {translate: [0.9, -0.35, 0], rotate_deg: [20, 0, 0], scale: 0.07}
      color: [255, 200, 0]
      animation: {rotate_deg_per_frame: [0, 12, 0]}
    - model: ../models/bunny.obj
      transform: {translate: [-0.9, -1.0, 0], scale: 0.14}
      color: [120, 255, 120]
      animation: {rotate_deg_per_frame: [0, -8, 0]}
    - model: cube
      transform: {translate: [0, 0.85, -0.5], rotate_deg: [30, 45, 0], scale: 0.3}
      color: [120, 160, 255]
      animation: {rotate_deg_per_frame: [0, 20, 10], translate_per_frame: [0, 0.05, 0]}
  camera:
    path:
      - {frame: 0, eye: [0, 0.3, 4.2], target: [0, 0, 0]}
      - {frame: 3, eye: [1.2, 0.6, 3.9], target: [0, 0.1, 0]}
  background: [0, 0, 24]
  frames: 4
