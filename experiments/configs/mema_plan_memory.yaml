# What makes MEMA's HiPBOT default (emphasised rollouts, hipbot.plan_memory 0.9: mema.yaml's
# hipbot row) and what each part does, on the tuning seeds 0-29 at a plan every 5 steps, h = 10.
# Emphasised: entry (i, j) is agent j's blend in force with expert i's temperature x10, so the
# costs say what each expert adds to the blend; plan memory gamma: each plan reweights the blend
# in force (KL to it to the power gamma, blending/ot_blender.h) instead of replacing it. Memory
# on single-expert rollouts only sharpens the plan (its fixed point is the plan at reg (1 - gamma)).
name: mema_plan_memory
base:
  env: mema
  episode: {replan_every: 5}
variants:
  - {method: hipbot, mema: {cost: {policy: individual}}, hipbot: {plan_memory: 0.0}}
  - {method: hipbot, mema: {cost: {policy: individual}}}
  - {method: hipbot, hipbot: {plan_memory: 0.0}}
  - {method: hipbot, hipbot: {plan_memory: 0.8}}
  - {method: hipbot, hipbot: {plan_memory: 0.95}}
seeds: {first: 0, count: 30}
