# Every lan, rollouts included (then: best so far, or the beta in force); (0, inf]
rollout:
  horizon: 10                       # h, rollout steps of the planning problem (blenders that plan); [±, 100000]

episode:                            # the controller loop, every world
  mode: sync                        # sync: the world waits for each plan; async-sim: it runs on during a plan's latency; async-real: planner thread against the wall clock; sync | async-sim | async-real
  replan_every: 1                   # steps between plans; [1, 100000]
  latency.fixed_ms: 1.0             # async-real: the world runs this many times faster than real time; (0, 1e+06]
  latency:
    model: measured                 # async-sim: a plan's latency is the measured time, scaled by factor, or fixed_ms; measured¡ | scaled | fixed
    factor: 1.0                     # sca# Pled: measured time taper Fig