"""A PettingZoo wrapper that draws a training preset's perturbation at every reset (domain
randomisation for any trainer that drives the parallel API: PPO on TorchRL, RLlib, SuperSuit)."""

from __future__ import annotations

import numpy as np
from pettingzoo.utils.wrappers import BaseParallelWrapper

from udssc_bench.perturbations.presets import check_randomize, draw


def levels_stream(seed: int) -> np.random.Generator:
    """The generator a training preset's per-episode levels are drawn from, for ``seed``: one
    stream of its own, apart from the episode seeds (:func:`~udssc_bench.perturbations.presets.draw`
    takes it)."""
    return np.random.default_rng([seed, 26, 99])


class Randomized(BaseParallelWrapper):
    """``env`` whose every episode meets a perturbation drawn from ``preset``
    (:data:`~udssc_bench.perturbations.presets.RANDOMIZE`). The draws come from a generator of
    their own, seeded by ``seed``: the k-th reset of two wrappers with one seed draws the same
    levels. The levels of the running episode are in ``env.unwrapped.perturbation``."""

    def __init__(self, env, preset: str, seed: int = 0) -> None:
        super().__init__(env)
        self.preset = check_randomize(preset)
        self._rng = levels_stream(seed)

    def reset(self, seed: int | None = None, options: dict | None = None):
        options = {**(options or {}), "perturb": draw(self.preset, self._rng)}
        return self.env.reset(seed=seed, options=options)
