"""Stress the ``defensive`` shield: a random policy (a₊ uniform in [−5, 3] m/s² each decision)
and stop-and-go (+3 for 8 decisions, then −5 for 8), at α = 1 on the state vector, on every
scene with junctions or merges, seeds 0 and 1, nominal and on the scene's twin; one line per
episode with its return and the collision, if any. Run after each amendment of the shield.

    python baselines/safety/stress_defensive.py fig8,cross,roundabout,merge,bottleneck,city \
        > baselines/safety/stress-defensive.txt
"""

import sys

import numpy as np

from udssc_bench.evaluation.rollout import run_episode
from udssc_bench.perturbations.presets import twin_levels_for
from udssc_bench.registry import make


def stop_and_go(period_steps):
    t = {"k": 0}

    def pol(obs):
        t["k"] += 1
        a = 3.0 if (t["k"] // period_steps) % 2 == 0 else -5.0
        return {k: np.full(1, a, dtype=np.float32) for k in obs}

    return pol


def rand(seed):
    rng = np.random.default_rng(seed)
    return lambda obs: {k: rng.uniform(-5, 3, 1).astype(np.float32) for k in obs}


scenes = {
    "fig8": ("cross-v0", dict(n_humans=7, n_agents=7, reward="flow")),
    "cross": ("cross-v0", dict(reward="flow")),
    "bottleneck": ("bottleneck-v0", {}),
    "roundabout": ("udssc-roundabout-v0", {}),
    "merge": ("merge-v0", {}),
    "city": ("udssc-v2", {}),
}


def main(names: list[str]) -> None:
    for name in names:
        env_id, cfg = scenes[name]
        env = make(env_id, alpha=1.0, observation="state", shield="defensive", **cfg)
        twin = dict(twin_levels_for(env.config))
        for seed in (0, 1):
            for cond, pert in (("nominal", None), ("twin", twin)):
                for pname, pol in (("random", rand(seed)), ("stopgo8", stop_and_go(8))):
                    r = run_episode(env, pol, seed, perturb=pert)
                    line = (name, seed, cond, pname, round(r.episode_return, 1), r.collided)
                    print(*line, r.collisions[:1], flush=True)
        env.close()


if __name__ == "__main__":
    main(sys.argv[1].split(","))
