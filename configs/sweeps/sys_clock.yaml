# The sys clock from 50 to 200 MHz on the 70,000-triangle scene at `at`:
# frames/s against the 60 Hz display (the thesis's top runs at 169.578 MHz;
# the ZBT and CPU clocks stay where they are).
#   vp sweep configs/sweeps/sys_clock.yaml
base: ../scenes/sphere70k.yaml
set:
  platform.fidelity: at
grid:
  platform.clocks.sys_mhz: [50, 75, 100, 125, 150, 169.578, 200]
metrics:
  - frames_per_s
  - vertices_per_s
  - lines_per_s
  - pixels_per_s
  - bounding_stage
  - bounding_stage_busy_pct
  - sim_time_ns
