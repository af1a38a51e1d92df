"""What the open-road scenes' tests share (tests/test_merge.py, test_roundabout.py,
test_bottleneck.py): one episode with a constant correction, and flooring it to a collision."""

import numpy as np


def episode(env, seed: int, alpha_plus: float = 0.0) -> tuple[list, set, dict, list]:
    """(every step's rewards, every agent seen, the last infos, the agents that left) of one
    episode with a₊ = ``alpha_plus`` for every live agent."""
    env.reset(seed=seed)
    rewards, seen, left, infos = [], set(env.agents), [], {}
    while env.agents:
        acts = {a: np.full(1, alpha_plus, np.float32) for a in env.agents}
        _, rew, term, _, infos = env.step(acts)
        rewards.append(sorted(rew.items()))
        seen |= set(rew)
        left += [a for a, t in term.items() if t and infos[a].get("left_city")]
    return rewards, seen, infos, left


def floor_it_collides(env) -> bool:
    """Play one episode (seed 0) flooring it (a₊ = +3); whether an agent collided."""
    env.reset(seed=0)
    collided = False
    while env.agents:
        _, _, _, _, infos = env.step({a: np.full(1, 3.0, np.float32) for a in env.agents})
        collided |= any(i["n_collisions"] for i in infos.values())
    return collided
