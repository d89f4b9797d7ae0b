# Every key of a `hipbot run --config` file, at its default value (the test
# experiments_test/RunConfig.DefaultsFileMatchesTheCode keeps this file and the code in step).
# Units: px, s, px/s, px/s^2 (the Panda's section: m, s, m/s); experts in internal units of
# experts.length_unit px.
env: box                 # box | maze | panda | mema
dynamic: false           # moving obstacles (panda: as panda.dynamic_motion says)
obstacle_speed: 10.0     # px/s when dynamic (the paper's "10-pixel velocity level")
obstacle_accel: 0.0      # px/s^2 Brownian acceleration of obstacles when dynamic
method: hipbot           # a registered blender: rmpflow | hipbot | hipbi | nlopt_blackbox
solver: sinkhorn_unbalanced  # the OT solver of hipbot (hipbot solvers lists them)
seed: 7                  # world, noise and sampler seed
planner_time_limit_ms: .inf  # wall-time budget of each plan, every blender (then: best so far)

world:
  width: 500.0
  height: 500.0
  robot_radius: 10.0     # point robot's radius
  dt: 0.05               # control and simulation step
  max_steps: 500
  goal_tolerance: 25.0   # reached when the distance to the goal is at most this

box:                     # the box world
  width: 80.0
  height: 120.0
  start_offset: 170.0    # start: this far from the box centre, on a random side
  goal_offset: 135.0     # goal: this far on the other side
  lateral_jitter: 30.0   # start and goal y within this of the centre line
  travel: 20.0           # dynamic: the box moves up or down and bounces within centre +- this

maze:                    # the maze world
  obstacles: 10           # calibrated: static RMPflow succeeds in 76 % (paper 73 %), maze_calibration.yaml
  min_radius: 10.0
  max_radius: 20.0
  start_goal_distance: 300.0
  clear_radius: 40.0     # no obstacle this close to the start or the goal

panda:                   # the Panda box-to-box world (envs/panda/world.h); cost.horizon applies
  dt: 0.01
  max_steps: 2000
  goal_tolerance: 0.03   # TCP to target, m
  obstacles: 3           # sphere obstacles
  dynamic_motion: constant_velocity  # constant_velocity | mixed (every second one moves)
  obstacle_radius: 0.05
  obstacle_speed: 0.1    # m/s when moving (they bounce off the workspace bounds)
  cost:                  # the Panda's rollout cost (envs/panda/rollout.h)
    goal_weight: 100.0   # w_g per m of TCP distance
    collision_weight: 100.0
    collision_length: 0.02  # l, m
    rollout_dt: 0.05     # s per rollout step (h = 10 looks 0.5 s ahead)

mema:                    # the two-arm MEMA world (envs/mema/world.h); cost.horizon applies
  dt: 0.01
  max_steps: 1000        # the episode's length: tracking runs for all of it
  reference_offset_y: 0.16  # each reference circle's centre this far left / right of the middle
  reference_radius: 0.15
  reference_period: 5.0  # s per turn; the circles overlap and run in antiphase
  obstacle_radius: 0.06
  obstacle_speed: 0.1    # m/s, vertical, bouncing
  obstacle_travel: 0.2   # m about its centre height
  seed_jitter: 0.03      # m, seed-drawn offsets of the circles' and the obstacle's centres
  tracking_tolerance: 0.05  # success: no collision and both mean tracking errors within this
  combination: argmin    # argmin: (sum_j M_j)^+ sum_j f_j | paper_sum: sum_j M_j^+ f_j
  cost:
    tracking_weight: 100.0  # w_t per m
    collision_weight: 100.0
    collision_length: 0.02
    rollout_dt: 0.05

experts:                 # the planar experts
  length_unit: 25.0      # px per internal unit
  goal:                  # RMPflow's GoalAttractorUni
    w_u: 10.0
    w_l: 1.0
    sigma: 1.0
    alpha: 1.0
    gain: 4.0
    eta: 2.0
  damper:
    metric: 0.1
    gain: 1.0
  curl:                  # two opposing curl experts
    gain: 30.0
    damping: 2.0
    length: 1.0
  collision:             # RMPflow's CollisionAvoidance, one per obstacle
    epsilon: 0.2
    alpha: 0.00001
    eta: 0.0

cost:                    # the rollout cost matrix (paper eq. cost_matrix)
  horizon: 10
  goal_weight: 1.0       # w_g per px
  collision_weight: 100.0  # w_c
  collision_length: 20.0   # l, px
  policy: individual     # individual | emphasised
  emphasis: 10.0         # emphasised: factor on expert i's temperature
  threads: 1

hipbot:                  # the UOT blender
  reg: 3.0
  reg_m: 1.0
  expert_prior: 1.0
  agent_prior: 1.0
  normalisation: none    # none | subtract_min | divide_max

hipbi:                   # the CEM blender
  distribution: dirichlet  # dirichlet | lognormal
  population: 30
  elites: 6
  iterations: 3
  initial_spread: 0.05   # Dirichlet: 1 / concentration; lognormal: std of log beta
  spread_floor: 0.02
  warm_start_mix: 0.1    # each plan starts from the last mean moved this far towards uniform

blackbox:                # the NLopt black-box blender (method nlopt_blackbox)
  algorithm: bobyqa      # bobyqa | cobyla
  evaluations: 90        # blended_cost calls per plan (hipbi's 30 x 3)
  lower_log_beta: -7.0   # log beta in [lower_log_beta, 0]
  initial_step: 1.0      # NLopt's first step in log beta

episode:
  mode: sync             # sync | async-sim | async-real
  replan_every: 1
  real_time_factor: 1.0
  latency:               # async-sim
    model: measured      # measured | scaled | fixed
    factor: 1.0
    fixed_ms: 0.0
