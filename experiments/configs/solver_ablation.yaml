# The same seeds with HiPBOT over every OT solver that takes the unbalanced problem, beside HiPBI,
# the NLopt black-box blender and RMPflow. In the planar worlds (one agent) the UOT plan has a
# closed form (papers/feasibility_2d.md point 5), so exact solvers should differ in time,
# not behaviour, as long as they resolve the plan's shape: with costs in px the plan's mass is
# ~1e-20, and `hipbot agree` on recorded problems shows which solvers get the per-agent shape
# right (BENCHMARKS.md, papers/hipbot/REPRODUCTION.md).
name: solver_ablation
variants:
  - {method: rmpflow}
  - {method: hipbi, rollout: {horizon: 50}}
  - {method: nlopt_blackbox, rollout: {horizon: 50}}
  - {method: hipbot, hipbot: {solver: sinkhorn_unbalanced}, rollout: {horizon: 10}}
  - {method: hipbot, hipbot: {solver: newton_cholmod}, rollout: {horizon: 10}}
  - {method: hipbot, hipbot: {solver: nlopt_dual}, rollout: {horizon: 10}}
  - {method: hipbot, hipbot: {solver: ceres_dual}, rollout: {horizon: 10}}
  - {method: hipbot, hipbot: {solver: ipopt_uot}, rollout: {horizon: 10}}
  - {method: hipbot, hipbot: {solver: cem_uot}, rollout: {horizon: 10}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 30}
