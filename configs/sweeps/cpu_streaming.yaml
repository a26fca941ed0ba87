# CPU bus cycles per register access x the clipper pipelined or not, on the
# bunny at `at`: when the CPU's streaming of vertices (four 32-bit writes
# each, line list), not the pipeline, bounds throughput. The line-strip
# mode of the register bank (CONTROL.LINE_STRIP, fewer vertices per line)
# has no config key yet and the scene firmware does not use it, so this
# sweep varies the bus cost only.
#   vp sweep configs/sweeps/cpu_streaming.yaml
base: ../scenes/bunny.yaml
set:
  platform.fidelity: at
grid:
  platform.cpu.bus_cycles_per_access: [1, 2, 3, 4, 6, 8, 16]
  ip.clipper.ii_cycles: [1, 30]
metrics:
  - frames_per_s
  - vertices_per_s
  - bounding_stage
  - bounding_stage_busy_pct
  - cpu.writes
  - stages.input.stall_in_cycles
  - sim_time_ns
