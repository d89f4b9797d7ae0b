# Obstacles too large to place clear of the Panda: `hipbot run` must say so and exit 1.
env: panda
method: rmpflow
panda: {obstacle_radius: 2.0}
