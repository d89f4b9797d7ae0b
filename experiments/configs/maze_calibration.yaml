# Calibrating the maze's difficulty: static RMPflow success over the number and size of the
# obstacles, 100 seeds each. The paper's static RMPflow maze success is 73 %; the chosen default
# (run_defaults.yaml, maze:) is the setting closest to it (papers/hipbot/REPRODUCTION.md).
name: maze_calibration
base:
  env: maze
  method: rmpflow
grid:
  maze.obstacles: [8, 10, 12, 15]
  maze.max_radius: [15.0, 20.0]
seeds: {first: 0, count: 100}
