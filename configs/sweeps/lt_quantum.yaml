# The `lt` temporal-decoupling quantum from 10 ns to 100 us on the
# 70,000-triangle scene: wall time against timing error. The error is the
# frame time against the same point at `at` (set timing_reference: cycle to
# measure it against the cycle level instead); wall time is the median of 5.
#   vp sweep configs/sweeps/lt_quantum.yaml
base: ../scenes/sphere70k.yaml
set:
  platform.fidelity: lt
grid:
  platform.quantum_ns: [10, 100, 1000, 10000, 100000]
metrics:
  - timing_error_pct
  - wall_s
  - speed_ratio
  - sim_time_ns
  - cpu.syncs
  - frames_per_s
repeat: 5
timing_reference: at
