# The planners of mema_solver_ablation.yaml on the held-out seeds 100-129 (a plan every 5 steps,
# h = 10): RMPflow, HiPBOT at its defaults, and HiPBI, the best row on the tuning seeds. RMPflow
# plans nothing, so its rows are those of mema_report.yaml (a plan every step) seed for seed.
name: mema_heldout_planners
base:
  env: mema
  episode: {replan_every: 5}
variants:
  - {method: rmpflow}
  - {method: hipbi}
  - {method: hipbot}
seeds: {first: 100, count: 30}
