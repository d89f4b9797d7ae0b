# The planners of mema_solver_ablation.yaml on the held-out seeds 100-129 (a plan every 5 steps,
# h = 10): RMPflow, HiPBOT (single-expert rollouts), and HiPBI, the best row on the tuning seeds. RMPflow
# plans nothing, so its rows are those of mema_report.yaml (a plan every step) seed for seed.
name: mema_heldout_planners
# HiPBOT is pinned to the paper's single-expert rollouts without plan memory, as in
# mema_solver_ablation.yaml.
base:
  env: mema
  episode: {replan_every: 5}
  mema: {cost: {policy: individual}}
  hipbot: {plan_memory: 0.0}
variants:
  - {method: rmpflow}
  - {method: hipbi}
  - {method: hipbot}
seeds: {first: 100, count: 30}
