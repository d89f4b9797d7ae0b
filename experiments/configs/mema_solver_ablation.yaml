# The MEMA solver ablation in closed loop: the two-agent world, where the UOT plan is no longer a
# per-column softmax, run by HiPBOT over every backend that takes the unbalanced problem (the
# exact ones and the approximate cem_uot), beside HiPBI (CEM over beta on the blended rollout
# cost) and the NLopt black box, all at h = 10 and a plan every 5 steps on the tuning seeds 0-29,
# as in mema.yaml (whose rmpflow and hipbot rows are the first two here, episode for episode).
# Offline, `hipbot agree` on recorded MEMA problems gives the per-agent temperature differences
# these episodes start from (papers/hipbot/README.md, MEMA).
name: mema_solver_ablation
# HiPBOT here is the paper's: each entry a rollout of one expert alone, no plan memory (the MEMA
# defaults before emphasised rollouts and hipbot.plan_memory 0.9; mema.yaml and mema_plan_memory.yaml
# run those), pinned so that the backends are compared as they were measured.
base:
  env: mema
  episode: {replan_every: 5}
  rollout: {horizon: 10}
  mema: {cost: {policy: individual}}
  hipbot: {plan_memory: 0.0}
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
