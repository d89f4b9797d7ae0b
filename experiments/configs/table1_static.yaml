# Paper Table 1: static box and maze, 100 seeds per row. The paper's "HiPBI (h = 5)" row is most
# likely h = 50 (see papers/hipbot/paper_tables.yaml): both are run.
name: table1_static
variants:
  - {method: rmpflow}
  - {method: hipbi, rollout: {horizon: 25}}
  - {method: hipbi, rollout: {horizon: 50}}
  - {method: hipbi, rollout: {horizon: 5}}
  - {method: hipbot, rollout: {horizon: 5}}
  - {method: hipbot, rollout: {horizon: 10}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 100}
