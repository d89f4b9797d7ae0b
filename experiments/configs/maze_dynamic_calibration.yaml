# Calibrating the dynamic maze's difficulty (Table 2): RMPflow on seeds 0-99 with the obstacles
# at the paper's 10 px/s, over how many of them head across the robot's path and how many there
# are. The paper's dynamic RMPflow maze: SUC 77 %, SAFE 89 %. With random headings (the static
# calibration's 10 obstacles) RMPflow succeeded in 95 % with SAFE 100 %: too easy to compare
# methods on. The chosen setting is in table2_dynamic.yaml (papers/hipbot/REPRODUCTION.md).
name: maze_dynamic_calibration
base:
  env: maze
  method: rmpflow
  maze: {dynamic: true, obstacle_speed: 10.0}
grid:
  maze.across_path_fraction: [0.0, 0.5, 1.0]
  maze.obstacles: [10, 12, 15]
seeds: {first: 0, count: 100}
