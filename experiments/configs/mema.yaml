# The MEMA task (paper section 4.3): two Panda arms on a torso lift track antiphase reference
# circles that nearly touch, past a moving obstacle (envs/mema/world.h). RMPflow (fixed blend)
# against HiPBOT (h = 10, n = 12 experts x m = 2 agents), the agents combined by the argmin of the
# summed energy and, as an ablation, by the paper's sum of natural accelerations; HiPBOT also
# with h = 20 (1 s look-ahead: a 10-seed probe gave 0.118 m against 0.154 m at h = 10). Plans every
# 5 steps (50 ms): a MEMA plan takes ~19 ms here (BENCHMARKS.md).
name: mema
base:
  env: mema
  episode: {replan_every: 5}
variants:
  - {method: rmpflow}
  - {method: hipbot, rollout: {horizon: 10}}
  - {method: hipbot, rollout: {horizon: 20}}
  - {method: hipbot, rollout: {horizon: 10}, mema: {combination: paper_sum}}
  - {method: rmpflow, mema: {combination: paper_sum}}
seeds: {first: 0, count: 30}
