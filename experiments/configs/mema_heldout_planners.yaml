# The planners of mema_solver_ablation.yaml on the held-out seeds 100-129 at the same settings (a
# plan every 5 steps, h = 10, HiPBOT at its MEMA defaults): RMPflow, HiPBOT and HiPBI. RMPflow
# plans nothing, so its rows are those of mema_report.yaml (HiPBOT planning every step) seed for
# seed.
name: mema_heldout_planners
base:
  env: mema
  episode: {replan_every: 5}
  rollout: {horizon: 10}
variants:
  - {method: rmpflow}
  - {method: hipbi}
  - {method: hipbot}
seeds: {first: 100, count: 30}
