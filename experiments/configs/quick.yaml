# The README's main job: both static planar worlds, the three methods, 10 seeds (80 episodes,
# well under two minutes on 2 cores).
name: quick
variants:
  - {method: rmpflow}
  - {method: hipbi, rollout: {horizon: 25}}
  - {method: hipbot, rollout: {horizon: 5}}
  - {method: hipbot, rollout: {horizon: 10}}
grid:
  env: [box, maze]
seeds: {first: 0, count: 10}
