# Every key of a `hipbot run --config` file at its default: `hipbot config --defaults` prints
# this (experiments/configs/run_defaults.yaml is its output; a test keeps them equal). Each
# key's range follows its meaning. Worlds and blenders have one section each, named after them.
env: box                            # the world (hipbot worlds); a registered world
method: hipbot                      # the blender (hipbot blenders); a registered blender
seed: 7                             # world, noise and sampler seed; [0, 9223372036854775807]
planner_time_limit_ms: .inf         # wall-time budget of each plan, rollouts included (then: best so far, or the beta in force); (0, inf]
rollout:
  horizon: 10                       # h, rollout steps of the planning problem (blenders that plan); [1, 100000]

episode:                            # the controller loop, every world
  mode: sync                        # sync: the world waits for each plan; async-sim: it runs on during a plan's latency; async-real: planner thread against the wall clock; sync | async-sim | async-real
  replan_every: 1                   # steps between plans; [1, 100000]
  real_time_factor: 1.0             # async-real: the world runs this many times faster than real time; (0, 1e+06]
  latency:
    model: measured                 # async-sim: a plan's latency is the measured time, scaled by factor, or fixed_ms; measured | scaled | fixed
    factor: 1.0                     # scaled: measured time times this; (0, 1e+06]
    fixed_ms: 0.0                   # fixed: this many ms per plan; [0, 1e+07]

box:                                # world: planar point robot past one box obstacle (static or moving) (lengths in px)
  dynamic: false                    # the box moves up or down and bounces
  obstacle_speed: 10.0              # px/s when dynamic; [0, 10000]
  width: 80.0                       # the box, px; (0, 100000]
  height: 120.0                     # px; (0, 100000]
  start_offset: 170.0               # start: this far from the box centre, on a random side, px; [0, 100000]
  goal_offset: 135.0                # goal: this far on the other side, px; [0, 100000]
  lateral_jitter: 30.0              # start and goal y within this of the centre line, px; [0, 100000]
  travel: 20.0                      # dynamic: the box bounces within centre +- this, px; [0, 100000]
  world:
    width: 500.0                    # px; (0, 100000]
    height: 500.0                   # px; (0, 100000]
    robot_radius: 10.0              # the point robot's radius, px; [0, 10000]
    dt: 0.05                        # control and simulation step, s; (0, 1]
    max_steps: 500                  # the episode's step limit; [1, 10000000]
    goal_tolerance: 25.0            # reached when the distance to the goal is at most this, px; [0, 100000]
  experts:
    length_unit: 25.0               # px per internal unit of the experts; (0, 10000]
    goal:
      w_u: 10.0                     # RMPflow's GoalAttractorUni: metric far; (0, 1e+06]
      w_l: 1.0                      # metric near; (0, 1e+06]
      sigma: 1.0                    # metric length scale; (0, 1e+06]
      alpha: 1.0            ®       # softmax sharpness; (0, 1e+06]
      gain: 4.0                     # attraction gain; [0, 1e+06]
      eta: 2.0                      # damping; [0, 1e+06]
    damper:
      metric: 0.1                   # the damper's metric; (0, 1e+06]
      gain: 1.0                     # the damper's gain; [0, 1e+06]
    curl:
      gain: 30.0                    # two opposing curl experts: gain, u/s^2; [0, 1e+06]
      damping: 2.0                  # their damping; [0, 1e+06]
      length: 1.0                   # their tanh length; (0, 1e+06]
    collision:
      epsilon: 0.2                  # RMPflow's CollisionAvoidance, one per obstacle; (0, 1e+06]
      alpha: 1e-05                  # its gain; [0, 1e+06]
      eta: 0.0                      # its damping; [0, 1e+06]
  cost:
    goal_weight: 1.0                # w_g per px (paper eq. cost_matrix); [0, 1e+06]
    collision_weight: 100.0         # w_c; [0, 1e+06]
    collision_length: 20.0          # l, px; (0, 1e+06]
    policy: individual              # individual: expert i alone; emphasised: the blend with expert i's temperature x emphasis; individual | emphasised
    emphasis: 10.0                  # emphasised: the factor on expert i's temperature; (0, 1e+06]
    threads: 1                      # rollout threads; [1, 256]

corridor:                           # world: a point on a line, an attractor and a brake (the example world) (lengths in m)
  goal: 1.0                         # the goal on the line, m; [-1000, 1000]
  gain: 4.0                         # the attractor's gain, 1/s^2; (0, 1000]
  damping: 4.0                      # both experts' damping, 1/s; (0, 1000]
  dt: 0.05                          # control and simulation step, s; (0, 1]
  max_steps: 200                    # the episode's step limit; [1, 1000000]
  tolerance: 0.01                   # reached within this, m; (0, 1000]

maze:                               # world: planar point robot through random circle obstacles (static or moving) (lengths in px)
  dynamic: false                    # the obstacles move
  obstacle_speed: 10.0              # px/s when dynamic, each obstacle a random direction; [0, 10000]
  obstacle_accel: 0.0               # px/s^2 Brownian acceleration of the obstacles when dynamic; [0, 100000]
  obstacles: 10                     # circle obstacles (calibrated: static RMPflow succeeds in 76 %, paper 73 %); [0, 1000]
  min_radius: 10.0                  # px; (0, 10000]
  max_radius: 20.0                  # px; (0, 10000]
  start_goal_distance: 300.0        # px; (0, 100000]
  clear_radius: 40.0                # no obstacle this close to the start or the goal, px; [0, 100000]
  world:
    width: 500.0                    # px; (0, 100000]
    height: 500.0                   # px; (0, 100000]
    robot_radius: 10.0              # the point robot's radius, px; [0, 10000]
    dt: 0.05                        # control and simulation step, s; (0, 1]
    max_steps: 500                  # the episode's step limit; [1, 10000000]
    goal_tolerance: 25.0            # reached when the distance to the goal is at most this, px; [0, 100000]
  experts:
    length_unit: 25.0               # px per internal unit of the experts; (0, 10000]
    goal:
      w_u: 10.0                     # RMPflow's GoalAttractorUni: metric far; (0, 1e+06]
      w_l: 1.0                      # metric near; (0, 1e+06]
      sigma: 1.0                    # metric length scale; (0, 1e+06]
      alpha: 1.0                    # softmax sharpness; (0, 1e+06]
      gain: 4.0                     # attraction gain; [0, 1e+06]
      eta: 2.0                      # damping; [0, 1e+06]
    damper:
      metric: 0.1                   # the damper's metric; (0, 1e+06]
      gain: 1.0                     # the damper's gain; [0, 1e+06]
    curl:
      gain: 30.0                    # two opposing curl experts: gain, u/s^2; [0, 1e+06]
      damping: 2.0                  # their damping; [0, 1e+06]
      length: 1.0                   # their tanh length; (0, 1e+06]
    collision:
      epsilon: 0.2                  # RMPflow's CollisionAvoidance, one per obstacle; (0, 1e+06]
      alpha: 1e-05                  # its gain; [0, 1e+06]
      eta: 0.0                      # its damping; [0, 1e+06]
  cost:
    goal_weight: 1.0                # w_g per px (paper eq. cost_matrix); [0, 1e+06]
    collision_weight: 100.0         # w_c; [0, 1e+06]
    collision_length: 20.0          # l, px; (0, 1e+06]
    policy: individual              # individual: expert i alone; emphasised: the blend with expert i's temperature x emphasis; individual(| emphasised
    emphasis: 10.0                  # emphasised: the factor on expert i's temperature; (0, 1e+06]
    threads: 1                      # rollout threads; [1, 256]

mema:                               # world: two Panda arms on a torso lift tracking antiphase circles past a moving obstacle (lengths in m)
  dt: 0.01                          # control and simulation step, s; (0, 1]
  max_steps: 1000                   # the episode's length: tracking runs for all of it; [1, 10000000]
  reference_offset_y: 0.16          # each reference circle's centre this far left / right of the middle, m; [0, 10]
  reference_radius: 0.15            # m; (0, 10]
  reference_period: 5.0             # s per turn; the circles overlap and run in antiphase; (0, 10000]
  obstacle_radius: 0.06             # m; (0, 1]
  obstacle_speed: 0.1               # m/s, vertical, bouncing; [0, 10]
  obstacle_travel: 0.2              # m about its centre height; [0, 10]
  seed_jitter: 0.03                 # m, seed-drawn offsets of the circles' and the obstacle's centres; [0, 1]
  tracking_tolerance: 0.05          # success: no collision and both mean tracking errors within this, m; (0, 10]
  combination: argmin               # argmin: (sum_j M_j)^+ sum_j f_j; paper_sum: sum_j M_j^+ f_j; argmin | paper_sum
  cost:
    tracking_weight: 100.0          # w_t per m; [0, 1e+06]
    collision_weight: 100.0         # w_c; [0, 1e+06]
    collision_length: 0.02          # l, m; (0, 10]
    rollout_dt: 0.05                # s per rollout step; (0, 1]
    threads: 1                      # rollout threads; [1, 256]

panda:                              # world: 7-DoF Panda, box to box among sphere obstacles (static or moving) (lengths in m)
  dynamic: false                    # the obstacles move as dynamic_motion says
  dynamic_motion: constant_velocity # constant_velocity (bouncing off the workspace bounds) or mixed (every second one moves); constant_velocity | mixed
  dt: 0.01                          # control and simulation step, s; (0, 1]
  max_steps: 2000                   # the episode's step limit; [1, 10000000]
  goal_tolerance: 0.03              # TCP to target, m; (0, 10]
  obstacles: 3                      # sphere obstacles; [0, 50]
  obstacle_radius: 0.05             # m; (0, 10]
  obstacle_speed: 0.1               # m/s when moving; [0, 10]
  cost:
    goal_weight: 100.0              # w_g per m of TCP distance; [0, 1e+06]
    collision_weight: 100.0         # w_c; [0, 1e+06]
    collision_length: 0.02          # l, m; (0, 10]
    rollout_dt: 0.05                # s per rollout step (h = 10 looks 0.5 s ahead); (0, 1]
    threads: 1                      # rollout threads; [1, 256]
  experts:
    goal:
      gain: 4.0                     # the target attractor's gain; [0, 1e+06]
      w_u: 10.0                     # its metric far from the target; (0, 1e+06]
    collision:
      epsilon: 0.2                  # collision avoidance (obstacles, floor, walls, self); (0, 1e+06]
      alpha: 1e-05                  # its gain; [0, 1e+06]
      eta: 0.0                      # its damping; [0, 1e+06]
    curl:
      gain: 20.0                    # the four TCP curl experts' gain; [0, 1e+06]
    collision_cutoff: 0.3           # sphere pairs farther apart than this (m) are left out of the collision experts; (0, 10]

hipbi:                              # blender: HiPBI: cross-entropy search over beta on the blended rollout cost
  distribution: dirichlet           # the sampling distribution of beta; dirichlet | lognormal
  population: 30                    # samples per CEM round; [1, 100000]
  elites: 6                         # samples refitted per round; [1, 100000]
  iterations: 3                     # CEM rounds per plan; [1, 10000]
  initial_spread: 0.05              # Dirichlet: 1 / concentration; lognormal: std of log beta; [0, 1000]
  spread_floor: 0.02                # lower bound of the refitted spread; [0, 1000]
  warm_start_mix: 0.1               # each plan starts from the last mean moved this far towards uniform; [0, 1]

hipbot:                             # blender: HiPBOT: beta = the entropic unbalanced OT plan of the rollout cost matrix
  solver: sinkhorn_unbalanced       # the OT solver (hipbot solvers lists them); a registered solver
  reg: 3.0                          # lambda, the entropic regularisation, in cost units; (0, 1e+06]
  reg_m: 1.0                        # lambda_KL, the marginal relaxation (.inf: balanced); (0, inf]
  expert_prior: 1.0                 # every entry of a; (0, 1e+06]
  agent_prior: 1.0                  # every entry of b; (0, 1e+06]
  normalisation: none               # C as rolled out, C - min C, or C / max C; none | subtract_min | divide_max

nlopt_blackbox:                     # blender: NLopt BOBYQA / COBYLA on log beta against the blended rollout cost
  algorithm: bobyqa                 # NLopt's derivative-free algorithm; bobyqa | cobyla
  evaluations: 90                   # blended_cost calls per plan (hipbi's 30 x 3); [1, 1000000]
  lower_log_beta: -7.0              # log beta in [lower_log_beta, 0]; [-1000, 0)
  initial_step: 1.0                 # NLopt's first step in log beta; (0, 1000]
