# The same seeds with HiPBOT over every OT solver that takes the unbalanced problem, beside HiPBI
# and RMPflow. In the planar worlds (one agent) the UOT plan has a closed form, so solvers should
# differ in time and accuracy, not in behaviour (papers/feasibility_2d.md point 5).
name: solver_ablation
base:
  dynamic: false
variants:
  - {method: rmpflow}
  - {method: hipbi, cost: {horizon: 50}}
  - {method: hipbot, solver: sinkhorn_unbalanced, cost: {horizon: 10}}
  - {method: hipbot, solver: ipopt_uot, cost: {horizon: 10}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 30}
