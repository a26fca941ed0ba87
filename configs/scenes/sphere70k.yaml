# 70,000 triangles, the size of the Stanford bunny in the thesis's related
# work (a Virtex-5 pipeline at 35 MHz drawing it at 30 frames/s): the built-in
# UV sphere of radius 1 with 280 slices and 126 stacks, 35,002 vertices and
# 105,000 unique edges.
scene:
  model: sphere
  model_params: {sphere: {triangles: 70000}}
  transform: {rotate_deg: [20, 0, 0]}
  frames: 1
