# The clipper pipelined (initiation interval 1) or not (30, the thesis's
# unit) x the depth of every stage's input FIFO, on the bunny at `at`:
# where the bottleneck moves. almost_full is depth - 2 as in the thesis
# (14 of 16), at least 1; at `at` a producer stops at almost_full.
#   vp sweep configs/sweeps/clipper_pipelining.yaml
base: ../scenes/bunny.yaml
set:
  platform.fidelity: at
zip:
  ip.*.fifo_depth: [2, 4, 16, 64]
  ip.*.almost_full: [1, 2, 14, 62]
grid:
  ip.clipper.ii_cycles: [1, 30]
metrics:
  - frames_per_s
  - vertices_per_s
  - bounding_stage
  - bounding_stage_busy_pct
  - stages.clipper.busy_cycles
  - stages.world.busy_cycles
  - stages.view.stall_out_cycles
  - stages.clipper.stall_out_cycles
  - stages.float_to_int.stall_out_cycles
  - sim_time_ns
