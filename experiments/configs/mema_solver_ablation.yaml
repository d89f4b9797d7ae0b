# The MEMA solver ablation in closed loop: the two-agent world, where the UOT plan is no longer a
# per-column softmax, run by HiPBOT at its MEMA defaults (emphasised rollouts, plan memory 0.9,
# per-agent column masses) over every backend that takes the unbalanced problem (the exact ones
# and the approximate cem_uot), beside HiPBI (CEM over beta on the blended rollout cost) and the
# NLopt black box, all at h = 10 and a plan every 5 steps on the tuning seeds 0-29, as in
# mema.yaml (whose rmpflow and hipbot rows are the first two here, episode for episode). The
# paper's single-expert rollouts without plan memory are mema_plan_memory.yaml's first row.
# Offline, `hipbot agree` on recorded MEMA problems gives the per-agent temperature differences
# these episodes start from (papers/hipbot/README.md, MEMA).
name: mema_solver_ablation
base:
  env: mema
  episode: {replan_every: 5}
  rollout: {horizon: 10}
variants:
  - {method: rmpflow}
  - {method: hipbot, hipbot: {solver: sinkhorn_unbalanced}}
  - {method: hipbot, hipbot: {solver: newton_dense}}
  - {method: hipbot, hipbot: {solver: newton_cholmod}}
  - {method: hipbot, hipbot: {solver: nlopt_dual}}
  - {method: hipbot, hipbot: {solver: ceres_dual}}
  - {method: hipbot, hipbot: {solver: ipopt_uot}}
  - {method: hipbot, hipbot: {solver: cem_uot}}
  - {method: hipbi}
  - {method: nlopt_blackbox}
seeds: {first: 0, count: 30}
