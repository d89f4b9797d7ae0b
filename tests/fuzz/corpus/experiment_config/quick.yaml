# The README's main job: both static planar worlds, the three methods, 10 seeds (80 episodes,
# well under two minutes on 2 cores).
name: quick
base:
  dynamic: false
variants:
  - {method: rmpflow}
  - {method: hipbi, cost: {horizon: 25}}
  - {method: hipbot, cost: {horizon: 5}}
  - {method: hipbot, cost: {horizon: 10}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 10}
