# Paper Table 1: static box and maze, 100 seeds per row. The paper's "HiPBI (h = 5)" row is most
# likely h = 50 (see papers/hipbot/paper_tables.yaml): both are run.
name: table1_static
base:
  dynamic: false
variants:
  - {method: rmpflow}
  - {method: hipbi, cost: {horizon: 25}}
  - {method: hipbi, cost: {horizon: 50}}
  - {method: hipbi, cost: {horizon: 5}}
  - {method: hipbot, cost: {horizon: 5}}
  - {method: hipbot, cost: {horizon: 10}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 100}
