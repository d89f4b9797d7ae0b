# Paper Fig. stress_method: the dynamic maze, the three methods, over obstacle velocity and
# Brownian acceleration levels, 30 seeds per cell.
name: stress_methods
base:
  env: maze
  maze: {dynamic: true}
variants:
  - {method: rmpflow}
  - {method: hipbi, rollout: {horizon: 50}}
  - {method: hipbot, rollout: {horizon: 10}}
grid:
  maze.obstacle_speed: [10.0, 20.0, 40.0]
  maze.obstacle_accel: [0.0, 20.0, 50.0, 100.0]
seeds: {first: 0, count: 30}
