"""Evolution strategies: the CNN policy, the SUMO-free ES core, rollout workers and the trainer."""
