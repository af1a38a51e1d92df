"""Evolution strategies: the SUMO-free ES core (ask/tell, :mod:`.strategy`), the run config, the
trainer, checkpoints and the α sweep. The networks live in :mod:`udssc_bench.nets`, the rollout
workers in :mod:`udssc_bench.evaluation.pool`."""
