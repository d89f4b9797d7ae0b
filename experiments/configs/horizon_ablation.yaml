# HiPBOT's horizon on the static box and maze, 30 seeds per cell.
name: horizon_ablation
base:
  method: hipbot
grid:
  env: [box, maze]
  rollout.horizon: [3, 5, 7, 10, 15, 20]
seeds: {first: 0, count: 30}
