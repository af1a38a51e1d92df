"""A PPO run small enough for the tests (a few seconds per iteration on Circle's state vector),
shared by the PPO and fault tests."""

SMALL = [
    "--env",
    "circle",
    "--observation",
    "state",
    "--horizon-steps",
    "300",
    "--ppo-frames-per-batch",
    "120",
    "--ppo-minibatch",
    "60",
    "--ppo-epochs",
    "2",
    "--eval-episodes",
    "2",
    "--verdict-seeds",
    "2",
    "--checkpoint-every",
    "1",
    "--json",
]
