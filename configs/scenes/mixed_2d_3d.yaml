# 2D and 3D in one frame: the teapot and a cube in 3D, then a frame of 2D
# lines drawn over them in the accelerator's 2D mode. The firmware draws the
# objects, waits for the pipeline to drain (STATUS.IDLE) and switches
# CONTROL to MODE_2D inside the frame (accepted only when drained), then
# streams the 2D lines; the next frame starts in 3D mode again.
scene:
  objects:
    - model: ../models/teapot.obj
      transform: {translate: [0, -0.3, 0], rotate_deg: [20, 0, 0], scale: 0.09}
      color: [255, 200, 0]
      animation: {rotate_deg_per_frame: [0, 15, 0]}
    - model: cube
      transform: {translate: [0, 1.0, -1], rotate_deg: [30, 45, 0], scale: 0.3}
      color: [120, 160, 255]
      animation: {rotate_deg_per_frame: [0, 20, 0]}
  color_2d: [255, 0, 255]
  lines_2d:
    - [4, 4, 315, 4]
    - [315, 4, 315, 235]
    - [315, 235, 4, 235]
    - [4, 235, 4, 4]
    - [0, 0, 319, 239]
    - [-20, 250, 340, -10]
  background: [0, 0, 24]
  frames: 2
