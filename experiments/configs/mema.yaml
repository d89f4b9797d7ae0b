# The MEMA task (paper section 4.3): two Panda arms on a torso lift track antiphase reference
# circles that nearly touch, past a moving obstacle (envs/mema/world.h). The ablations, on the
# tuning seeds 0-29, planning every 5 steps (50 ms) to keep the sweep short: RMPflow (fixed
# blend) against HiPBOT (h = 10, n = 12 experts x m = 2 agents) at the defaults (each agent's plan
# column divided by its mass, mema.agent_mass: per_agent; emphasised rollouts and the world's
# hipbot.plan_memory 0.9, mema_plan_memory.yaml), HiPBOT with the plan's raw masses, and
# the paper's combination sum_j M_j^+ f_j in place of the argmin. The reported comparison at the
# defaults (replanning every step, seeds 100-129) is mema_report.yaml.
name: mema
base:
  env: mema
  episode: {replan_every: 5}
variants:
  - {method: rmpflow}
  - {method: hipbot}
  - {method: hipbot, mema: {agent_mass: plan}}
  - {method: hipbot, mema: {combination: paper_sum}}
  - {method: rmpflow, mema: {combination: paper_sum}}
seeds: {first: 0, count: 30}
