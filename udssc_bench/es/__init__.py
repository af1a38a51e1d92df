"""Evolution strategies: the SUMO-free ES core (ask/tell, :mod:`.strategy`), its seeded parameter
noise (:mod:`.noise`, shipped to the workers as a rule, never as vectors), the run config, the
trainer and the α sweep. The networks live in :mod:`udssc_bench.nets`, the rollout workers in
:mod:`udssc_bench.evaluation.pool`, run folders and checkpoints in :mod:`udssc_bench.runs`."""
