name: grid
base: {env: maze, maze: {obstacles: 3}, world: {max_steps: 5}}
variants: [{method: rmpflow}, {method: hipbot, hipbot: {reg: 1.0}}]
grid: {cost.horizon: [2, 3], obstacle_speed: [0, 5]}
seeds: {first: 3, count: 2}
