# The processor against the pipeline, with the real firmware's instructions:
# the example firmware's RV32 build on the instruction-set simulator, on the
# bunny at `at`, across the CPU clock x cycles per instruction. Where the
# CPU's cycles (instructions x CPI plus its register accesses) exceed the
# clipper's busy time, the processor, not the pipeline, bounds the frame
# (bounding_stage = cpu). docs/sweeps.md, sweep 6, discusses it.
#   vp sweep configs/sweeps/cpu_iss.yaml
base: ../scenes/bunny.yaml
set:
  platform.fidelity: at
  platform.cpu.isa: rv32
grid:
  platform.clocks.cpu_mhz: [50, 100, 200, 300, 400, 800]
  platform.cpu.cpi: [1, 1.5, 2, 4]
metrics:
  - frames_per_s
  - bounding_stage
  - bounding_stage_busy_pct
  - cpu.instructions
  - cpu.cycles
  - cpu.bus_wait_ns
  - stages.clipper.busy_cycles
  - sim_time_ns
