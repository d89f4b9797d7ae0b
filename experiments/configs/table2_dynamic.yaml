# Paper Table 2: dynamic box and maze at the 10 px/s velocity level, 100 seeds per row.
# S rows are synchronous. A rows run asynchronously on the simulated clock at the paper's
# planning rates (HiPBOT ~30 Hz: 33 ms per plan; HiPBI ~2 Hz: 500 ms per plan), since our planner
# is far faster than the paper's (BENCHMARKS.md). The maze is the calibrated dynamic maze of
# run_defaults.yaml (maze.across_path_fraction 0.7: maze_dynamic_calibration.yaml).
name: table2_dynamic
base:
  box: {dynamic: true, obstacle_speed: 10.0}
  maze: {dynamic: true, obstacle_speed: 10.0}
variants:
  - {method: rmpflow}
  - {method: hipbi, rollout: {horizon: 25}}
  - {method: hipbi, rollout: {horizon: 50}}
  - {method: hipbi, rollout: {horizon: 75}}
  - {method: hipbot, rollout: {horizon: 5}}
  - {method: hipbot, rollout: {horizon: 10}}
  - {method: hipbot, rollout: {horizon: 15}}
  - {method: hipbi, rollout: {horizon: 25}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 500}}}
  - {method: hipbi, rollout: {horizon: 50}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 500}}}
  - {method: hipbi, rollout: {horizon: 75}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 500}}}
  - {method: hipbot, rollout: {horizon: 5}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 33}}}
  - {method: hipbot, rollout: {horizon: 10}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 33}}}
  - {method: hipbot, rollout: {horizon: 15}, episode: {mode: async-sim, latency: {model: fixed, fixed_ms: 33}}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 100}
