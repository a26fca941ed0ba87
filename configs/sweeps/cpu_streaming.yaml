# Line list against line strip x CPU bus cycles per register access x the
# clipper pipelined or not, on the bunny at `at`: when the CPU's streaming of
# vertices (four 32-bit writes each), not the pipeline, bounds throughput.
# A line list sends two vertices an edge; a line strip (scene.primitive:
# line_strip, strips through the edge graph, a STRIP_RESTART write between
# strips) one per edge plus one a strip.
#   vp sweep configs/sweeps/cpu_streaming.yaml
base: ../scenes/bunny.yaml
set:
  platform.fidelity: at
grid:
  scene.primitive: [line_list, line_strip]
  platform.cpu.bus_cycles_per_access: [1, 2, 3, 4, 6, 8, 16]
  ip.clipper.ii_cycles: [1, 30]
metrics:
  - frames_per_s
  - vertices_per_s
  - lines_per_s
  - vertices_in
  - bounding_stage
  - bounding_stage_busy_pct
  - cpu.writes
  - stages.input.stall_in_cycles
  - sim_time_ns
