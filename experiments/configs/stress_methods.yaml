# Paper Fig. stress_method: the dynamic maze, the three methods, over obstacle velocity and
# Brownian acceleration levels, 30 seeds per cell.
name: stress_methods
base:
  env: maze
  dynamic: true
variants:
  - {method: rmpflow}
  - {method: hipbi, cost: {horizon: 50}}
  - {method: hipbot, cost: {horizon: 10}}
grid:
  obstacle_speed: [10.0, 20.0, 40.0]
  obstacle_accel: [0.0, 20.0, 50.0, 100.0]
seeds: {first: 0, count: 30}
