"""A Lagrange multiplier on the episode cost for ES (as PPO-Lagrangian does for policy gradients:
Ray, Achiam & Amodei 2019, "Benchmarking Safe Exploration in Deep Reinforcement Learning").

ES maximises return − λ·cost over the population; after each iteration λ takes a projected dual
step, λ ← max(0, λ + η·(mean cost − d)): it grows while the population's mean cost exceeds the
limit d and shrinks back to 0 once it does not. The cost of an episode is the env's (every
agent's ``cost`` summed: seconds below the conflict TTC, plus the collision price). SUMO-free.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from udssc_bench.rewards import COLLISION_COST


def episode_cost(metrics: dict, collided: bool) -> float:
    """An episode's cost from its metrics (``TrafficEnv.episode_metrics``): the agent-seconds
    below the conflict TTC, plus :data:`~udssc_bench.rewards.COLLISION_COST` if it collided."""
    return float(metrics.get("conflict_agent_s", 0.0)) + (COLLISION_COST if collided else 0.0)


@dataclass
class Lagrangian:
    """λ and its dual step; ``limit`` d is the allowed mean cost per episode."""

    limit: float
    lr: float
    value: float = 0.0

    def penalised(self, returns: np.ndarray, costs: np.ndarray) -> np.ndarray:
        """The population's returns (P,) less λ times their costs (P,)."""
        return np.asarray(returns, dtype=np.float64) - self.value * np.asarray(costs, np.float64)

    def update(self, mean_cost: float) -> float:
        """One projected dual step on this iteration's mean cost; returns the new λ."""
        self.value = max(0.0, self.value + self.lr * (mean_cost - self.limit))
        return self.value
