# The Panda box-to-box task (paper section 4.2 and its Panda figure): static and moving
# (constant-velocity, bouncing) sphere obstacles, 1 to 5 of them, 70 seeds per cell.
# A rows run asynchronously on the simulated clock at the paper's planning rates (HiPBOT 6.4 Hz:
# 156 ms per plan; HiPBI 3.5 s per plan), S rows synchronously (a plan every 10 ms step, which
# our HiPBOT affords: BENCHMARKS.md). HiPBI is not run synchronously here: at h = 50 one plan
# takes ~0.2 s on this machine, 2000 plans per episode (BENCHMARKS.md).
name: panda_obstacles
base:
  env: panda
variants:
  - {method: rmpflow}
  - {method: hipbot, rollout: {horizon: 10}}
  - {method: hipbot, rollout: {horizon: 10}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 156}}}
  - {method: hipbi, rollout: {horizon: 50}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 3500}}}
grid:
  panda.dynamic: [false, true]
  panda.obstacles: [1, 2, 3, 4, 5]
seeds: {first: 0, count: 70}
