# The same seeds with HiPBOT over every OT solver that takes the unbalanced problem, beside HiPBI,
# the NLopt black-box blender and RMPflow. In the planar worlds (one agent) the UOT plan has a
# closed form (../shared/docs/feasibility_2d.md point 5), so exact solvers should differ in time,
# not behaviour, as long as they resolve the plan's shape: with costs in px the plan's mass is
# ~1e-20, and `hipbot agree` on recorded problems shows which solvers get the per-agent shape
# right (BENCHMARKS.md, papers/hipbot/REPRODUCTION.md).
name: solver_ablation
base:
  dynamic: false
variants:
  - {method: rmpflow}
  - {method: hipbi, cost: {horizon: 50}}
  - {method: nlopt_blackbox, cost: {horizon: 50}}
  - {method: hipbot, solver: sinkhorn_unbalanced, cost: {horizon: 10}}
  - {method: hipbot, solver: newton_cholmod, cost: {horizon: 10}}
  - {method: hipbot, solver: nlopt_dual, cost: {horizon: 10}}
  - {method: hipbot, solver: ceres_dual, cost: {horizon: 10}}
  - {method: hipbot, solver: ipopt_uot, cost: {horizon: 10}}
  - {method: hipbot, solver: cem_uot, cost: {horizon: 10}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 30}
