# Why h = 5 fails and h = 10 solves the box (papers/feasibility_2d.md point 3): a curl's
# rollout must reach the box's corner within the horizon. Box height x horizon x curl gain,
# HiPBOT, 30 seeds per cell.
name: reach_ablation
base:
  env: box
  method: hipbot
grid:
  box.height: [120.0, 160.0, 220.0]
  rollout.horizon: [5, 10, 15]
  box.experts.curl.gain: [20.0, 30.0]
seeds: {first: 0, count: 30}
