# Paper Fig. stress_hipbot: HiPBOT (h = 10) in the dynamic maze over the number of obstacles and
# the Brownian acceleration level, 30 seeds per cell.
name: stress_hipbot
base:
  env: maze
  maze: {dynamic: true}
  method: hipbot
  rollout: {horizon: 10}
grid:
  maze.obstacles: [10, 20, 30, 40]
  maze.obstacle_accel: [0.0, 50.0, 100.0, 200.0]
seeds: {first: 0, count: 30}
