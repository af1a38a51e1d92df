"""Degenerate policies: what a broken controller scores. A scored track's objective must rank each
of them below IDM, or the policy must be disqualified by a collision (``udssc_bench.rewards``).

| name | α | a₊ [m/s²] | what it does |
|---|---|---|---|
| ``park`` | 1 | −5 | the agents stop and stay |
| ``crawl`` | 0.7 | −1 | a = 0.3·a₀ − 0.7 ≤ −0.4 while a₀ ≤ 1: brings the car to a standstill |
| ``floor`` | 0.7 | +3 | floors it: full throttle, IDM's braking at 30 % |
| ``random`` | 0.7 | uniform in [−5, 3] | a fresh draw every decision, seeded by the episode seed |
| ``zero`` | 0.7 | 0 | a sluggish IDM (a = 0.3·a₀), an untrained policy: context, not a rule |
| ``cap4`` | 1 | min(a_IDM, 4 − v) | the host with a constant 4 m/s speed cap (context) |

``cap4`` drives its own IDM on the true gap and speeds and never above 4 m/s (4 − v per 1 s,
clipped to [−5, 3]). It is context, not a rule: on the flow objective a slower city can beat
IDM while it moves fewer vehicles, which the efficiency columns beside every score show.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from udssc_bench.evaluation.rollout import Policy


@dataclass(frozen=True)
class Degenerate:
    """A constant (or random) correction at a fixed α."""

    alpha: float
    a_plus_mps2: float | None
    """None: uniform random in the action bounds"""
    rule: bool
    """True: it must score below IDM; False: shown for context only"""
    what: str
    target_mps: float | None = None
    """a speed cap instead of a constant a₊: a₊ = min(IDM's acceleration, target − v [m/s² over
    1 s]) from the agent's true speed, gap and leader speed, clipped to the action bounds"""


DEGENERATE: dict[str, Degenerate] = {
    "park": Degenerate(1.0, -5.0, True, "α = 1, a₊ = −5: the agents stop and stay"),
    "crawl": Degenerate(0.7, -1.0, True, "α = 0.7, a₊ = −1: a standstill"),
    "floor": Degenerate(0.7, 3.0, True, "α = 0.7, a₊ = +3: floor it"),
    "random": Degenerate(0.7, None, True, "α = 0.7, a₊ uniform in [−5, 3]"),
    "zero": Degenerate(0.7, 0.0, False, "α = 0.7, a₊ = 0: a sluggish IDM (a = 0.3·a₀)"),
    "cap4": Degenerate(
        1.0, None, False, "α = 1, a₊ = min(a_IDM, 4 − v): a 4 m/s speed cap", target_mps=4.0
    ),
}


def degenerate_policy(name: str, seed: int, low: float = -5.0, high: float = 3.0) -> Policy:
    """The policy ``name`` of :data:`DEGENERATE` for an episode with ``seed`` (random: seeded)."""
    spec = DEGENERATE[name]
    if spec.target_mps is not None:
        raise ValueError(f"{name} reads the env's state: use EpisodeSeeded(env, {name!r})")
    if spec.a_plus_mps2 is None:
        rng = np.random.default_rng([seed, 0xD1CE])

        def act(obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
            u = rng.uniform(low, high, len(obs)).astype(np.float32)
            return {agent: u[k : k + 1] for k, agent in enumerate(obs)}

        return act
    value = np.full(1, spec.a_plus_mps2, dtype=np.float32)
    return lambda obs: dict.fromkeys(obs, value)


@dataclass(frozen=True)
class Verdict:
    """How a degenerate policy fared against IDM on the same seeds."""

    mean_return: float
    idm_mean_return: float
    collisions: int

    @property
    def holds(self) -> bool:
        """The objective's rule: below IDM, or disqualified by a collision."""
        return self.collisions > 0 or self.mean_return < self.idm_mean_return


def check_objective(
    env_id: str, seeds: list[int], names: list[str] | None = None, **config
) -> dict[str, Verdict]:
    """Play IDM and each degenerate policy (default: the rule ones) on ``seeds`` in one env of
    ``env_id`` with ``config``; a verdict per policy. One SUMO in this process while it runs."""
    from udssc_bench.evaluation.rollout import run_episode, zero_policy
    from udssc_bench.registry import make

    names = names or [n for n, d in DEGENERATE.items() if d.rule]
    env = make(env_id, **config)
    try:
        idm = [run_episode(env, zero_policy, s, alpha=0.0).episode_return for s in seeds]
        out = {}
        for name in names:
            res = [
                run_episode(env, degenerate_policy(name, s), s, alpha=DEGENERATE[name].alpha)
                for s in seeds
            ]
            out[name] = Verdict(
                float(np.mean([r.episode_return for r in res])),
                float(np.mean(idm)),
                sum(r.collided for r in res),
            )
        return out
    finally:
        env.close()


class EpisodeSeeded:
    """The degenerate policy ``name`` for whatever episode ``env`` plays: re-drawn from the
    episode's seed at its first decision (so the random one is the same for a seed, every run)."""

    def __init__(self, env, name: str) -> None:
        self.env, self.name = env, name
        self._episode: tuple | None = None
        self._policy: Policy | None = None

    def __call__(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        env = self.env
        spec = DEGENERATE[self.name]
        if spec.target_mps is not None:  # the speed cap, on the agents' true state
            return self._capped(obs, spec.target_mps)
        if env.sim_steps == 0 or self._episode != env.seed_used:
            space = env.action_space(env.possible_agents[0])
            self._policy = degenerate_policy(
                self.name, env.seed_used, float(space.low[0]), float(space.high[0])
            )
            self._episode = env.seed_used
        return self._policy(obs)

    def _capped(self, obs: dict[str, np.ndarray], target_mps: float) -> dict[str, np.ndarray]:
        from udssc_bench.drivers import idm_acceleration

        env = self.env
        space = env.action_space(env.possible_agents[0])
        lo, hi = float(space.low[0]), float(space.high[0])
        state = {a: s for a, s in env.follow_state().items() if a in obs}
        if not state:
            return {}
        v, v_lead, gap = (np.array(x, float) for x in zip(*state.values(), strict=True))
        a = np.minimum(idm_acceleration(v, v_lead, gap, env.idm), target_mps - v)
        a = np.clip(a, lo, hi).astype(np.float32)
        return {agent: a[k : k + 1] for k, agent in enumerate(state)}
